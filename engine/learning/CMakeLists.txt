target_sources(calligraphy_engine PRIVATE
  differential_evolution.cpp
  learn_checkpoint.cpp
  learn_memory.cpp
  learned_model.cpp
  learning_run_folder.cpp
  stroke_fitness.cpp
  stroke_learner.cpp
  stroke_type_check.cpp
  test_problems.cpp
  trajectory_model.cpp
)
target_link_libraries(calligraphy_engine PRIVATE nlohmann_json::nlohmann_json)
