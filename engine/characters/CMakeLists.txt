# SPDX-License-Identifier: Apache-2.0
# Whole characters (docs/characters.md): every stroke type of the dataset, composition of a
# character from the learned models, the arm writing it in a character box, and its ink measured
# against the font's glyph. OpenCV only behind the .cpp files (filling, distance transforms).
calligraphy_engine_module(SOURCES
  benchmark_set.cpp
  character_composition.cpp
  character_evaluation.cpp
  character_models.cpp
  character_sheet.cpp
  character_text.cpp
  character_writer.cpp
  em_square.cpp
  ink_metrics.cpp
  outline_width.cpp
  procrustes.cpp
  refined_character.cpp
  round_pen.cpp
  stroke_placement.cpp
  stroke_blob_check.cpp
  stroke_refinement.cpp
  stroke_types.cpp
  text_sheet.cpp
  text_writing.cpp
  PUBLIC core learning machine robot strokes trajectory PRIVATE grading io
)
target_link_libraries(calligraphy_characters PRIVATE opencv_core opencv_imgproc)
# Most of this module's files include Eigen (cmake/CalligraphyPrecompiledHeaders.cmake).
calligraphy_precompile_headers(calligraphy_characters Eigen/Core algorithm string vector)
