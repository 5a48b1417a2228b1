# SPDX-License-Identifier: Apache-2.0
calligraphy_add_test(NAME stroke_class_test LABELS unit SOURCES stroke_class_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME outline_test LABELS unit SOURCES outline_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME dataset_file_test LABELS unit SOURCES dataset_file_test.cpp LIBS calligraphy_engine ZLIB::ZLIB)
calligraphy_add_test(NAME training_sets_test LABELS unit SOURCES training_sets_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME normalization_test LABELS unit SOURCES normalization_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME dataset_fuzz_regressions_test LABELS unit
  SOURCES dataset_fuzz_regressions_test.cpp LIBS calligraphy_engine ZLIB::ZLIB)
