# SPDX-License-Identifier: Apache-2.0
calligraphy_engine_module(SOURCES
  augmentation.cpp
  dataset_builder.cpp
  dataset_checks.cpp
  dataset_file.cpp
  dataset_limits.cpp
  embedded_dataset.cpp
  image_import.cpp
  normalization.cpp
  outline.cpp
  stroke_class.cpp
  stroke_dataset.cpp
  stroke_rendering.cpp
  training_sets.cpp
  PUBLIC core PRIVATE io
)
target_link_libraries(calligraphy_strokes PRIVATE
  opencv_core opencv_imgproc nlohmann_json::nlohmann_json ZLIB::ZLIB)

# The shipped dataset is linked in with .incbin (see embedded_dataset.cpp).
set(CALLIGRAPHY_DATASET_FILE "${PROJECT_SOURCE_DIR}/resources/dataset/strokes.csds")
if(EXISTS "${CALLIGRAPHY_DATASET_FILE}")
  # Source properties are per directory: attach them where the target is defined.
  set_source_files_properties(embedded_dataset.cpp PROPERTIES
    COMPILE_DEFINITIONS "CALLIGRAPHY_EMBEDDED_DATASET=\"${CALLIGRAPHY_DATASET_FILE}\""
    OBJECT_DEPENDS "${CALLIGRAPHY_DATASET_FILE}")
else()
  message(WARNING "No ${CALLIGRAPHY_DATASET_FILE}: the build has no embedded dataset "
                  "(make it with tools/rebuild-dataset.sh, then re-run CMake)")
endif()
