# SPDX-License-Identifier: Apache-2.0
# Brush calibration (docs/calibration.md): the test-line sheet, its photo measured, the
# depth→width fit and the brush profile file the brush model and the exports use.
calligraphy_engine_module(SOURCES
  brush_matching.cpp
  brush_profile_file.cpp
  calibration_sheet.cpp
  line_width_measurement.cpp
  PUBLIC core machine robot trajectory
)
target_link_libraries(calligraphy_calibration PRIVATE nlohmann_json::nlohmann_json)
