# SPDX-License-Identifier: Apache-2.0
calligraphy_engine_module(SOURCES
  brushwork.cpp
  differential_evolution.cpp
  learn_checkpoint.cpp
  learn_memory.cpp
  learned_model.cpp
  learned_styles.cpp
  path_genome.cpp
  practice_log.cpp
  learning_run_folder.cpp
  median_table.cpp
  model_gallery.cpp
  model_json_values.cpp
  stroke_fitness.cpp
  stroke_learner.cpp
  stroke_priors.cpp
  stroke_style.cpp
  style_archive.cpp
  stroke_type_cache.cpp
  stroke_type_check.cpp
  stroke_type_training.cpp
  studio_project.cpp
  test_problems.cpp
  trajectory_model.cpp
  PUBLIC core evaluation robot strokes trajectory PRIVATE io
  PRIVATE_HEADERS model_json_values.h
)
target_link_libraries(calligraphy_learning PRIVATE nlohmann_json::nlohmann_json)
# The class fitness measures every written sample here (distances between paths): without
# errno, std::sqrt is one instruction the vectoriser can use. Results are unchanged (sqrt is
# exactly rounded either way); only errno would have been set, and nothing reads it.
# (Its own flags make a precompiled header of the module's unusable: it parses the headers.)
set_source_files_properties(stroke_priors.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno"
  SKIP_PRECOMPILE_HEADERS ON)
# The same for the medians' distances, and no fused multiply-adds: the AVX-512 clone must round
# every step as the scalar one does (GCC would contract dx·dx + dy·dy where AVX-512 has FMA).
set_source_files_properties(median_table.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off" SKIP_PRECOMPILE_HEADERS ON)
# Most of this module's files include Eigen (cmake/CalligraphyPrecompiledHeaders.cmake).
calligraphy_precompile_headers(calligraphy_learning Eigen/Core nlohmann/json.hpp algorithm filesystem string
  vector)
