target_sources(calligraphy_engine PRIVATE
  autoencoder.cpp
  evaluator_training.cpp
  graded_strokes.cpp
  verification.cpp
  model_file.cpp
  stroke_evaluator.cpp
  stroke_score.cpp
  stroke_type_classifier.cpp
)
target_link_libraries(calligraphy_engine PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_link_libraries(calligraphy_engine PRIVATE opencv_core opencv_imgproc)
