# SPDX-License-Identifier: Apache-2.0
calligraphy_add_test(NAME statistics_test LABELS unit SOURCES statistics_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME parallel_test LABELS unit SOURCES parallel_test.cpp LIBS calligraphy_engine)

# The pool again under ThreadSanitizer: its hand-offs are lock-free, and a race there would not
# show as a wrong sum every time. Built from the pool's own source (TSan mixes neither with the
# ASan build nor with an uninstrumented engine), so it costs seconds to build.
if(NOT CALLIGRAPHY_SANITIZE)
  calligraphy_add_test(NAME parallel_tsan_test LABELS unit NO_PRECOMPILED_HEADERS
    SOURCES parallel_test.cpp ${PROJECT_SOURCE_DIR}/engine/core/parallel.cpp)
  target_include_directories(parallel_tsan_test PRIVATE ${PROJECT_SOURCE_DIR}/engine)
  target_compile_options(parallel_tsan_test PRIVATE -fsanitize=thread)
  target_link_options(parallel_tsan_test PRIVATE -fsanitize=thread)
  set_tests_properties(parallel_tsan_test PROPERTIES ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1")
endif()
calligraphy_add_test(NAME json_reading_test LABELS unit SOURCES json_reading_test.cpp LIBS calligraphy_engine nlohmann_json::nlohmann_json)
calligraphy_add_test(NAME folder_lock_test LABELS unit SOURCES folder_lock_test.cpp LIBS calligraphy_engine ZLIB::ZLIB)
calligraphy_add_test(NAME byte_stream_test LABELS unit SOURCES byte_stream_test.cpp LIBS calligraphy_engine ZLIB::ZLIB)
calligraphy_add_test(NAME file_bundle_test LABELS unit SOURCES file_bundle_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME process_scratch_test LABELS unit SOURCES process_scratch_test.cpp LIBS calligraphy_engine)
calligraphy_add_test(NAME json_section_reader_test LABELS unit SOURCES json_section_reader_test.cpp LIBS calligraphy_engine nlohmann_json::nlohmann_json)
calligraphy_add_test(NAME run_folder_layout_test LABELS unit SOURCES run_folder_layout_test.cpp LIBS calligraphy_engine)
