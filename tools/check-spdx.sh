#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fails when a tracked source, script or CMake file lacks the licence header (the project's code
# is Apache-2.0; LICENSE). Lists each; `bash tools/add-spdx.sh` adds them. tools/build-and-test.sh
# runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/spdx-files.sh
mapfile -t files < <(spdx_files)
missing=()
for file in "${files[@]}"; do
  [[ -f "$file" ]] || continue
  spdx_has_header "$file" || missing+=("$file")
done
if ((${#missing[@]})); then
  echo "check-spdx: ${#missing[@]} files lack the line \"$SPDX_LICENCE\":" >&2
  printf '  %s\n' "${missing[@]}" >&2
  echo "check-spdx: run bash tools/add-spdx.sh" >&2
  exit 1
fi
echo "check-spdx: ${#files[@]} files carry the licence header" >&2
