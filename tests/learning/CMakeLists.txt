# SPDX-License-Identifier: Apache-2.0
calligraphy_add_test(NAME differential_evolution_test LABELS unit
  SOURCES differential_evolution_test.cpp LIBS calligraphy_engine)

# The peer pagmo2 (Debian's libpagmo-dev) is a test dependency only, never the product's.
find_package(Pagmo REQUIRED)
calligraphy_add_test(NAME pagmo_comparison_test LABELS unit
  SOURCES pagmo_comparison_test.cpp LIBS calligraphy_engine Pagmo::pagmo)

calligraphy_add_test(NAME stroke_learner_test LABELS unit
  SOURCES stroke_learner_test.cpp LIBS calligraphy_engine)

calligraphy_add_test(NAME stroke_type_check_test LABELS unit
  SOURCES stroke_type_check_test.cpp LIBS calligraphy_engine)

calligraphy_add_test(NAME learned_model_test LABELS unit
  SOURCES learned_model_test.cpp LIBS calligraphy_engine)

calligraphy_add_test(NAME stroke_quality_test LABELS unit
  SOURCES stroke_quality_test.cpp LIBS calligraphy_engine)

calligraphy_add_test(NAME learn_checkpoint_test LABELS unit
  SOURCES learn_checkpoint_test.cpp LIBS calligraphy_engine ZLIB::ZLIB)

calligraphy_add_test(NAME learn_memory_test LABELS unit
  SOURCES learn_memory_test.cpp LIBS calligraphy_engine)

calligraphy_add_test(NAME path_genome_test LABELS unit
  SOURCES path_genome_test.cpp LIBS calligraphy_engine)

calligraphy_add_test(NAME studio_project_test LABELS unit
  SOURCES studio_project_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME practice_log_test LABELS unit
  SOURCES practice_log_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME stroke_type_cache_test LABELS unit
  SOURCES stroke_type_cache_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME style_archive_test LABELS unit
  SOURCES style_archive_test.cpp LIBS calligraphy_engine)

calligraphy_add_test(NAME median_table_test LABELS unit
  SOURCES median_table_test.cpp LIBS calligraphy_engine)

calligraphy_add_test(NAME brushwork_test LABELS unit
  SOURCES brushwork_test.cpp LIBS calligraphy_engine)
