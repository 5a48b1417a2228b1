# SPDX-License-Identifier: Apache-2.0
# libFuzzer harnesses, one per reader of outside bytes (docs/reliability.md). Built only by
# the `fuzz` preset (clang-14; the engine with -fsanitize=fuzzer-no-link,address,undefined, the
# harnesses with -fsanitize=fuzzer), beside the engine and nothing else: no Qt, no tests.
# tools/fuzz.sh builds them, makes the seed corpora and runs each for a fixed time.

# Each harness links the engine modules its reader lives in (and what they use), not the whole
# engine: the fuzz build then compiles only what some harness runs (export/, the gallery writer,
# reads nothing from outside and is left out; the machine-program writer is fuzzed for the
# numbers it is given, machine_program).
set(_harness_modules
  "dataset_file=strokes" "model_file=evaluation" "checkpoint=learning" "run_config=pipeline"
  "trajectory_json=trajectory" "learned_model=learning" "brush_profile=calibration"
  "project_file=learning" "practice_log=learning" "image_import=strokes" "calibration_photo=calibration,io,robot"
  "file_bundle=core" "machine_program=machine" "dataset_build=strokes")
set(_harnesses)
foreach(entry IN LISTS _harness_modules)
  string(REGEX REPLACE "[=,]" ";" entry "${entry}")
  list(POP_FRONT entry name)
  list(TRANSFORM entry PREPEND calligraphy::)
  list(APPEND _harnesses ${name})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  calligraphy_target(fuzz_${name})
  # core: fuzz_support.h's InputError.
  target_link_libraries(fuzz_${name} PRIVATE calligraphy::core ${entry} ZLIB::ZLIB)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# The seed maker is an ordinary program (a main of its own), instrumented like the engine.
add_executable(fuzz_seeds fuzz_seeds.cpp)
calligraphy_target(fuzz_seeds)
target_link_libraries(fuzz_seeds PRIVATE calligraphy::calibration calligraphy::learning
                                         opencv_imgcodecs opencv_imgproc)
target_compile_definitions(fuzz_seeds PRIVATE CALLIGRAPHY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# What the fuzz preset builds (CMakePresets.json, buildPresets "fuzz": "targets"): the
# harnesses and the seed maker, and the engine modules they link, nothing else.
add_custom_target(calligraphy_fuzzers)
foreach(name IN LISTS _harnesses)
  add_dependencies(calligraphy_fuzzers fuzz_${name})
endforeach()
add_dependencies(calligraphy_fuzzers fuzz_seeds)
