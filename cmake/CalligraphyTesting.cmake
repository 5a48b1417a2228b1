# SPDX-License-Identifier: Apache-2.0
# calligraphy_add_test(NAME <name> LABELS <label>… SOURCES <file>… [LIBS <target>…])
# One GoogleTest executable per concept, registered with CTest under its labels:
#   unit (engine, fast), ui (Qt, offscreen), e2e (the calligraphy-studio binary), gl, slow.
# Runs from the test's build folder with CALLIGRAPHY_SOURCE_DIR / CALLIGRAPHY_STUDIO set, and
# CALLIGRAPHY_TEST_SCRATCH_DIR for its scratch files (support/test_files.h freshFolder).
find_package(GTest REQUIRED)
# Every test's main(): the engine's start-up set-up (nn::initialiseBlas), then GoogleTest.
add_library(calligraphy_test_main STATIC ${PROJECT_SOURCE_DIR}/tests/support/test_main.cpp)
calligraphy_target(calligraphy_test_main)
target_link_libraries(calligraphy_test_main PUBLIC GTest::gtest PRIVATE calligraphy_engine)

# What every test is compiled with; the test main too, so that the tests can share its
# precompiled headers (GoogleTest, Eigen, nlohmann/json and the standard library's usual).
function(calligraphy_test_compile_settings target)
  calligraphy_target(${target})
  # Shared helpers live in tests/support/ (#include "support/…").
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${target} PRIVATE
    CALLIGRAPHY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CALLIGRAPHY_TEST_SCRATCH_DIR="${PROJECT_BINARY_DIR}/test-scratch"
    CALLIGRAPHY_STUDIO="$<TARGET_FILE:calligraphy-studio>")
endfunction()
calligraphy_test_compile_settings(calligraphy_test_main)
target_link_libraries(calligraphy_test_main PRIVATE Eigen3::Eigen)
calligraphy_precompile_headers(calligraphy_test_main gtest/gtest.h Eigen/Core nlohmann/json.hpp
  algorithm filesystem fstream map string vector)

# NO_PRECOMPILED_HEADERS: for a test compiled with other flags or definitions than the rest
# (Qt's, a ThreadSanitizer build), which cannot use the test main's precompiled headers.
function(calligraphy_add_test)
  cmake_parse_arguments(ARG "NO_PRECOMPILED_HEADERS" "NAME" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  calligraphy_test_compile_settings(${ARG_NAME})
  target_link_libraries(${ARG_NAME} PRIVATE GTest::gtest calligraphy_test_main ${ARG_LIBS})
  if(NOT ARG_NO_PRECOMPILED_HEADERS AND NOT ARG_LIBS MATCHES "Qt5::|calligraphy_ui")
    calligraphy_reuse_precompiled_headers(${ARG_NAME} calligraphy_test_main)
  endif()
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 600)
endfunction()
