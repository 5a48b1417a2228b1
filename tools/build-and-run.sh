#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The README's main-job command: installs what is needed, builds the release preset, and runs
# the main job headless (`--batch run`, the quick preset by default) into out/run.
#
#   OUT=…      the run folder (default out/run)
#   PRESET=…   quick (default: a few minutes on two cores) or paper (the paper's settings)
#   CONFIG=…   a run configuration file instead of a preset (docs/configuration.md)
#   RESUME=1   continue an interrupted run in OUT (Ctrl-C stops one cleanly, exit status 130)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-out/run}
preset=${PRESET:-quick}

bash tools/setup.sh
cmake --preset release
cmake --build --preset release

studio=build/release/bin/calligraphy-studio
args=(--batch run --out "$out")
if [[ -n "${CONFIG:-}" ]]; then
  args+=(--config "$CONFIG")
else
  args+=(--preset "$preset")
fi
if [[ "${RESUME:-0}" == 1 ]]; then
  args+=(--resume)
fi
mkdir -p "$out"
"$studio" "${args[@]}"
echo "main job: open $out/report.html (figures in $out/figures/, numbers in $out/summary.json)" >&2
