#!/usr/bin/env bash
# Rewrites the golden digests and values (tests/golden) from the ci build: run it after a change
# that is meant to move the numbers, and say in the commit which values moved and why.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build-ci.sh
tests/golden/golden.sh build/ci/apps/suffusion --update
git --no-pager diff --stat -- tests/golden
