#!/usr/bin/env bash
# The test job: installs what is missing, builds the ci preset (warnings are errors) and runs
# every test (labels unit, verification, regression). Extra arguments go to ctest,
# e.g. `scripts/run-tests.sh -L unit`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci "$@"
