#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# Screenshots of every studio panel with real data, for a person to look at (not committed).
#
#   bash tools/screenshots.sh [BUILD_DIR] [OUT_DIR] [--lang zh_CN] [--character-models RUN]
#                             [--practice-models MODELS]
#
# Builds calligraphy-screenshot-tour in BUILD_DIR (default build/release) and runs it under
# Xvfb: it trains a small 横 evaluator, verifies it, scores a dropped picture, learns 40
# generations and samples the gallery, saving OUT_DIR/{dataset,evaluator-training,evaluator,
# evolution-running,evolution,gallery,arm,characters,arm-character,teaching-character,
# teaching,teaching-your-turn,practice,practice-result}.png (default
# out/screenshots); --character-models RUN writes 永和九年 with that run folder's nine models
# (e.g. out/run of the quick preset); --practice-models MODELS (a folder of <class>.cae and
# stroke-types.cls, e.g. a main job's evaluator cache) shoots only the two practice pictures.
# Takes a minute or two.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-out/screenshots}
shift $(( $# > 2 ? 2 : $# )) || true
cmake --build "$build" --target calligraphy-screenshot-tour
mkdir -p "$out"
xvfb-run -a -s "-screen 0 1600x1000x24" \
  "$build/tests/ui/calligraphy-screenshot-tour" "$out" "$@"
ls -l "$out"/*.png
