#!/usr/bin/env bash
# The test job: installs what is missing, builds the ci preset (warnings are errors) and runs
# every test (labels unit, verification, regression); then the sanitized tier
# (scripts/run-sanitized-tests.sh: the predictor's and the input readers' tests and the fuzz
# replays under ASan and UBSan). Extra arguments go to the first ctest, e.g.
# `scripts/run-tests.sh -L unit`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build-ci.sh
ctest --preset ci "$@"
scripts/run-sanitized-tests.sh
