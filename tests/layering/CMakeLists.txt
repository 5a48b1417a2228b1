# SPDX-License-Identifier: Apache-2.0
# The layering holds (engine/CMakeLists.txt): compiled with strokes' include directories, an
# include of a module strokes may use (core, io) compiles and one of a module above it
# (learning, pipeline) does not. The same directories the build gives strokes' own sources.
add_test(NAME engine_layering_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_layering.sh ${CMAKE_CXX_COMPILER}
          "$<JOIN:$<TARGET_PROPERTY:calligraphy_strokes,INCLUDE_DIRECTORIES>,;>"
          "$<JOIN:$<TARGET_PROPERTY:calligraphy_strokes,INTERFACE_INCLUDE_DIRECTORIES>,;>"
  COMMAND_EXPAND_LISTS)
set_tests_properties(engine_layering_test PROPERTIES LABELS unit TIMEOUT 120)
