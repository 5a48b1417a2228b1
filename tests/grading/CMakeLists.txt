foreach(test quiz_check stroke_grade example_file)
  calligraphy_add_test(NAME grading_${test}_test LABELS unit SOURCES ${test}_test.cpp
    LIBS calligraphy_engine)
endforeach()
