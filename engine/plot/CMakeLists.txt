target_sources(calligraphy_engine PRIVATE
  box_plot.cpp
  fitness_plot.cpp
  mean_path_plot.cpp
)
target_link_libraries(calligraphy_engine PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
