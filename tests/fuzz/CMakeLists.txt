# libFuzzer harnesses, one per reader of outside bytes (README.md, "Reliability"). Built only by
# the `fuzz` preset (clang-14; the engine with -fsanitize=fuzzer-no-link,address,undefined, the
# harnesses with -fsanitize=fuzzer), beside the engine and nothing else: no Qt, no tests.
# tools/fuzz.sh builds them, makes the seed corpora and runs each for a fixed time.
# OpenBLAS's cblas.h (not a system include there) uses C99 _Complex, which clang warns about in
# C++; the warning is about a third-party header, not our code.
# (Source properties live in the directory that makes the target: each engine module's own.)
set_source_files_properties(${PROJECT_SOURCE_DIR}/engine/nn/gemm.cpp
  DIRECTORY ${PROJECT_SOURCE_DIR}/engine/nn PROPERTIES COMPILE_OPTIONS -Wno-c99-extensions)
# Warnings only clang gives, in files no harness is about: shown, not fatal here (the GCC builds
# keep -Werror). run_report.cpp: totals computed and never printed (-Wunused-but-set-variable).
set_source_files_properties(${PROJECT_SOURCE_DIR}/engine/pipeline/run_report.cpp
  DIRECTORY ${PROJECT_SOURCE_DIR}/engine/pipeline PROPERTIES COMPILE_OPTIONS -Wno-error)

set(_harnesses
  dataset_file model_file checkpoint run_config trajectory_json learned_model brush_profile
  image_import calibration_photo)
foreach(name IN LISTS _harnesses)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  calligraphy_target(fuzz_${name})
  target_link_libraries(fuzz_${name} PRIVATE calligraphy_engine ZLIB::ZLIB)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# The seed maker is an ordinary program (a main of its own), instrumented like the engine.
add_executable(fuzz_seeds fuzz_seeds.cpp)
calligraphy_target(fuzz_seeds)
target_link_libraries(fuzz_seeds PRIVATE calligraphy_engine opencv_imgcodecs opencv_imgproc)
target_compile_definitions(fuzz_seeds PRIVATE CALLIGRAPHY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
