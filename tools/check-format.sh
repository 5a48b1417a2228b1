#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fails when clang-format (the committed .clang-format) would change a tracked C++ source:
#   bash tools/check-format.sh
# Lists each such file; fix with `clang-format -i FILE`, in a commit of its own (formatting-only
# commits stay separate from logic). tools/build-and-test.sh runs it; clang-format takes the
# files forty at a time on every core (one process a file spent most of its time starting).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check-format: clang-format is not installed (tools/setup.sh)" >&2; exit 1; }
mapfile -t files < <(git ls-files -- '*.cpp' '*.h')
present=()
for file in "${files[@]}"; do
  [[ -f "$file" ]] && present+=("$file")
done
# Each unformatted place is reported as "FILE:LINE:COLUMN: error: code should be
# clang-formatted"; the files are what comes before the first colon of those lines.
report=$(printf '%s\0' "${present[@]}" |
  xargs -0 -n 40 -P "$(nproc)" clang-format --dry-run -Werror 2>&1 >/dev/null || true)
mapfile -t unformatted < <(grep -E ':[0-9]+:[0-9]+: error:' <<<"$report" | cut -d: -f1 | sort -u)
if ((${#unformatted[@]})); then
  printf 'check-format: not clang-formatted: %s\n' "${unformatted[@]}" >&2
  echo "check-format: run clang-format -i on them (a formatting-only commit)" >&2
  exit 1
fi
echo "check-format: ${#files[@]} C++ sources formatted" >&2
