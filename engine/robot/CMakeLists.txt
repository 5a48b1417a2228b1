# SPDX-License-Identifier: Apache-2.0
# The robot that writes (§3.4): the arm of Table 2 and its kinematics, the Bullet simulation,
# the brush, the paper and the camera, and the two writers behind one interface.
calligraphy_engine_module(SOURCES
  arm_model.cpp
  arm_simulation.cpp
  brush.cpp
  camera.cpp
  kinematic_writer.cpp
  simulated_writer.cpp
  stamp_raster.cpp
  stroke_writer.cpp
  writing_motion.cpp
  writing_setup.cpp
  PUBLIC core trajectory PRIVATE strokes
  PRIVATE_HEADERS stamp_raster.h
)
# The stamping kernels must agree to the bit: no fused multiply-adds in either (see the file).
set_source_files_properties(stamp_raster.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off"
  SKIP_PRECOMPILE_HEADERS ON)  # its own flags make the module's precompiled header unusable
# Bullet only behind arm_simulation.cpp; its headers as system headers (they do not build
# cleanly with our warnings).
find_package(Bullet REQUIRED)
target_include_directories(calligraphy_robot SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(calligraphy_robot PUBLIC Eigen3::Eigen
  PRIVATE ${BULLET_LIBRARIES} opencv_core opencv_imgproc)
# Most of this module's files include Eigen (cmake/CalligraphyPrecompiledHeaders.cmake).
calligraphy_precompile_headers(calligraphy_robot Eigen/Core algorithm string vector)
