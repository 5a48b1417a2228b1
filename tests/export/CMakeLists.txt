# SPDX-License-Identifier: Apache-2.0
calligraphy_add_test(NAME trajectory_export_test LABELS unit
  SOURCES trajectory_export_test.cpp LIBS calligraphy_engine nlohmann_json::nlohmann_json)
calligraphy_add_test(NAME gallery_samples_test LABELS unit
  SOURCES gallery_samples_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME machine_program_test LABELS unit
  SOURCES machine_program_test.cpp LIBS calligraphy_engine)

# expat (Debian's libexpat1-dev) is a test-only dependency: a real XML parser for the SVG.
find_package(EXPAT REQUIRED)
calligraphy_add_test(NAME gallery_sheet_test LABELS unit
  SOURCES gallery_sheet_test.cpp LIBS calligraphy_engine EXPAT::EXPAT)
