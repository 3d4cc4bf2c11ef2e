find_package(GTest REQUIRED)
include(GoogleTest)

set(PARALOAD_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR})

# A test's own uses of the header-only libraries (reading the TOML and JSON
# the command writes): the library keeps them private.
add_library(paraload_test_support INTERFACE)
target_link_libraries(paraload_test_support INTERFACE paraload::paraload GTest::gtest_main paraload_toml
                                                      nlohmann_json::nlohmann_json)
# The study tests compare databases with SQLite's own queries.
if(TARGET SQLite::SQLite3)
  target_link_libraries(paraload_test_support INTERFACE SQLite::SQLite3)
endif()
target_include_directories(paraload_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(paraload_test_support INTERFACE
  PARALOAD_TEST_DATA="${PARALOAD_TEST_DATA}"
  PARALOAD_EXECUTABLE="$<TARGET_FILE:paraload>")

# Runs on threads, a binary of its own so that the ThreadSanitizer build
# (.ci/tsan) builds the libraries and this test only.
set(PARALOAD_CONCURRENCY_TEST ${CMAKE_CURRENT_SOURCE_DIR}/invariants/concurrency_test.cpp)

# The libraries linked into a loadable module, as a Python module would link
# them: fails to link if they are not position-independent. Not in the
# sanitizer builds (a second instrumented copy of the library loaded beside
# the first is what their ODR checks report).
if(NOT PARALOAD_ANY_SANITIZER)
  add_library(shared_object_probe MODULE packaging/shared_object_probe.cpp)
  target_link_libraries(shared_object_probe PRIVATE paraload::paraload)
  target_link_options(shared_object_probe PRIVATE -Wl,--no-undefined)
endif()

# One binary per tier; every test file of a tier is globbed in.
foreach(tier unit invariants validation)
  file(GLOB ${tier}_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/*.cpp)
  list(REMOVE_ITEM ${tier}_sources ${PARALOAD_CONCURRENCY_TEST})
  if(${tier}_sources)
    add_executable(${tier}_tests ${${tier}_sources})
    target_link_libraries(${tier}_tests PRIVATE paraload_test_support)
    add_dependencies(${tier}_tests paraload)
    if(tier STREQUAL "unit" AND TARGET shared_object_probe)
      target_compile_definitions(unit_tests PRIVATE
        PARALOAD_SHARED_OBJECT_PROBE="$<TARGET_FILE:shared_object_probe>")
      target_link_libraries(unit_tests PRIVATE ${CMAKE_DL_LIBS})
      add_dependencies(unit_tests shared_object_probe)
    endif()
    gtest_discover_tests(${tier}_tests PROPERTIES LABELS ${tier} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

if(EXISTS ${PARALOAD_CONCURRENCY_TEST})
  find_package(Threads REQUIRED)
  add_executable(concurrency_tests ${PARALOAD_CONCURRENCY_TEST})
  target_link_libraries(concurrency_tests PRIVATE paraload_test_support Threads::Threads)
  gtest_discover_tests(concurrency_tests PROPERTIES LABELS "invariants;concurrency"
                       DISCOVERY_TIMEOUT 60)
endif()

# paraload disperse under mpirun (PARALOAD_MPI): the tests start mpirun
# themselves, with two and three ranks.
if(TARGET paraload_mpi)
  find_package(SQLite3 REQUIRED)
  add_executable(mpi_tests mpi/mpi_study_test.cpp)
  target_link_libraries(mpi_tests PRIVATE paraload_test_support SQLite::SQLite3)
  target_include_directories(mpi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_compile_definitions(mpi_tests PRIVATE PARALOAD_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(mpi_tests paraload)
  gtest_discover_tests(mpi_tests PROPERTIES LABELS "validation;mpi" DISCOVERY_TIMEOUT 60)
endif()

# The layering of cmake/paraload_layers.cmake over src/paraload/ and app/,
# and the check itself on a tree with a physics header that includes run/.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DPARALOAD_ROOT=${PROJECT_SOURCE_DIR}
                                -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
add_test(NAME layering_finds_violation
         COMMAND ${CMAKE_COMMAND} -DPARALOAD_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/layering/violation
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering layering_finds_violation PROPERTIES LABELS unit)
# The three problems of the fixture, each named (the exit status alone would
# pass on any error of the script).
set_tests_properties(layering_finds_violation PROPERTIES PASS_REGULAR_EXPRESSION
  "layering: 4 problem.*src/paraload/stray/ is in no layer.*dynamics/model.hpp:6: relative include.*dynamics/model.hpp:7: layer physics includes \"paraload/run/print_record.hpp\".*dynamics/model.hpp:8: includes \"paraload/stray/thing.hpp\", whose folder is in no layer")
