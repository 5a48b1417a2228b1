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
function(calligraphy_add_test)
  cmake_parse_arguments(ARG "" "NAME" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  calligraphy_target(${ARG_NAME})
  target_link_libraries(${ARG_NAME} PRIVATE GTest::gtest calligraphy_test_main ${ARG_LIBS})
  # Shared helpers live in tests/support/ (#include "support/…").
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${ARG_NAME} PRIVATE
    CALLIGRAPHY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CALLIGRAPHY_TEST_SCRATCH_DIR="${PROJECT_BINARY_DIR}/test-scratch"
    CALLIGRAPHY_STUDIO="$<TARGET_FILE:calligraphy-studio>")
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 600)
endfunction()
