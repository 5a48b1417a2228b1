# SPDX-License-Identifier: Apache-2.0
# The Qt Widgets studio. Depends on the engine's public headers only (never OpenCV, Eigen or
# Bullet). User-visible strings go through tr(); translations/ scans this folder with lupdate.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
add_library(calligraphy_ui STATIC
  licences.qrc
  studio_app.cpp
  language.cpp
  main_window.cpp
  dataset/character_view.cpp
  dataset/dataset_browser.cpp
  dataset/gray_image_conversion.cpp
  dataset/outline_painter_path.cpp
  dataset/pixel_image_view.cpp
  dataset/display_names.cpp
  dataset/stroke_detail_panel.cpp
  dataset/stroke_filter_model.cpp
  dataset/stroke_list_model.cpp
  arm/arm_panel.cpp
  arm/arm_view.cpp
  character_writing/characters_panel.cpp
  evaluator/evaluator_panel.cpp
  evolution/evolution_panel.cpp
  evolution/fitness_chart.cpp
  gallery/envelope_view.cpp
  gallery/gallery_panel.cpp
  practice/grade_words.cpp
  practice/practice_board.cpp
  practice/practice_canvas.cpp
  practice/practice_history_chart.cpp
  practice/practice_panel.cpp
  practice/practice_quiz.cpp
  session/gallery_export.cpp
  session/studio_session.cpp
  session/studio_session_characters.cpp
  session/studio_session_practice.cpp
  session/worker_threads.cpp
  session/writing_playback.cpp
  teaching/practice_grid_view.cpp
  teaching/teaching_window.cpp
  widgets/image_grid.cpp
  widgets/empty_state.cpp
  widgets/run_selector.cpp
  widgets/setting_spin_box.cpp
  widgets/stroke_readout_text.cpp
)
calligraphy_target(calligraphy_ui)
target_include_directories(calligraphy_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(calligraphy_ui
  PUBLIC calligraphy_engine Qt5::Widgets Qt5::Charts
  PRIVATE calligraphy_translations)
# Qt Widgets is in most of the panels (cmake/CalligraphyPrecompiledHeaders.cmake; not Eigen,
# which ui/ reaches only through the engine's headers).
calligraphy_precompile_headers(calligraphy_ui QtWidgets algorithm string vector)
