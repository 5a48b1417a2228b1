# SPDX-License-Identifier: Apache-2.0
# ui tests: GoogleTest executables that run the studio's widgets on the offscreen platform
# with throwaway settings (ui_test_application.h).
add_library(calligraphy_ui_test_support STATIC ui_test_application.cpp)
calligraphy_target(calligraphy_ui_test_support)
target_include_directories(calligraphy_ui_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(calligraphy_ui_test_support PUBLIC Qt5::Widgets)

calligraphy_add_test(NAME ui_dataset_browser_test LABELS ui
  SOURCES dataset_browser_test.cpp
  LIBS calligraphy_ui calligraphy_ui_test_support Qt5::Test)
calligraphy_add_test(NAME ui_main_window_test LABELS ui
  SOURCES main_window_test.cpp
  LIBS calligraphy_ui calligraphy_ui_test_support Qt5::Test)
calligraphy_add_test(NAME ui_language_test LABELS ui
  SOURCES language_test.cpp
  LIBS calligraphy_ui calligraphy_ui_test_support Qt5::Test)

add_library(calligraphy_ui_tiny_evaluator STATIC tiny_evaluator.cpp)
calligraphy_target(calligraphy_ui_tiny_evaluator)
target_include_directories(calligraphy_ui_tiny_evaluator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(calligraphy_ui_tiny_evaluator PUBLIC calligraphy_engine)

calligraphy_add_test(NAME ui_studio_session_test LABELS ui
  SOURCES studio_session_test.cpp
  LIBS calligraphy_ui calligraphy_ui_test_support calligraphy_ui_tiny_evaluator Qt5::Test)
calligraphy_add_test(NAME ui_studio_panels_test LABELS ui
  SOURCES studio_panels_test.cpp
  LIBS calligraphy_ui calligraphy_ui_test_support calligraphy_ui_tiny_evaluator Qt5::Test)
calligraphy_add_test(NAME ui_practice_test LABELS ui
  SOURCES practice_test.cpp
  LIBS calligraphy_ui calligraphy_ui_test_support calligraphy_ui_tiny_evaluator Qt5::Test)
calligraphy_add_test(NAME ui_responsiveness_test LABELS ui
  SOURCES responsiveness_test.cpp
  LIBS calligraphy_ui calligraphy_ui_test_support calligraphy_ui_tiny_evaluator Qt5::Test)

# Not a test: the screenshot tour tools/screenshots.sh runs under Xvfb.
add_executable(calligraphy-screenshot-tour screenshot_tour.cpp)
calligraphy_target(calligraphy-screenshot-tour)
target_link_libraries(calligraphy-screenshot-tour PRIVATE calligraphy_ui Qt5::Test)
