# SPDX-License-Identifier: Apache-2.0
foreach(test stroke_types type_models placement orientation character_text refinement
             refined_character text_sheet
             simulated_writing)
  calligraphy_add_test(NAME characters_${test}_test LABELS unit SOURCES ${test}_test.cpp
    LIBS calligraphy_engine)
endforeach()
# All 6,807 characters, twice: the same code as the tests above, 6,807 times, so the sanitizer
# build leaves it out (label `exhaustive`; tools/build-and-test.sh), and does not build it.
if(NOT CALLIGRAPHY_SANITIZE)
  calligraphy_add_test(NAME characters_all_characters_test LABELS unit exhaustive
    SOURCES all_characters_test.cpp LIBS calligraphy_engine)
endif()
