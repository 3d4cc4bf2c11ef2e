# libFuzzer targets (fuzz/README.md). A separate configure with clang:
#   cmake -S . -B build-fuzz -DPARALOAD_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ \
#         -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPARALOAD_WERROR=OFF
# The library's sources are compiled again into paraload_fuzz_core with
# coverage instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer
# (every UB report is fatal, so libFuzzer sees it as a crash).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PARALOAD_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++")
endif()

# The repository's root (this file is included from it).
get_filename_component(PARALOAD_FUZZ_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

set(PARALOAD_FUZZ_SANITIZERS address,undefined)
# Assertions stay on whatever the build type (Eigen's index checks,
# libstdc++'s checked operator[]).
set(PARALOAD_FUZZ_FLAGS -fsanitize=${PARALOAD_FUZZ_SANITIZERS} -fno-sanitize-recover=all
                        -fno-omit-frame-pointer -g -UNDEBUG -D_GLIBCXX_ASSERTIONS)

file(GLOB_RECURSE PARALOAD_FUZZ_SOURCES CONFIGURE_DEPENDS ${PARALOAD_FUZZ_ROOT}/src/paraload/*.cpp)
# Every layer but the dispersion studies and their MPI driver (no fuzz
# target reaches them, and they would need SQLite and MPI).
list(FILTER PARALOAD_FUZZ_SOURCES EXCLUDE REGEX "/src/paraload/(study|mpi)/")
add_library(paraload_fuzz_core STATIC ${PARALOAD_FUZZ_SOURCES})
target_include_directories(paraload_fuzz_core PUBLIC ${PARALOAD_FUZZ_ROOT}/src)
# toml++ header-only, as in the main build, so that its parser is
# instrumented too: the same patched copy of its headers
# (PARALOAD_TOML_INCLUDE_DIR from the top-level CMakeLists,
# cmake/patched_toml.cmake: upstream's fix for tomlplusplus#295, the
# __builtin_unreachable() that findings 1 and 4-8 reached).
target_include_directories(paraload_fuzz_core SYSTEM BEFORE PUBLIC ${PARALOAD_TOML_INCLUDE_DIR})
target_compile_definitions(paraload_fuzz_core PUBLIC TOML_HEADER_ONLY=1)

# toml++ 3.3.0 has two more known bugs (tests/regressions/case/toml_assume_*,
# fuzz/README.md findings 2 and 3): `[` then a newline, or `t = [}`, break
# TOML_ASSERT_ASSUME preconditions. src/paraload/io/case/toml_library.hpp
# turns toml++'s assertions and assumptions off in every build, as in the
# packaged library, so they are not findings; PARALOAD_FUZZ_TOML_ASSERTIONS=ON
# turns them back on, to hunt toml++'s own bugs.
option(PARALOAD_FUZZ_TOML_ASSERTIONS "Fuzz with toml++'s internal assertions on" OFF)
if(PARALOAD_FUZZ_TOML_ASSERTIONS)
  target_compile_definitions(paraload_fuzz_core PUBLIC PARALOAD_TOML_ASSERTIONS)
endif()
target_link_libraries(paraload_fuzz_core PUBLIC Eigen3::Eigen Boost::headers
                      nlohmann_json::nlohmann_json)
# The library is built with -Werror by g++ in the main build; clang's
# different warnings (-Wbitwise-instead-of-logical, ...) stay warnings here.
target_compile_options(paraload_fuzz_core PRIVATE -fsanitize=fuzzer-no-link ${PARALOAD_FUZZ_FLAGS}
                                                  -Wno-error)

set(PARALOAD_FUZZ_TARGETS fuzz_deck fuzz_run)
# The TOML case reader (src/paraload/io/case/) is fuzzed once it exists.
if(EXISTS ${PARALOAD_FUZZ_ROOT}/src/paraload/io/case/case_file.hpp
   AND EXISTS ${PARALOAD_FUZZ_ROOT}/src/paraload/io/case/case_file.cpp)
  list(APPEND PARALOAD_FUZZ_TARGETS fuzz_case)
else()
  message(STATUS "fuzz_case skipped: src/paraload/io/case/case_file.{hpp,cpp} not found")
endif()

foreach(target ${PARALOAD_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE paraload_fuzz_core)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer ${PARALOAD_FUZZ_FLAGS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${PARALOAD_FUZZ_FLAGS})
endforeach()

add_custom_target(fuzz_all DEPENDS ${PARALOAD_FUZZ_TARGETS})
