cmake_minimum_required(VERSION 3.20)
project(paraload VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(PARALOAD_WERROR "Treat warnings as errors" ON)
option(PARALOAD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PARALOAD_TSAN "Build with ThreadSanitizer (.ci/tsan)" OFF)
option(PARALOAD_BENCH "Build the Google Benchmark targets" OFF)
option(PARALOAD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; fuzz/README.md)" OFF)
option(PARALOAD_MPI "Build the command with MPI: mpirun -n K paraload disperse (docs/dispersion.md)" OFF)

add_compile_options(-Wall -Wextra)
if(PARALOAD_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 at -O2 reports std::string concatenation from libstdc++'s own
# inline code as overlapping memcpy (-Wrestrict false positive, GCC bug
# 105329); it is not our code, so that one diagnostic is off.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  add_compile_options(-Wno-restrict)
endif()
# Reproducible floating point: no fused multiply-add contraction, so the 1973
# equations give the same bits on every x86-64 machine.
add_compile_options(-ffp-contract=off)
if(PARALOAD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(PARALOAD_TSAN)
  if(PARALOAD_SANITIZE)
    message(FATAL_ERROR "PARALOAD_TSAN and PARALOAD_SANITIZE cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(PARALOAD_SANITIZE OR PARALOAD_TSAN)
  set(PARALOAD_ANY_SANITIZER ON)
else()
  set(PARALOAD_ANY_SANITIZER OFF)
endif()

# Link-time optimisation (GCC, Release, not under the sanitizers): the
# right-hand side's parts call each other across files (the bridle's passes
# in converged_bridle.cpp and bridle_vector_form.cpp, the equations of motion
# and the tables), and inlined they are scheduled together: -7 % a right-
# hand side (docs/numerics.md, "Speed"). With -ffp-contract=off the
# arithmetic is the same: every listing, CSV and summary is byte-identical.
option(PARALOAD_LTO "Link-time optimisation of Release builds (GCC)" ON)
if(PARALOAD_LTO AND NOT PARALOAD_ANY_SANITIZER AND CMAKE_BUILD_TYPE STREQUAL "Release"
   AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT PARALOAD_IPO_SUPPORTED OUTPUT PARALOAD_IPO_MESSAGE LANGUAGES CXX)
  if(PARALOAD_IPO_SUPPORTED)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  else()
    message(STATUS "paraload: no link-time optimisation: ${PARALOAD_IPO_MESSAGE}")
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
# toml++ is used header-only (its .inl files compiled into the one reader
# that includes it): the command line then needs no C++ shared library.
# The headers are a patched copy (cmake/patched_toml.cmake: toml++ 3.3's
# undefined behaviour on some non-ASCII characters).
include(cmake/patched_toml.cmake)
paraload_patched_toml(PARALOAD_TOML_INCLUDE_DIR)
add_library(paraload_toml INTERFACE)
target_include_directories(paraload_toml SYSTEM BEFORE INTERFACE ${PARALOAD_TOML_INCLUDE_DIR})
target_compile_definitions(paraload_toml INTERFACE TOML_HEADER_ONLY=1)
find_package(nlohmann_json REQUIRED)
include(GNUInstallDirs)

# The library, one target a layer (cmake/paraload_layers.cmake has the table
# and docs/architecture.md the picture): input <- physics <- integrate <- run
# <- io, study beside io, and the umbrella paraload::paraload. No part of the
# physics does I/O; io/ holds the readers and writers. The `layering` test
# checks that each folder includes only what its layer links.
include(cmake/paraload_library.cmake)
add_custom_target(check_layering
  COMMAND ${CMAKE_COMMAND} -DPARALOAD_ROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake
  COMMENT "Checking the includes of src/paraload/ and app/ against cmake/paraload_layers.cmake")

# The command line; the sample deck is built in, for `paraload run` alone.
file(READ ${CMAKE_SOURCE_DIR}/examples/sample.deck PARALOAD_DEFAULT_DECK)
configure_file(app/default_case.hpp.in ${CMAKE_BINARY_DIR}/generated/default_case.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/sample.deck)
# Every app/*.cpp is a part of the command (a new subcommand's file lands
# without a CMake edit); it links io and, once there is one, the study layer.
file(GLOB PARALOAD_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
add_executable(paraload ${PARALOAD_APP_SOURCES})
target_include_directories(paraload PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(paraload PRIVATE paraload_io CLI11::CLI11)
if(TARGET paraload_study)
  target_link_libraries(paraload PRIVATE paraload_study)
endif()
if(TARGET paraload_mpi)
  target_link_libraries(paraload PRIVATE paraload_mpi)
  target_compile_definitions(paraload PRIVATE PARALOAD_WITH_MPI=1)
endif()
# The C++ runtime linked in: a run of the sample spends more time starting
# than computing, and loading and relocating libstdc++.so is the largest part
# of the start (docs/numerics.md, "Speed"). libc and libm stay shared: a
# static libm computes pow and atan2 with other code paths, and the printed
# values would then differ in the last digit from every other build.
option(PARALOAD_STATIC_RUNTIME "Link libstdc++ and libgcc into the paraload command" ON)
# Most of what the start costs beyond spawning any process is page faults,
# about 15 us each on a virtual machine (docs/numerics.md, "Start-up"). A
# position-dependent executable (no ASLR for its own image) has no
# relative relocations to write into its vtables and other constant data at
# load (-11 faults for the sample run), and --gc-sections drops the code no
# path reaches, so fewer text pages are mapped (-6). Code generation and the
# numbers are unchanged: -ffunction-sections and -fdata-sections only give
# each function and object its own section for the linker to drop.
option(PARALOAD_FAST_START "Link the paraload command non-PIE, without unreachable sections" ON)
# The two above for a command: paraload, and bench/startup_floor, which
# measures the start of a program linked as paraload is.
function(paraload_command_link target)
  if(PARALOAD_STATIC_RUNTIME AND NOT PARALOAD_ANY_SANITIZER)
    target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc)
  endif()
  if(PARALOAD_FAST_START AND NOT PARALOAD_ANY_SANITIZER)
    target_compile_options(${target} PRIVATE -ffunction-sections -fdata-sections)
    target_link_options(${target} PRIVATE -no-pie -Wl,--gc-sections)
  endif()
endfunction()
paraload_command_link(paraload)
include(cmake/paraload_install.cmake)

# The Python module (python/, docs/python.md): on when pybind11 and a
# Python with NumPy are found, without a sanitizer. Debian's interpreter unless told
# (-DPython3_EXECUTABLE=...): the python3-* packages are its, and a python3
# first on the PATH (pyenv) may lack them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
# Not under the sanitizers: their runtime would have to be loaded before
# the interpreter's (.ci/sanitize runs the suite without the module).
if(pybind11_FOUND AND NOT PARALOAD_ANY_SANITIZER)
  set(paraload_python_default ON)
else()
  set(paraload_python_default OFF)
endif()
option(PARALOAD_PYTHON "Build the paraload Python module (pybind11, NumPy)" ${paraload_python_default})

enable_testing()
add_subdirectory(tests)
if(PARALOAD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "PARALOAD_PYTHON needs pybind11 (Debian: pybind11-dev) and Python 3 "
                        "with NumPy (python3-dev, python3-numpy)")
  endif()
  add_subdirectory(python)
endif()

if(PARALOAD_BENCH)
  add_subdirectory(bench)
endif()

if(PARALOAD_FUZZ)
  add_subdirectory(fuzz)
endif()
