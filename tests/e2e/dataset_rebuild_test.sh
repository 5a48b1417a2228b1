#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Rebuilds the dataset from the pinned npm packages and compares it byte for byte with the
# shipped resources/dataset/strokes.csds.
set -euo pipefail
studio=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
rebuilt=$(mktemp --suffix=.csds)
trap 'rm -f "$rebuilt"' EXIT
status=0
bash "$root/tools/rebuild-dataset.sh" "$studio" "$rebuilt" || status=$?
if [[ $status -eq 77 ]]; then
  echo "SKIPPED: the npm packages are not installed, so the rebuild cannot be checked" >&2
  exit 77
fi
[[ $status -eq 0 ]] || { echo "rebuild failed with status $status" >&2; exit 1; }
if ! cmp "$rebuilt" "$root/resources/dataset/strokes.csds"; then
  echo "FAILED: the rebuilt dataset differs from the shipped one" >&2
  exit 1
fi
# Every usable character of the packages is kept, counted here apart from the C++ builder: a
# character of hanzi-writer-data with as many cnchar names as strokes, whatever its strokes' types.
names=$(mktemp --suffix=.json)
info=$(mktemp --suffix=.json)
trap 'rm -f "$rebuilt" "$names" "$info"' EXIT
node "$root/tools/stroke-names.js" "$names"
"$studio" --batch dataset info --dataset "$rebuilt" --json >"$info"
node - "$root/node_modules/hanzi-writer-data" "$names" "$info" <<'JS'
const fs = require('fs');
const path = require('path');
const [dataDir, namesFile, infoFile] = process.argv.slice(2);
const names = JSON.parse(fs.readFileSync(namesFile, 'utf8')).names;
let usable = 0;
for (const [character, strokeNames] of Object.entries(names)) {
  const file = path.join(dataDir, character + '.json');
  if (fs.existsSync(file) &&
      JSON.parse(fs.readFileSync(file, 'utf8')).strokes.length === strokeNames.length) {
    ++usable;
  }
}
const kept = JSON.parse(fs.readFileSync(infoFile, 'utf8')).characters;
if (kept !== usable) {
  console.error(`FAILED: the dataset keeps ${kept} characters of the ${usable} usable ones`);
  process.exit(1);
}
console.log(`every usable character is kept (${kept})`);
JS
echo "rebuilt dataset is identical to the shipped one ($(stat -c %s "$rebuilt") bytes)"
