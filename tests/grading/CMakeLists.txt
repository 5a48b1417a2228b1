# SPDX-License-Identifier: Apache-2.0
foreach(test quiz_check stroke_grade example_file model_agreement)
  calligraphy_add_test(NAME grading_${test}_test LABELS unit SOURCES ${test}_test.cpp
    LIBS calligraphy_engine)
endforeach()
