# SPDX-License-Identifier: Apache-2.0
calligraphy_add_test(NAME trajectory_test LABELS unit SOURCES trajectory_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME arm_kinematics_test LABELS unit SOURCES arm_kinematics_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME arm_simulation_test LABELS unit SOURCES arm_simulation_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME brush_test LABELS unit SOURCES brush_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME stamp_raster_test LABELS unit SOURCES stamp_raster_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME camera_test LABELS unit SOURCES camera_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME stroke_writer_test LABELS unit SOURCES stroke_writer_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME writing_motion_test LABELS unit SOURCES writing_motion_test.cpp LIBS calligraphy_engine)
