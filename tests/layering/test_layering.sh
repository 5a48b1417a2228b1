#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# engine_layering_test: COMPILER, then the include directories calligraphy_strokes compiles with.
set -euo pipefail
compiler=$1
shift
flags=(-std=c++17 -fsyntax-only -x c++ -)
for dir in "$@"; do
  [[ -n "$dir" ]] && flags+=(-I "$dir")
done
compiles() { echo "#include \"$1\"" | "$compiler" "${flags[@]}" 2>/dev/null; }
for allowed in core/errors.h io/image_file.h strokes/stroke_class.h; do
  compiles "$allowed" || { echo "FAILED: strokes/ cannot include $allowed" >&2; exit 1; }
done
# Not found at all — not merely failing further down (a missing Eigen would fail too). GCC says
# "No such file or directory", clang "file not found".
for upward in learning/learned_model.h pipeline/run_config.h evaluation/autoencoder.h; do
  errors=$(echo "#include \"$upward\"" | "$compiler" "${flags[@]}" 2>&1 || true)
  if [[ "$errors" != *"$upward: No such file or directory"* &&
        "$errors" != *"'$upward' file not found"* ]]; then
    echo "FAILED: strokes/ can find $upward, a module above it:" >&2
    echo "$errors" | head -5 >&2
    exit 1
  fi
done
echo "engine_layering_test: strokes sees core, io and itself, not learning, pipeline or evaluation"
