# SPDX-License-Identifier: Apache-2.0
calligraphy_add_test(NAME nn_gradient_test LABELS unit SOURCES gradient_check_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME nn_optimizer_test LABELS unit SOURCES optimizer_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME nn_bf16_inference_test LABELS unit SOURCES bf16_inference_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME nn_im2col_test LABELS unit SOURCES im2col_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME nn_fused_inference_test LABELS unit SOURCES fused_inference_test.cpp LIBS calligraphy_engine)
