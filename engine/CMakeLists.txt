# The learning engine: no Qt. OpenCV, zlib and nlohmann-json stay PRIVATE: their types never
# appear in a public header.
add_library(calligraphy_engine STATIC
  core/atomic_file.cpp
  core/byte_stream.cpp
  core/image_grid.cpp
  core/parallel.cpp
  io/image_file.cpp
  strokes/augmentation.cpp
  strokes/dataset_builder.cpp
  strokes/dataset_file.cpp
  strokes/embedded_dataset.cpp
  strokes/image_import.cpp
  strokes/normalization.cpp
  strokes/outline.cpp
  strokes/stroke_class.cpp
  strokes/stroke_dataset.cpp
  strokes/stroke_rendering.cpp
  strokes/training_sets.cpp
)
calligraphy_target(calligraphy_engine)
target_include_directories(calligraphy_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(calligraphy_engine
  PUBLIC Threads::Threads
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json ZLIB::ZLIB)

# The shipped dataset is linked in with .incbin (see strokes/embedded_dataset.cpp).
set(CALLIGRAPHY_DATASET_FILE "${PROJECT_SOURCE_DIR}/resources/dataset/strokes.csds")
if(EXISTS "${CALLIGRAPHY_DATASET_FILE}")
  set_source_files_properties(strokes/embedded_dataset.cpp PROPERTIES
    COMPILE_DEFINITIONS "CALLIGRAPHY_EMBEDDED_DATASET=\"${CALLIGRAPHY_DATASET_FILE}\""
    OBJECT_DEPENDS "${CALLIGRAPHY_DATASET_FILE}")
else()
  message(WARNING "No ${CALLIGRAPHY_DATASET_FILE}: the build has no embedded dataset "
                  "(make it with tools/rebuild-dataset.sh, then re-run CMake)")
endif()
