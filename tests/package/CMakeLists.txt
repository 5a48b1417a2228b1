# SPDX-License-Identifier: Apache-2.0
# The engine as others use it: installed into a scratch prefix, examples/ configured against it
# with find_package(CalligraphyEngine), built and run on a real evaluator and image, and its
# score compared with `--batch score`'s (test_installed_engine.sh).
add_test(NAME engine_package_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_installed_engine.sh)
set_tests_properties(engine_package_test PROPERTIES LABELS package TIMEOUT 600
  ENVIRONMENT "CMAKE_COMMAND=${CMAKE_COMMAND};BUILD_DIR=${PROJECT_BINARY_DIR};SOURCE_DIR=${PROJECT_SOURCE_DIR};STUDIO=$<TARGET_FILE:calligraphy-studio>;GENERATOR=${CMAKE_GENERATOR};SCRATCH=${PROJECT_BINARY_DIR}/test-scratch/engine_package")
