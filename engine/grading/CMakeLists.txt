# Grading what a student writes: the stroke-order quiz check against the character's medians
# (no model), and the brushwork grade from the evaluators and the stroke-type classifier. Below
# characters/, so that composition can check that a placed stroke is still its stroke.
calligraphy_engine_module(SOURCES
  path_measures.cpp
  quiz_check.cpp
  PUBLIC core strokes
)
