#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# engine_package_test (CTest, label `package`): the installed engine package, used as a stranger
# would. Needs CMAKE_COMMAND, BUILD_DIR, SOURCE_DIR, STUDIO, GENERATOR, SCRATCH (CMakeLists.txt).
set -euo pipefail
fail() { echo "engine_package_test: FAILED: $*" >&2; exit 1; }

rm -rf "$SCRATCH" && mkdir -p "$SCRATCH"
prefix="$SCRATCH/prefix"

# 1. Install the engine's headers, libraries and CMake package (not the studio) into a prefix.
"$CMAKE_COMMAND" --install "$BUILD_DIR" --prefix "$prefix" --component Development >/dev/null
[[ -f "$prefix/lib/cmake/CalligraphyEngine/CalligraphyEngineConfig.cmake" ]] ||
  fail "no CalligraphyEngineConfig.cmake installed"
# The private libraries must not show in a public header (CONTRIBUTING.md, "Dependency rules").
if grep -rlE '#include <(opencv2|Bullet|btBullet|GL/osmesa|cairo|cblas|nlohmann|zlib)' "$prefix/include"; then
  fail "an installed header includes a private dependency (above)"
fi

# 2. examples/ against the installed package only.
"$CMAKE_COMMAND" -S "$SOURCE_DIR/examples" -B "$SCRATCH/example" -G "$GENERATOR" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >"$SCRATCH/configure.log" ||
  { cat "$SCRATCH/configure.log" >&2; fail "configuring examples/ against the package"; }
"$CMAKE_COMMAND" --build "$SCRATCH/example" >"$SCRATCH/build.log" 2>&1 ||
  { tail -40 "$SCRATCH/build.log" >&2; fail "building examples/ against the package"; }
if grep -q "$SOURCE_DIR/engine" "$SCRATCH/example/build.ninja" 2>/dev/null; then
  fail "the example was compiled against the source tree, not the installed headers"
fi
example="$SCRATCH/example/score_stroke"

# 3. A real evaluator (one epoch of 横) and a real stroke image from the test split.
"$STUDIO" --batch train-evaluator --out "$SCRATCH/models" --class heng --epochs 1 \
  >"$SCRATCH/train.log" 2>&1 || { cat "$SCRATCH/train.log" >&2; fail "train-evaluator"; }
"$STUDIO" --batch dataset export --out "$SCRATCH/data" --class heng >"$SCRATCH/export.log" 2>&1 ||
  { cat "$SCRATCH/export.log" >&2; fail "dataset export"; }
# A glob, not `find | sort | head -1`: under pipefail, head closing the pipe early kills sort
# with SIGPIPE once the listing outgrows one write, and the test then stops without a word.
shopt -s nullglob
images=("$SCRATCH"/data/heng/test/*.png)
((${#images[@]} > 0)) || fail "dataset export wrote no test image"
image=${images[0]}

# 4. The example's score equals the studio's for the same evaluator and image.
printed=$("$example" "$SCRATCH/models/heng.cae" "$image") || fail "score_stroke exited with $?"
"$STUDIO" --batch score --models "$SCRATCH/models" --class heng --csv "$SCRATCH/score.csv" "$image" \
  >"$SCRATCH/score.log" 2>&1 || { cat "$SCRATCH/score.log" >&2; fail "--batch score"; }
expected="heng $(tail -1 "$SCRATCH/score.csv" | cut -d, -f3)"
echo "example: $printed; --batch score: $expected"
[[ "$printed" == "$expected" ]] || fail "score_stroke printed '$printed', --batch score gave '$expected'"

# 5. Bad input is an input error (exit 2), as in the studio.
status=0
"$example" "$SCRATCH/models/missing.cae" "$image" 2>/dev/null || status=$?
[[ $status == 2 ]] || fail "a missing evaluator gave exit status $status, not 2"
echo "engine_package_test: passed"
