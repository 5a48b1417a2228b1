# SPDX-License-Identifier: Apache-2.0
# Exports users take away (docs/exports.md): gallery contact sheets (PNG/SVG/PDF through
# cairo), trajectories and joint angles (CSV/JSON), machine programs (GRBL, uArm Swift Pro,
# Dobot Magician). cairo only behind gallery_sheet.cpp.
calligraphy_engine_module(SOURCES
  gallery_samples.cpp
  gallery_sheet.cpp
  program_layout.cpp
  run_exports.cpp
  trajectory_export.cpp
  trajectory_export_csv.cpp
  PUBLIC learning machine robot strokes trajectory PRIVATE calibration core
)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(calligraphy_export PRIVATE PkgConfig::CAIRO nlohmann_json::nlohmann_json)
# Most of this module's files include Eigen (cmake/CalligraphyPrecompiledHeaders.cmake).
calligraphy_precompile_headers(calligraphy_export Eigen/Core algorithm string vector)
