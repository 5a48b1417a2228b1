#!/usr/bin/env bash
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
echo "rebuilt dataset is identical to the shipped one ($(stat -c %s "$rebuilt") bytes)"
