# SPDX-License-Identifier: Apache-2.0
# Foundations every module may use: errors, images, files written atomically, the thread pool,
# statistics, CSV numbers. Uses no other module.
calligraphy_engine_module(SOURCES
  atomic_file.cpp
  byte_stream.cpp
  csv_number.cpp
  file_bundle.cpp
  folder_lock.cpp
  image_grid.cpp
  json_reading.cpp
  json_section_reader.cpp
  statistics.cpp
  parallel.cpp
  process_identity.cpp
  process_scratch.cpp
  run_folder_layout.cpp
  sealed_file.cpp
  setting.cpp
  settings_table.cpp
  PRIVATE_HEADERS json_reading.h json_section_reader.h opencv_image.h setting_field_json.h
)
target_link_libraries(calligraphy_core PUBLIC Threads::Threads PRIVATE ZLIB::ZLIB)
