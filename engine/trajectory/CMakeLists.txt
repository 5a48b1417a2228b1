# SPDX-License-Identifier: Apache-2.0
# Trajectories: the sampled points of the paper's Eq. 11, their ordering, the smooth timed path
# the arm follows, and Eq. 15 (stroke frame → board frame).
calligraphy_engine_module(SOURCES
  board_mapping.cpp
  smooth_path.cpp
  stroke_trajectory.cpp
  timed_path.cpp
  trajectory_json.cpp
  PRIVATE core
)
target_link_libraries(calligraphy_trajectory PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
