#!/usr/bin/env bash
# The long checks: installs what is missing, builds the ci preset and runs the tests labelled
# long (reference runs of minutes each, outside the test suite). Extra arguments go to ctest,
# e.g. `scripts/run-long-checks.sh -V`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build-ci.sh
ctest --preset long "$@"
