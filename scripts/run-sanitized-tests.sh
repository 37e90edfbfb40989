#!/usr/bin/env bash
# The sanitized tier: the tests of the embeddable predictor and of the readers of every input
# (scene and parameter files, run files, checkpoints) and the fuzz replays, built with the asan
# preset (AddressSanitizer, UndefinedBehaviorSanitizer, -O1, SUFFUSION_ASSERT on) and run. A
# leak, an out-of-bounds access, undefined behaviour or a failed assertion fails it.
#
#   scripts/run-sanitized-tests.sh [CTEST ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset asan >/dev/null
cmake --build --preset asan --target sanitized_tests
ctest --preset asan -L sanitized "$@"
