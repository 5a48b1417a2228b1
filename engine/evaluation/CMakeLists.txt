# SPDX-License-Identifier: Apache-2.0
calligraphy_engine_module(SOURCES
  autoencoder.cpp
  evaluator_training.cpp
  graded_strokes.cpp
  verification.cpp
  model_file.cpp
  stroke_evaluator.cpp
  stroke_score.cpp
  stroke_type_classifier.cpp
  PUBLIC core nn strokes
)
target_link_libraries(calligraphy_evaluation PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_link_libraries(calligraphy_evaluation PRIVATE opencv_core opencv_imgproc)
