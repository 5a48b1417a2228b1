foreach(test quiz_check)
  calligraphy_add_test(NAME grading_${test}_test LABELS unit SOURCES ${test}_test.cpp
    LIBS calligraphy_engine)
endforeach()
