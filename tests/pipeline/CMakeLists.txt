# SPDX-License-Identifier: Apache-2.0
calligraphy_add_test(NAME run_config_test LABELS unit
  SOURCES run_config_test.cpp LIBS calligraphy_engine)

calligraphy_add_test(NAME evaluator_cache_test LABELS unit
  SOURCES evaluator_cache_test.cpp LIBS calligraphy_engine)

calligraphy_add_test(NAME report_parts_test LABELS unit
  SOURCES report_parts_test.cpp LIBS calligraphy_engine opencv_core opencv_imgcodecs)

calligraphy_add_test(NAME settings_table_test LABELS unit
  SOURCES settings_table_test.cpp LIBS calligraphy_engine nlohmann_json::nlohmann_json)

calligraphy_add_test(NAME main_job_tasks_test LABELS unit
  SOURCES main_job_tasks_test.cpp LIBS calligraphy_engine nlohmann_json::nlohmann_json)
