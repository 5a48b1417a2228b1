# SPDX-License-Identifier: Apache-2.0
# calligraphy-benchmarks: one Google Benchmark executable for the whole project, built with the
# tests but never run as a test (timings are for people, not assertions). Later modules add
# their benchmark files here.
find_package(benchmark REQUIRED)
add_executable(calligraphy-benchmarks
  benchmark_main.cpp
  dataset_benchmarks.cpp
  evaluator_benchmarks.cpp
  learning_benchmarks.cpp
  render_benchmarks.cpp
  robot_benchmarks.cpp
)
calligraphy_target(calligraphy-benchmarks)
target_link_libraries(calligraphy-benchmarks PRIVATE calligraphy_engine benchmark::benchmark)
# The robot benchmarks write the shipped trajectory fixtures.
target_compile_definitions(calligraphy-benchmarks PRIVATE CALLIGRAPHY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(calligraphy-benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The island-model measurement (docs/learner.md, "Islands"): a
# program for people, not a test.
add_executable(calligraphy-island-experiment island_experiment.cpp)
calligraphy_target(calligraphy-island-experiment)
target_link_libraries(calligraphy-island-experiment PRIVATE calligraphy_engine
                                                            nlohmann_json::nlohmann_json)
set_target_properties(calligraphy-island-experiment PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                               ${PROJECT_BINARY_DIR}/bin)
