#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs everything Calligraphy Studio needs on a fresh Debian 12 machine (run as root).
# Idempotent: a second run only checks and returns in seconds.
set -euo pipefail
cd "$(dirname "$0")/.."

DEBIAN_PACKAGES=(
  build-essential cmake ninja-build pkg-config git clang-format clang-14 libclang-rt-14-dev lld
  qtbase5-dev qtbase5-dev-tools libqt5charts5-dev libqt5svg5-dev qttools5-dev qttools5-dev-tools
  libeigen3-dev libopencv-dev libosmesa6-dev libgl-dev libbullet-dev nlohmann-json3-dev zlib1g-dev
  libopenblas-dev libopenblas0-pthread
  libgtest-dev libgmock-dev libbenchmark-dev libpagmo-dev
  xvfb xauth fonts-noto-cjk nodejs npm
  libcairo2-dev poppler-utils libexpat1-dev
  desktop-file-utils appstream dpkg-dev file
  libopenmpi-dev openmpi-bin
)

missing=()
for package in "${DEBIAN_PACKAGES[@]}"; do
  # A package counts as present only when dpkg says it is fully installed.
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$package")
  fi
done
# nodejs from another repository (e.g. NodeSource) ships its own npm: do not fight it.
if command -v node >/dev/null && command -v npm >/dev/null; then
  filtered=()
  for package in "${missing[@]}"; do
    [[ "$package" == nodejs || "$package" == npm ]] || filtered+=("$package")
  done
  missing=("${filtered[@]}")
fi
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "setup: Debian packages present" >&2
fi

# The stroke data packages, pinned by package-lock.json. Only needed to rebuild the shipped
# dataset (resources/dataset/strokes.csds); the studio itself runs from the shipped file.
lock_stamp=node_modules/.package-lock-stamp
lock_hash=$(sha256sum package-lock.json | cut -d' ' -f1)
if [[ -f "$lock_stamp" && "$(cat "$lock_stamp")" == "$lock_hash" ]]; then
  echo "setup: npm data packages present" >&2
elif npm ci --no-audit --no-fund --loglevel=error >/dev/null; then
  echo "$lock_hash" >"$lock_stamp"
  echo "setup: npm data packages installed" >&2
else
  echo "setup: warning: npm ci failed (no network?); the dataset rebuild test will be skipped" >&2
fi
