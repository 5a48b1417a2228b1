#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Adds the licence header where it is missing:
#   bash tools/add-spdx.sh [--include-changed] [FILE…]
# `// SPDX-License-Identifier: Apache-2.0` as the first line of C++ (and JavaScript) files,
# `# SPDX-License-Identifier: Apache-2.0` as the first line of scripts and CMake files, or the
# second after a shebang. Without FILEs: every tracked file tools/spdx-files.sh names. Files
# with uncommitted changes (staged or not) are left alone and listed, unless --include-changed:
# someone may be editing them — run the script again once they are committed. Prints each file
# it changed; tools/check-spdx.sh checks the result.
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/spdx-files.sh
include_changed=0
if [[ "${1:-}" == --include-changed ]]; then
  include_changed=1
  shift
fi
if (($#)); then
  files=("$@")
else
  mapfile -t files < <(spdx_files)
fi
skipped=()
for file in "${files[@]}"; do
  [[ -f "$file" ]] || continue
  spdx_has_header "$file" && continue
  if ((!include_changed)) && ! { git diff --quiet -- "$file" && git diff --cached --quiet -- "$file"; }; then
    skipped+=("$file")
    continue
  fi
  header=$(spdx_header "$file")
  scratch=$(mktemp "$file.spdx-XXXXXX")
  if [[ "$(sed -n 1p "$file")" == '#!'* ]]; then
    { sed -n 1p "$file"; echo "$header"; sed '1d' "$file"; } >"$scratch"
  else
    { echo "$header"; cat "$file"; } >"$scratch"
  fi
  chmod --reference="$file" "$scratch"
  mv "$scratch" "$file"
  echo "$file"
done
if ((${#skipped[@]})); then
  printf 'add-spdx: skipped (uncommitted changes): %s\n' "${skipped[@]}" >&2
fi
