# SPDX-License-Identifier: Apache-2.0
# The main job (`--batch run`): configuration, steps, figures and the report. No Qt: the studio
# reuses it.

# The shipped presets are compiled in, so `--preset quick|paper|characters` needs no files
# beside the binary.
set(_presets ${PROJECT_SOURCE_DIR}/resources/config/quick.json
             ${PROJECT_SOURCE_DIR}/resources/config/paper.json
             ${PROJECT_SOURCE_DIR}/resources/config/characters.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_presets})
file(READ ${PROJECT_SOURCE_DIR}/resources/config/quick.json CALLIGRAPHY_PRESET_QUICK)
file(READ ${PROJECT_SOURCE_DIR}/resources/config/paper.json CALLIGRAPHY_PRESET_PAPER)
file(READ ${PROJECT_SOURCE_DIR}/resources/config/characters.json CALLIGRAPHY_PRESET_CHARACTERS)
configure_file(run_config_presets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/run_config_presets.cpp @ONLY)

calligraphy_engine_module(SOURCES
  base64.cpp
  evaluator_cache.cpp
  main_job.cpp
  main_job_characters.cpp
  main_job_evaluators.cpp
  main_job_learning.cpp
  main_job_tasks.cpp
  learning_timings.cpp
  main_job_outputs.cpp
  main_job_verification.cpp
  progress_reporter.cpp
  run_config.cpp
  run_folder_contents.cpp
  run_folder_guard.cpp
  report_characters.cpp
  report_html.cpp
  run_report.cpp
  style_variants.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/run_config_presets.cpp
  PUBLIC characters core evaluation learning robot strokes trajectory PRIVATE io plot render
  PRIVATE_HEADERS main_job_steps.h report_characters.h report_html.h
)
target_link_libraries(calligraphy_pipeline PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
# Most of this module's files include Eigen (cmake/CalligraphyPrecompiledHeaders.cmake).
calligraphy_precompile_headers(calligraphy_pipeline Eigen/Core nlohmann/json.hpp algorithm filesystem string
  vector)
