// toml++ as paraload compiles it: header-only (TOML_HEADER_ONLY=1, from
// CMake), into the files that include this header instead of
// <toml++/toml.h>. Its internal assertions are off and its assumptions are
// never made, in every build type, as in the library Debian's g++ builds:
// toml++ 3.3 asserts preconditions that some malformed files break
// (tests/regressions/case/toml_assume_*.toml), which would abort a debug
// build and be undefined behaviour where TOML_ASSERT_ASSUME becomes
// __builtin_assume (clang with NDEBUG). paraload refuses those files with a
// message either way. The fuzz build may turn the assertions back on
// (PARALOAD_TOML_ASSERTIONS; fuzz/README.md) to hunt toml++'s own bugs.
#pragma once

#include <toml++/impl/preprocessor.h>

#ifndef PARALOAD_TOML_ASSERTIONS
#undef TOML_ASSERT
#define TOML_ASSERT(expr) static_cast<void>(0)
#undef TOML_ASSERT_ASSUME
#define TOML_ASSERT_ASSUME(expr) static_cast<void>(0)
#endif

#include <toml++/toml.h>
