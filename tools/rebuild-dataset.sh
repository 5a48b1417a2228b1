#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Rebuilds the shipped dataset from the pinned npm packages (package-lock.json):
#   tools/rebuild-dataset.sh [STUDIO_BINARY] [OUT_FILE]
# Defaults: build/release/bin/calligraphy-studio, resources/dataset/strokes.csds.
# The result is byte-for-byte identical to the shipped file (a test checks it).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
studio=${1:-$root/build/release/bin/calligraphy-studio}
out=${2:-$root/resources/dataset/strokes.csds}
if [[ ! -d "$root/node_modules/hanzi-writer-data" || ! -d "$root/node_modules/cnchar-order" ]]; then
  echo "rebuild-dataset: the npm packages are not installed (run tools/setup.sh)" >&2
  exit 77
fi
names=$(mktemp --suffix=.json)
trap 'rm -f "$names"' EXIT
node "$root/tools/stroke-names.js" "$names"
"$studio" --batch dataset build --hanzi-writer-data "$root/node_modules/hanzi-writer-data" \
  --stroke-names "$names" --out "$out"
