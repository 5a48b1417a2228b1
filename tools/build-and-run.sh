#!/usr/bin/env bash
# The README's main-job command: installs what is needed, builds the release preset, and runs
# the main job headless into out/ (override with OUT=…).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-out}

bash tools/setup.sh
cmake --preset release
cmake --build --preset release

studio=build/release/bin/calligraphy-studio
# The main job so far: the dataset the evaluators will train on, described and exported.
# (The full pipeline, `--batch run`, arrives with the evaluator, robot and learner.)
mkdir -p "$out"
"$studio" --batch dataset info >"$out/dataset-info.txt"
cat "$out/dataset-info.txt"
"$studio" --batch dataset export --out "$out/dataset"
echo "main job: wrote $out/dataset-info.txt and $out/dataset/" >&2
