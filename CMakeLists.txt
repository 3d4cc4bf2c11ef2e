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
option(PARALOAD_BENCH "Build the Google Benchmark targets" OFF)
option(PARALOAD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; fuzz/README.md)" OFF)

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

# Link-time optimisation (GCC, Release, not under the sanitizers): the
# right-hand side's parts call each other across files (the bridle's passes
# in converged_bridle.cpp and bridle_vector_form.cpp, the equations of motion
# and the tables), and inlined they are scheduled together: -7 % a right-
# hand side (docs/numerics.md, "Speed"). With -ffp-contract=off the
# arithmetic is the same: every listing, CSV and summary is byte-identical.
option(PARALOAD_LTO "Link-time optimisation of Release builds (GCC)" ON)
if(PARALOAD_LTO AND NOT PARALOAD_SANITIZE AND CMAKE_BUILD_TYPE STREQUAL "Release"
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
find_path(TOMLPLUSPLUS_INCLUDE_DIR toml++/toml.h REQUIRED)
add_library(paraload_toml INTERFACE)
target_include_directories(paraload_toml SYSTEM INTERFACE ${TOMLPLUSPLUS_INCLUDE_DIR})
target_compile_definitions(paraload_toml INTERFACE TOML_HEADER_ONLY=1)
find_package(nlohmann_json REQUIRED)

# The library: physics, run control and file formats. No part of the physics
# does I/O; io/ holds the readers and writers.
file(GLOB_RECURSE PARALOAD_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/paraload/*.cpp)
# [study] src/paraload/study/ is its own library (below), not part of the core.
list(FILTER PARALOAD_SOURCES EXCLUDE REGEX "/src/paraload/study/")
add_library(paraload_core STATIC ${PARALOAD_SOURCES})
target_include_directories(paraload_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(paraload_core PUBLIC Eigen3::Eigen Boost::headers paraload_toml
                      nlohmann_json::nlohmann_json)

# [study] Dispersion studies (docs/dispersion.md): sampling, statistics and
# the SQLite study store. The only target that links SQLite.
find_package(SQLite3 REQUIRED)
file(GLOB_RECURSE PARALOAD_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/paraload/study/*.cpp)
add_library(paraload_study STATIC ${PARALOAD_STUDY_SOURCES})
target_link_libraries(paraload_study PUBLIC paraload_core PRIVATE SQLite::SQLite3)
# [/study]

# The command line; the sample deck is built in, for `paraload run` alone.
file(READ ${CMAKE_SOURCE_DIR}/examples/sample.deck PARALOAD_DEFAULT_DECK)
configure_file(app/default_case.hpp.in ${CMAKE_BINARY_DIR}/generated/default_case.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/sample.deck)
add_executable(paraload app/main.cpp app/run_command.cpp app/convert_command.cpp
                        app/plot_command.cpp)
target_include_directories(paraload PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(paraload PRIVATE paraload_core CLI11::CLI11)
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
  if(PARALOAD_STATIC_RUNTIME AND NOT PARALOAD_SANITIZE)
    target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc)
  endif()
  if(PARALOAD_FAST_START AND NOT PARALOAD_SANITIZE)
    target_compile_options(${target} PRIVATE -ffunction-sections -fdata-sections)
    target_link_options(${target} PRIVATE -no-pie -Wl,--gc-sections)
  endif()
endfunction()
if(PARALOAD_FAST_START AND NOT PARALOAD_SANITIZE)
  target_compile_options(paraload_core PRIVATE -ffunction-sections -fdata-sections)
endif()
paraload_command_link(paraload)
# [study] paraload report.
target_sources(paraload PRIVATE app/report_command.cpp)
target_link_libraries(paraload PRIVATE paraload_study)
# [/study]

enable_testing()
add_subdirectory(tests)

if(PARALOAD_BENCH)
  add_subdirectory(bench)
endif()

if(PARALOAD_FUZZ)
  add_subdirectory(fuzz)
endif()
