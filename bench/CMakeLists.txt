# Benchmarks (Google Benchmark; not part of the test run) and the
# convergence study of docs/numerics.md. Built with -DPARALOAD_BENCH=ON.
find_package(benchmark REQUIRED)

add_executable(paraload_bench paraload_bench.cpp)
target_link_libraries(paraload_bench PRIVATE paraload_core benchmark::benchmark)
target_compile_definitions(paraload_bench PRIVATE
  PARALOAD_SAMPLE_DECK="${CMAKE_SOURCE_DIR}/examples/sample.deck")

add_executable(convergence_study ${CMAKE_SOURCE_DIR}/tools/convergence_study.cpp)
target_link_libraries(convergence_study PRIVATE paraload_core)

# A probe of an L-stable method on the descent (docs/numerics.md). Odeint's
# rosenbrock4 needs Boost 1.74's uBLAS, which compiles as C++17 only; the
# model is reached through a C++20 object file.
add_library(rosenbrock_probe_rhs OBJECT rosenbrock_probe_rhs.cpp)
target_link_libraries(rosenbrock_probe_rhs PRIVATE paraload_core)
add_executable(rosenbrock_probe rosenbrock_probe.cpp $<TARGET_OBJECTS:rosenbrock_probe_rhs>)
set_target_properties(rosenbrock_probe PROPERTIES CXX_STANDARD 17)
target_link_libraries(rosenbrock_probe PRIVATE paraload_core Boost::headers)

# The right-hand side under callgrind, and the bridle passes over a run.
add_executable(rhs_profile rhs_profile.cpp)
target_link_libraries(rhs_profile PRIVATE paraload_core)
target_compile_definitions(rhs_profile PRIVATE
  PARALOAD_SAMPLE_DECK="${CMAKE_SOURCE_DIR}/examples/sample.deck")

# The floor of the command's start: linked as paraload is, reading the deck
# and writing the listing's bytes, computing nothing.
add_executable(startup_floor startup_floor.cpp)
paraload_command_link(startup_floor)

# The whole command, start-up included (a spawned process per iteration).
add_executable(command_bench command_bench.cpp)
target_link_libraries(command_bench PRIVATE paraload_core benchmark::benchmark)
target_compile_definitions(command_bench PRIVATE
  PARALOAD_EXECUTABLE="$<TARGET_FILE:paraload>"
  PARALOAD_FLOOR_EXECUTABLE="$<TARGET_FILE:startup_floor>"
  PARALOAD_SAMPLE_DECK="${CMAKE_SOURCE_DIR}/examples/sample.deck")
add_dependencies(command_bench paraload startup_floor)

# The Rosenbrock-W integrator (ros34pw2) against dopri5 and RK4: the sample
# and the full descent, with their accuracy (docs/numerics.md).
add_executable(rosenbrock_bench rosenbrock_bench.cpp)
target_link_libraries(rosenbrock_bench PRIVATE paraload_core benchmark::benchmark)
target_compile_definitions(rosenbrock_bench PRIVATE
  PARALOAD_SAMPLE_DECK="${CMAKE_SOURCE_DIR}/examples/sample.deck")

# A full descent with the summary alone against its bare evaluations.
add_executable(summary_only_bench summary_only_bench.cpp)
target_link_libraries(summary_only_bench PRIVATE paraload_core benchmark::benchmark)
target_compile_definitions(summary_only_bench PRIVATE
  PARALOAD_SAMPLE_DECK="${CMAKE_SOURCE_DIR}/examples/sample.deck")

# The dispersion study's speed and size targets (docs/dispersion.md, "Speed
# and size"): a plain program, its figures printed.
if(TARGET paraload_study)
  add_executable(study_bench study_bench.cpp)
  target_link_libraries(study_bench PRIVATE paraload_study paraload_io)
  target_compile_definitions(study_bench PRIVATE
    PARALOAD_EXECUTABLE="$<TARGET_FILE:paraload>"
    PARALOAD_DISPERSION_EXAMPLE="${CMAKE_SOURCE_DIR}/examples/sample_dispersion.toml")
  add_dependencies(study_bench paraload)
endif()
