#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds the libFuzzer harnesses (CMake preset `fuzz`: clang-14, ASan + UBSan), makes their seed
# corpora from the repository's real files, replays the saved regressions, then runs each
# harness for SECONDS (default 20). Exits non-zero on the first crash, leak, timeout or
# out-of-memory; the input that did it is saved as build/fuzz/crashes/<harness>-….
#
#   bash tools/fuzz.sh [SECONDS] [HARNESS…]      e.g. bash tools/fuzz.sh 3600 checkpoint
#
# The harnesses run side by side, FUZZ_JOBS at a time (default: the core count), each for SECONDS
# on a core of its own; their output is printed once all have ended, harness by harness.
# The corpora (build/fuzz/corpus/<harness>/) grow across runs: each run starts from what the
# earlier ones found. FUZZ_SEED=N fixes libFuzzer's random seed (CI's run, from the seeds of a
# clean clone, then tries the same inputs every time; unset, every run explores afresh).
# FUZZ_TREE=asan runs the harnesses of the sanitizer build instead (the asan preset builds them
# beside the tests, counting edges only: what CI's short run uses, so that it compiles the engine
# once less); the default, fuzz, is the fully instrumented build for long runs. See
# docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-20}
shift || true
all=(dataset_file model_file checkpoint run_config trajectory_json learned_model brush_profile
     project_file practice_log image_import calibration_photo file_bundle machine_program
     dataset_build)
harnesses=("${all[@]}")
[[ $# -eq 0 ]] || harnesses=("$@")

tree=${FUZZ_TREE:-fuzz}
case $tree in
  fuzz) cmake --preset fuzz >/dev/null ;;
  asan) [[ -f build/asan/CMakeCache.txt ]] || cmake --preset asan >/dev/null ;;
  *) echo "fuzz: FUZZ_TREE must be fuzz or asan (got '$tree')" >&2; exit 2 ;;
esac
# Target calligraphy_fuzzers: the harnesses and the seed maker with the engine modules they
# link; naming harnesses builds just those.
if [[ $# -eq 0 ]]; then
  cmake --build --preset "$tree" --target calligraphy_fuzzers
else
  cmake --build --preset "$tree" --target fuzz_seeds "${harnesses[@]/#/fuzz_}"
fi

build=build/fuzz  # the corpora, seeds and crashes, whichever tree runs
bin=build/$tree/tests/fuzz
seeds=$build/seeds
rm -rf "$seeds"
"$bin/fuzz_seeds" "$seeds"
mkdir -p "$seeds"/{run_config,trajectory_json,image_import,calibration_photo}
cp resources/config/*.json "$seeds/run_config/"
cp resources/trajectories/*.json "$seeds/trajectory_json/"
cp tests/render/golden/*.png tests/robot/golden/*.png "$seeds/image_import/"
cp tests/robot/golden/*.png "$seeds/calibration_photo/"
mkdir -p "$build/crashes"

# One harness: its saved regressions replayed, then SECONDS of fuzzing (each step checked
# by hand: errexit does not hold inside the `&&` it is called from). Its output goes to
# $logs/<harness>.log, printed when every harness has ended, in the order above.
fuzz_one() {
  local harness=$1
  local corpus=$build/corpus/$harness
  mkdir -p "$corpus" "$seeds/$harness"
  local options=(-timeout=60 -rss_limit_mb=4096 -print_final_stats=1
                 -artifact_prefix="$build/crashes/$harness-" -seed="${FUZZ_SEED:-0}")
  # An evaluator model is 21 MB, one run a second: fuzz its first 64 KiB (the header and the
  # tensor table, where the structure is; the resealing keeps the checksum right).
  [[ $harness != model_file ]] || options+=(-max_len=65536)
  local regressions=(tests/fuzz/regressions/"$harness"/*)
  if [[ -e "${regressions[0]}" ]]; then
    echo "fuzz: $harness: replaying ${#regressions[@]} saved regression input(s)"
    "$bin/fuzz_$harness" "${options[@]}" "${regressions[@]}" || return 1
  fi
  echo "fuzz: $harness: $seconds s"
  "$bin/fuzz_$harness" "${options[@]}" -max_total_time="$seconds" "$corpus" "$seeds/$harness" ||
    return 1
}

# A harness is one process on one core for SECONDS: FUZZ_JOBS of them at a time (default: one
# per core), so that each still gets its SECONDS of a whole core in a fraction of the wall time
# (CI's 14 harnesses × 10 s: 140 s one after the other, one of two cores idle; 70 s two at a time).
jobs=${FUZZ_JOBS:-$(nproc)}
logs=$build/logs
rm -rf "$logs"
mkdir -p "$logs"
running=0
for harness in "${harnesses[@]}"; do
  if ((running >= jobs)); then
    wait -n || true
    running=$((running - 1))
  fi
  (fuzz_one "$harness" >"$logs/$harness.log" 2>&1 && touch "$logs/$harness.passed") &
  running=$((running + 1))
done
wait
failed=()
for harness in "${harnesses[@]}"; do
  cat "$logs/$harness.log" >&2
  [[ -e "$logs/$harness.passed" ]] || failed+=("$harness")
done
if ((${#failed[@]} > 0)); then
  echo "fuzz: failed: ${failed[*]} (the input that did it: $build/crashes/)" >&2
  exit 1
fi
echo "fuzz: no crash in ${harnesses[*]}" >&2
