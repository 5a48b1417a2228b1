# SPDX-License-Identifier: Apache-2.0
# Image files (PNG, JPEG, BMP, TIFF, PNM in; PNG out), grey and colour.
calligraphy_engine_module(SOURCES
  color_image_file.cpp
  image_file.cpp
  image_format.cpp
  image_header.cpp
  opencv_codec.cpp
  raster_headers.cpp
  PUBLIC core
  PRIVATE_HEADERS opencv_codec.h raster_headers.h
)
target_link_libraries(calligraphy_io PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
