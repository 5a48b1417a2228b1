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

spdx_has_header() {
  local header first second
  header=$(spdx_header "$1")
  first=$(sed -n 1p "$1")
  second=$(sed -n 2p "$1")
  [[ "$first" == "$header" ]] || [[ "$first" == '#!'* && "$second" == "$header" ]]
}
