#!/usr/bin/env bash
# The test job: installs what is missing, builds the ci preset (warnings are errors) and runs
# every test (labels unit, verification, regression). Extra arguments go to ctest,
# e.g. `scripts/run-tests.sh -L unit`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build-ci.sh
ctest --preset ci "$@"
