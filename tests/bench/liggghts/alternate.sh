#!/usr/bin/env bash
# Our DEM engine against LIGGGHTS 3.8 on the same packing, in tight alternation: one short run
# of ours, one of LIGGGHTS, PAIRS times, and the ratio of each pair. On a shared VM whose speed
# drifts by 10-20 % over tens of seconds, a pair of runs a few seconds apart sees the same
# machine, where rounds of longer runs did not. See tests/bench/liggghts/README.md.
#
# usage: alternate.sh PACKING OURS_STEPS LIGGGHTS_STEPS PAIRS CORES [DEM_BENCH]
#   PACKING         a LAMMPS data file (make_packing, compress_packing, tile_packing)
#   OURS_STEPS      steps of each run of ours (e.g. 500 for jammed 20k, 100 for 100k)
#   LIGGGHTS_STEPS  steps of each LIGGGHTS run (about the same wall time: 200 and 40)
#   PAIRS           how many pairs
#   CORES           1 (both pinned to core PIN1) or 2 (ours bound, LIGGGHTS 2 MPI processes)
#   DEM_BENCH       our benchmark binary (default build/ci/tests/dem_bench)
# environment: SHRINK=1 V0=0 (the jammed packings; 0.98 and 0.05 for make_packing's own),
#   LIGGGHTS=liggghts MPIRUN=mpirun PIN1=1
# Prints per pair: time, cores, ours and LIGGGHTS in particle-steps/s per core, the ratio;
# then the median and range of the ratios.
set -euo pipefail

if [ $# -lt 5 ]; then
  sed -n '7,16p' "$0" >&2
  exit 2
fi
packing=$1 ours_steps=$2 liggghts_steps=$3 pairs=$4 cores=$5
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
dem_bench=${6:-$root/build/ci/tests/dem_bench}
SHRINK=${SHRINK:-1} V0=${V0:-0} LIGGGHTS=${LIGGGHTS:-liggghts} MPIRUN=${MPIRUN:-mpirun} PIN1=${PIN1:-1}

[ -r "$packing" ] || { echo "alternate.sh: cannot read the packing '$packing'" >&2; exit 2; }
[ -x "$dem_bench" ] || { echo "alternate.sh: no benchmark binary '$dem_bench' (build: cmake --build --preset ci)" >&2; exit 2; }
command -v "$LIGGGHTS" >/dev/null || { echo "alternate.sh: '$LIGGGHTS' not found (apt-get install liggghts)" >&2; exit 2; }
case "$cores" in
  1|2) ;;
  *) echo "alternate.sh: CORES $cores; accepted: 1, 2" >&2; exit 2 ;;
esac
spheres=$(awk '/ atoms$/ {print $1; exit}' "$packing")
log=$(mktemp)
trap 'rm -f "$log"' EXIT

ratios=()
for _ in $(seq "$pairs"); do
  if [ "$cores" = 1 ]; then
    ours=$(taskset -c "$PIN1" "$dem_bench" "$packing" "$ours_steps" 1 --shrink "$SHRINK" --v0 "$V0" | tail -1 | awk '{print $5}')
    taskset -c "$PIN1" "$LIGGGHTS" -in "$here/in.gapgraded" -var data "$packing" -var nsteps "$liggghts_steps" \
      -var shrink "$SHRINK" -var v0 "$V0" -log "$log" -screen none
  else
    ours=$(OMP_PROC_BIND=true "$dem_bench" "$packing" "$ours_steps" 2 --shrink "$SHRINK" --v0 "$V0" | tail -1 | awk '{print $5}')
    "$MPIRUN" --allow-run-as-root -np 2 "$LIGGGHTS" -in "$here/in.gapgraded" -var data "$packing" \
      -var nsteps "$liggghts_steps" -var shrink "$SHRINK" -var v0 "$V0" -log "$log" -screen none
  fi
  # "Loop time of T on P procs for S steps": particle-steps per second per process.
  theirs=$(awk -v n="$spheres" -v s="$liggghts_steps" '/^Loop time/ {printf "%.4g", n * s / $4 / $6}' "$log")
  ratio=$(awk -v a="$ours" -v b="$theirs" 'BEGIN {printf "%.2f", a / b}')
  ratios+=("$ratio")
  echo "$(date +%H:%M:%S) cores $cores ours $ours LIGGGHTS $theirs ratio $ratio"
done
printf '%s\n' "${ratios[@]}" | sort -n | awk '{r[NR] = $1} END {
  m = NR % 2 ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2
  printf "ratio: median %.2f, range %.2f-%.2f over %d pairs\n", m, r[1], r[NR], NR}'
