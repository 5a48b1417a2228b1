#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The README's test command: installs what is needed, checks formatting and licence headers,
# builds, and runs the whole test suite —
# the release build (unit, e2e and ui tests; the GUI tests use Qt's offscreen platform), then
# the .deb installed and run (tools/test-deb.sh), then the engine and batch tests again under
# AddressSanitizer + UndefinedBehaviorSanitizer, then a short run of each fuzzer.
# .ci/run calls exactly this. Exits non-zero when any test fails.
set -euo pipefail
cd "$(dirname "$0")/.."

# Each phase says how long it took, so that CI's time can be read off its log.
started=$SECONDS
phase() {
  local name=$1 since=$SECONDS
  shift
  "$@"
  echo "build-and-test: $name: $((SECONDS - since)) s (total $((SECONDS - started)) s)" >&2
}

phase setup bash tools/setup.sh
# Seconds, before anything is built: every tracked C++ source clang-formatted, every source,
# script and CMake file with its licence header. (The manual's checks are ctest tests,
# docs_generated_test and docs_check_test, in the release tests below.)
phase "format check" bash tools/check-format.sh
phase "licence check" bash tools/check-spdx.sh

phase "release configure" cmake --preset release
phase "release build" cmake --build --preset release
phase "release tests" ctest --preset release
# The Debian package: built, installed with apt-get, run from /usr/bin, removed (needs root).
phase "package" env RUN=tiny bash tools/test-deb.sh

# clang at -O1 with line tables: a third of GCC's -O2 -g build time under the sanitizers, the
# same checks. The exhaustive all-characters test runs in the release build only.
phase "asan configure" cmake --preset asan
phase "asan build" cmake --build --preset asan
phase "asan tests" ctest --preset asan --label-regex 'unit|e2e' --label-exclude 'exhaustive|mpi'

# Every reader of outside bytes under libFuzzer (clang, ASan + UBSan) for 10 s each, one per
# core at a time, after replaying the saved regression inputs (docs/reliability.md). With a fixed seed: CI tries
# the same inputs every run, so that no submission fails on a fault found by chance in a reader
# it never touched (random exploration is the long runs' job: bash tools/fuzz.sh 3600). The
# harnesses come from the sanitizer build above (FUZZ_TREE=asan): no third engine build.
phase fuzz env FUZZ_SEED=1 FUZZ_TREE=asan bash tools/fuzz.sh 10
echo "build-and-test: all tests passed" >&2
