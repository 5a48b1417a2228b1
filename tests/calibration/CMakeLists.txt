# SPDX-License-Identifier: Apache-2.0
calligraphy_add_test(NAME calibration_test LABELS unit
  SOURCES calibration_test.cpp LIBS calligraphy_engine)
