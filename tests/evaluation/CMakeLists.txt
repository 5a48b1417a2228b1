# SPDX-License-Identifier: Apache-2.0
calligraphy_add_test(NAME autoencoder_test LABELS unit SOURCES autoencoder_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME model_file_test LABELS unit SOURCES model_file_test.cpp LIBS calligraphy_engine ZLIB::ZLIB)
calligraphy_add_test(NAME evaluator_training_test LABELS unit SOURCES evaluator_training_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME graded_strokes_test LABELS unit SOURCES graded_strokes_test.cpp LIBS calligraphy_engine)
