# SPDX-License-Identifier: Apache-2.0
# Machine programs (GRBL, uArm Swift Pro, Dobot Magician) from tool paths: what both the
# exports and the calibration sheet write for a real machine.
calligraphy_engine_module(SOURCES
  machine_program.cpp
  PRIVATE core
)
target_link_libraries(calligraphy_machine PUBLIC Eigen3::Eigen)
