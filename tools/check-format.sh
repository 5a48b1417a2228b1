#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fails when clang-format (the committed .clang-format) would change a tracked C++ source:
#   bash tools/check-format.sh
# Lists each such file; fix with `clang-format -i FILE`, in a commit of its own (formatting-only
# commits stay separate from logic). Takes about a second; tools/build-and-test.sh runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check-format: clang-format is not installed (tools/setup.sh)" >&2; exit 1; }
mapfile -t files < <(git ls-files -- '*.cpp' '*.h')
unformatted=()
for file in "${files[@]}"; do
  [[ -f "$file" ]] || continue
  clang-format --dry-run -Werror "$file" >/dev/null 2>&1 || unformatted+=("$file")
done
if ((${#unformatted[@]})); then
  printf 'check-format: not clang-formatted: %s\n' "${unformatted[@]}" >&2
  echo "check-format: run clang-format -i on them (a formatting-only commit)" >&2
  exit 1
fi
echo "check-format: ${#files[@]} C++ sources formatted" >&2
