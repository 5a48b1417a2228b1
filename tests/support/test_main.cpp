// SPDX-License-Identifier: Apache-2.0
// The main() of every GoogleTest executable (calligraphy_add_test links it instead of
// gtest_main): the engine's start-up set-up, as app/main.cpp does it, then the tests.

#include <gtest/gtest.h>

#include "nn/gemm.h"

int main(int argc, char** argv) {
    calligraphy::nn::initialiseBlas();
    testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
