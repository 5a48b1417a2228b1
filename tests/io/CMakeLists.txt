# SPDX-License-Identifier: Apache-2.0
calligraphy_add_test(NAME image_header_test LABELS unit SOURCES image_header_test.cpp
  LIBS calligraphy_engine opencv_core opencv_imgcodecs opencv_imgproc)
