foreach(test stroke_types placement orientation all_characters character_text)
  calligraphy_add_test(NAME characters_${test}_test LABELS unit SOURCES ${test}_test.cpp
    LIBS calligraphy_engine)
endforeach()
