#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Sourced by tools/add-spdx.sh and tools/check-spdx.sh: which tracked files carry the licence
# header, and how.
#   spdx_files           prints every tracked source file that must carry it, one a line
#   spdx_header FILE     prints the header line for FILE ("// …" for C++ and JavaScript,
#                        "# …" for shell, Python and CMake)
#   spdx_has_header FILE succeeds when FILE's first line, or its second after a shebang, is it
SPDX_LICENCE="SPDX-License-Identifier: Apache-2.0"

spdx_files() {
  git ls-files -- '*.cpp' '*.h' '*.sh' '*.py' '*.js' '*.cmake' '*.cmake.in' \
    'CMakeLists.txt' '**/CMakeLists.txt' '.ci/run' | sort -u
}

spdx_header() {
  case "$1" in
    *.cpp | *.h | *.js) echo "// $SPDX_LICENCE" ;;
    *) echo "# $SPDX_LICENCE" ;;
  esac
}

# Without a subshell or a process per file (the check reads some 650 files).
spdx_has_header() {
  local header first="" second=""
  case "$1" in
    *.cpp | *.h | *.js) header="// $SPDX_LICENCE" ;;
    *) header="# $SPDX_LICENCE" ;;
  esac
  { IFS= read -r first || true; IFS= read -r second || true; } <"$1"
  [[ "$first" == "$header" ]] || [[ "$first" == '#!'* && "$second" == "$header" ]]
}
