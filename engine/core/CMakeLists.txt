target_sources(calligraphy_engine PRIVATE
  atomic_file.cpp
  byte_stream.cpp
  image_grid.cpp
  statistics.cpp
  parallel.cpp
  sealed_file.cpp
)
target_link_libraries(calligraphy_engine PRIVATE ZLIB::ZLIB)
