find_package(GTest REQUIRED)
include(GoogleTest)

set(PARALOAD_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR})

# One binary per tier; every test file of a tier is globbed in.
foreach(tier unit invariants validation)
  file(GLOB ${tier}_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/*.cpp)
  if(${tier}_sources)
    add_executable(${tier}_tests ${${tier}_sources})
    target_link_libraries(${tier}_tests PRIVATE paraload_core GTest::gtest_main)
    # [study] the unit and validation tests cover src/paraload/study/ too.
    if(tier STREQUAL "unit" OR tier STREQUAL "validation")
      target_link_libraries(${tier}_tests PRIVATE paraload_study)
    endif()
    target_compile_definitions(${tier}_tests PRIVATE
      PARALOAD_TEST_DATA="${PARALOAD_TEST_DATA}"
      PARALOAD_EXECUTABLE="$<TARGET_FILE:paraload>")
    add_dependencies(${tier}_tests paraload)
    gtest_discover_tests(${tier}_tests PROPERTIES LABELS ${tier} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
