#!/usr/bin/env bash
# The main job: installs what is missing, builds the release preset and runs
# `suffusion predict configs/default.toml`. Extra arguments go to `suffusion predict`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target suffusion
build/release/apps/suffusion predict configs/default.toml "$@"
