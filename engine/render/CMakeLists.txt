# SPDX-License-Identifier: Apache-2.0
# The 3D scene (the paper's Fig. 3 / Fig. 9): arm, board with ink, table, drawn with OpenGL 3.3
# core through a table of loaded entry points (never gl* by name), so that the same code draws
# in the studio's QOpenGLWidget and headless in OSMesa. The engine links libOSMesa, never libGL.
calligraphy_engine_module(SOURCES
  gl_functions.cpp
  gl_program.cpp
  headless_context_osmesa.cpp
  mesh.cpp
  offscreen_renderer.cpp
  orbit_view.cpp
  scene_layout.cpp
  scene_renderer.cpp
  scene_shaders.cpp
  writing_render.cpp
  writing_video.cpp
  PUBLIC core robot strokes trajectory PRIVATE learning
)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY NAMES OSMesa REQUIRED)
target_include_directories(calligraphy_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(calligraphy_render PRIVATE ${OSMESA_LIBRARY})
# The writing video: OpenCV's VideoWriter (FFmpeg for MP4, its own MJPG/AVI writer otherwise).
find_package(OpenCV 4 REQUIRED COMPONENTS videoio)
target_link_libraries(calligraphy_render PRIVATE opencv_core opencv_imgproc opencv_videoio)
# Most of this module's files include Eigen (cmake/CalligraphyPrecompiledHeaders.cmake).
calligraphy_precompile_headers(calligraphy_render Eigen/Core algorithm string vector)
