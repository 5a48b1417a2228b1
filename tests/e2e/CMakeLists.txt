# SPDX-License-Identifier: Apache-2.0
calligraphy_add_test(NAME batch_dataset_test LABELS e2e SOURCES batch_dataset_test.cpp
  LIBS calligraphy_engine nlohmann_json::nlohmann_json)
target_include_directories(batch_dataset_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
calligraphy_add_test(NAME batch_write_test LABELS e2e SOURCES batch_write_test.cpp
  LIBS calligraphy_engine)
target_include_directories(batch_write_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The shipped dataset must be exactly what the pinned npm packages give. Skipped (exit 77)
# where the packages are not installed (tools/setup.sh installs them).
add_test(NAME dataset_rebuild_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dataset_rebuild_test.sh $<TARGET_FILE:calligraphy-studio>)
set_tests_properties(dataset_rebuild_test PROPERTIES LABELS e2e SKIP_RETURN_CODE 77 TIMEOUT 300)

calligraphy_add_test(NAME batch_evaluator_test LABELS e2e SOURCES batch_evaluator_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(batch_evaluator_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

calligraphy_add_test(NAME batch_learn_test LABELS e2e SOURCES batch_learn_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(batch_learn_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

calligraphy_add_test(NAME batch_run_test LABELS e2e SOURCES batch_run_test.cpp
  LIBS calligraphy_engine nlohmann_json::nlohmann_json)
target_include_directories(batch_run_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

calligraphy_add_test(NAME batch_render_test LABELS e2e SOURCES batch_render_test.cpp
  LIBS calligraphy_engine opencv_videoio)

find_package(EXPAT REQUIRED)
calligraphy_add_test(NAME batch_export_test LABELS e2e SOURCES batch_export_test.cpp
  LIBS calligraphy_engine nlohmann_json::nlohmann_json EXPAT::EXPAT)
calligraphy_add_test(NAME batch_calibrate_test LABELS e2e SOURCES batch_calibrate_test.cpp
  LIBS nlohmann_json::nlohmann_json)

calligraphy_add_test(NAME batch_bad_input_test LABELS e2e SOURCES batch_bad_input_test.cpp
  LIBS calligraphy_engine opencv_imgcodecs ZLIB::ZLIB)

calligraphy_add_test(NAME batch_write_text_test LABELS e2e SOURCES batch_write_text_test.cpp)

calligraphy_add_test(NAME settings_bounds_test LABELS e2e SOURCES settings_bounds_test.cpp
  LIBS calligraphy_engine)
target_include_directories(settings_bounds_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

calligraphy_add_test(NAME batch_run_classes_test LABELS e2e SOURCES batch_run_classes_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(batch_run_classes_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# calligraphy-mpi under mpirun (label mpi: not under the sanitizers, whose leak checker reports
# Open MPI's own allocations; the asan preset builds neither, CALLIGRAPHY_BUILD_MPI).
if(TARGET calligraphy-mpi)
  calligraphy_add_test(NAME mpi_run_test LABELS e2e mpi SOURCES mpi_run_test.cpp
    LIBS calligraphy_engine nlohmann_json::nlohmann_json)
  target_include_directories(mpi_run_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(mpi_run_test PRIVATE CALLIGRAPHY_MPI="$<TARGET_FILE:calligraphy-mpi>")
endif()

calligraphy_add_test(NAME batch_grade_test LABELS e2e SOURCES batch_grade_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(batch_grade_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# A hostile probe's cases: full disks (small tmpfs mounts, skipped where mounting is not allowed), the
# user's folders, output places, machine-program numbers and the weak spots, all refused before
# any work (no training, no learning).
calligraphy_add_test(NAME batch_reliability_test LABELS e2e SOURCES batch_reliability_test.cpp
  LIBS calligraphy_engine)
target_include_directories(batch_reliability_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
