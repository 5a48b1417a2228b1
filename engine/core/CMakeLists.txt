target_sources(calligraphy_engine PRIVATE
  atomic_file.cpp
  byte_stream.cpp
  folder_lock.cpp
  image_grid.cpp
  json_reading.cpp
  statistics.cpp
  parallel.cpp
  sealed_file.cpp
)
target_link_libraries(calligraphy_engine PRIVATE ZLIB::ZLIB)
