# SPDX-License-Identifier: Apache-2.0
# Grading what a student writes: the stroke-order quiz check against the character's medians
# (no model: path_measures, quiz_check), and the brushwork grade — the stroke written with the
# robot's brush, read by the evaluators and the stroke-type classifier. Below characters/, so
# that composition can check that a placed stroke is still its stroke.
calligraphy_engine_module(SOURCES
  grade_json.cpp
  grading_models.cpp
  path_measures.cpp
  pen_stroke.cpp
  quiz_check.cpp
  stroke_grade.cpp
  PUBLIC core strokes trajectory evaluation robot
)
target_link_libraries(calligraphy_grading PRIVATE nlohmann_json::nlohmann_json)
