#!/usr/bin/env bash
# The golden regression tier: runs five scenes (the default element prediction, one with a
# fitted parameter set, the small RVE suffusion test, the small drained triaxial test and the
# coarse dam) and compares each run file's data bit for bit with the digests in this folder
# (run_file_digest.py says what is compared), and their headline values with values.txt.
#
#   tests/golden/golden.sh SUFFUSION            compare (exit 1 naming what moved)
#   tests/golden/golden.sh SUFFUSION --update   rewrite the digests and values.txt
#
# SUFFUSION is the `suffusion` executable. Run from anywhere; the scenes are the repository's.
# The digests need python3-h5py, which scripts/install-deps.sh installs with Debian's python3.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
suffusion=$(realpath "$1")
update=${2:-}
python=/usr/bin/python3
"$python" -c 'import h5py' 2>/dev/null || { echo "golden: $python cannot import h5py (Debian package python3-h5py; scripts/install-deps.sh installs it)" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$root"
run() {  # NAME ARGS...: one run into $work/NAME.h5, its output kept for a failure
  local name=$1
  shift
  if ! "$suffusion" "$@" -o "$work/$name.h5" >"$work/$name.log" 2>&1; then
    echo "golden: the $name run failed: suffusion $*" >&2
    cat "$work/$name.log" >&2
    exit 1
  fi
}
run predict predict configs/default.toml
run predict-fitted predict configs/scenes/element/gs-c-1.toml --params configs/params/hk_cdg_dem_fidelity4_triaxial.toml
run rve dem configs/scenes/rve/suffusion-small.toml
run triaxial dem configs/scenes/dem/rve-small.toml
run dam fem configs/scenes/fem/dam-coarse.toml

status=0
for name in predict predict-fitted rve triaxial dam; do
  "$python" "$here/run_file_digest.py" "$work/$name.h5" >"$work/$name.digest"
  if [ "$update" = --update ]; then
    cp "$work/$name.digest" "$here/$name.digest"
  elif ! diff -u "$here/$name.digest" "$work/$name.digest" >"$work/$name.diff"; then
    echo "golden: the $name run file differs from tests/golden/$name.digest:" >&2
    grep '^[-+]/' "$work/$name.diff" | cut -c1-160 | head -20 >&2
    status=1
  fi
done
"$python" "$here/golden_values.py" "$work" >"$work/values.txt"
if [ "$update" = --update ]; then
  cp "$work/values.txt" "$here/values.txt"
  echo "golden: digests and values.txt rewritten in tests/golden"
elif ! diff -u "$here/values.txt" "$work/values.txt" >&2; then
  status=1
fi
[ "$status" -eq 0 ] && echo "golden: 5 run files bit-identical to their digests; values.txt unchanged"
exit "$status"
