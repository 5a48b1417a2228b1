# SPDX-License-Identifier: Apache-2.0
# The report's figures drawn as images (Fig. 6 box plots, Fig. 7 fitness curves, the mean path).
calligraphy_engine_module(SOURCES
  box_plot.cpp
  fitness_plot.cpp
  mean_path_plot.cpp
  plot_text.cpp
  width_profile_plot.cpp
  PUBLIC trajectory
  PRIVATE core
  PRIVATE_HEADERS plot_text.h
)
target_link_libraries(calligraphy_plot PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
