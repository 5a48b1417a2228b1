# SPDX-License-Identifier: Apache-2.0
# The manual (docs/) and its checks.
#   calligraphy_update_docs   rewrites the generated parts of the manual from the program:
#                             docs/cli.md (every batch command's --help) and the settings rows
#                             of docs/configuration.md (engine/core/settings_table.h); see
#                             cmake/GenerateDocs.cmake. Run it after changing a help text or a
#                             setting, and commit the result.
#   docs_generated_test       (ctest, label unit) fails while those files are not what the
#                             program says.
#   docs_check_test           (ctest, label e2e) tools/check-docs.py: no dead internal link in
#                             README.md, CHANGELOG.md, CONTRIBUTING.md and docs/, and every
#                             command of the README's quick start runs, at tiny scale.
# Both tests run the release build's binary only: not in a sanitizer build (whose binary would
# run them slowly under ASan for no new check) nor a build without the studio, whose --help
# differs.
add_executable(calligraphy-settings-reference "${PROJECT_SOURCE_DIR}/tools/docs/settings_reference.cpp")
calligraphy_target(calligraphy-settings-reference)
target_link_libraries(calligraphy-settings-reference PRIVATE calligraphy::core)

set(_docs_command ${CMAKE_COMMAND} -DSTUDIO=$<TARGET_FILE:calligraphy-studio>
    -DSETTINGS=$<TARGET_FILE:calligraphy-settings-reference> -DSOURCE_DIR=${PROJECT_SOURCE_DIR})
add_custom_target(calligraphy_update_docs
  COMMAND ${_docs_command} -DMODE=update -P "${PROJECT_SOURCE_DIR}/cmake/GenerateDocs.cmake"
  DEPENDS calligraphy-studio calligraphy-settings-reference
  COMMENT "Writing docs/cli.md and docs/configuration.md's settings table from the program"
  VERBATIM)

if(CALLIGRAPHY_BUILD_TESTS AND CALLIGRAPHY_BUILD_UI AND NOT CALLIGRAPHY_SANITIZE)
  add_test(NAME docs_generated_test
    COMMAND ${_docs_command} -DMODE=check -DOUTPUT_DIR=${PROJECT_BINARY_DIR}/docs-generated
            -P "${PROJECT_SOURCE_DIR}/cmake/GenerateDocs.cmake")
  set_tests_properties(docs_generated_test PROPERTIES LABELS unit TIMEOUT 120)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME docs_check_test
    COMMAND ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/tools/check-docs.py"
            --studio $<TARGET_FILE:calligraphy-studio>
            --scratch "${PROJECT_BINARY_DIR}/test-scratch/docs-check")
  set_tests_properties(docs_check_test PROPERTIES LABELS e2e TIMEOUT 300)
endif()
