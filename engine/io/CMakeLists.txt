target_sources(calligraphy_engine PRIVATE
  color_image_file.cpp
  image_file.cpp
  image_header.cpp
)
target_link_libraries(calligraphy_engine PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
