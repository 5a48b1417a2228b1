# SPDX-License-Identifier: Apache-2.0
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/version.h @ONLY)

# The headless command line: engine only, no Qt (tests drive it through the executable).
add_library(calligraphy_batch STATIC
  batch/batch_main.cpp
  batch/calibrate_command.cpp
  batch/character_commands.cpp
  batch/classifier_command.cpp
  batch/command_line.cpp
  batch/common_options.cpp
  batch/dataset_commands.cpp
  batch/evaluator_commands.cpp
  batch/export_commands.cpp
  batch/grade_command.cpp
  batch/program_options.cpp
  batch/learn_command.cpp
  batch/render_commands.cpp
  batch/run_command.cpp
  batch/stop_on_signals.cpp
  batch/write_command.cpp
)
calligraphy_target(calligraphy_batch)
target_include_directories(calligraphy_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(calligraphy_batch PUBLIC calligraphy_engine PRIVATE nlohmann_json::nlohmann_json)

add_executable(calligraphy-studio main.cpp)
calligraphy_target(calligraphy-studio)
target_include_directories(calligraphy-studio PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(calligraphy-studio PRIVATE calligraphy_batch)
if(CALLIGRAPHY_BUILD_UI)
  target_link_libraries(calligraphy-studio PRIVATE calligraphy_ui)
  target_compile_definitions(calligraphy-studio PRIVATE CALLIGRAPHY_HAVE_UI)
endif()
set_target_properties(calligraphy-studio PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# calligraphy-mpi: the main job on Open MPI ranks (app/mpi/main.cpp says why it is its own
# executable).
if(CALLIGRAPHY_BUILD_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_executable(calligraphy-mpi
    mpi/local_worker.cpp
    mpi/main.cpp
    mpi/mpi_channel.cpp
    mpi/task_messages.cpp
    mpi/task_scheduler.cpp
    mpi/task_worker.cpp
  )
  calligraphy_target(calligraphy-mpi)
  target_include_directories(calligraphy-mpi PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(calligraphy-mpi PRIVATE calligraphy_batch MPI::MPI_CXX nlohmann_json::nlohmann_json)
  set_target_properties(calligraphy-mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
# Most of the batch commands include Eigen (cmake/CalligraphyPrecompiledHeaders.cmake).
calligraphy_precompile_headers(calligraphy_batch Eigen/Core nlohmann/json.hpp algorithm filesystem string
  vector)
