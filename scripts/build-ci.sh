#!/usr/bin/env bash
# Installs what is missing and builds the ci preset (warnings are errors): the set-up of the
# test command and of the long checks.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset ci >/dev/null
cmake --build --preset ci
