#!/usr/bin/env bash
# LIGGGHTS 3.8 throughput baseline for the gap-graded DEM benchmark.
# See tests/bench/liggghts/README.md.
#
# usage: run_baseline.sh [N] [STEPS] [NPROCS...]
#   N       particle count(s), comma separated        (default 20000,100000)
#   STEPS   timed steps, comma separated, one per N   (default 4e8/N each, i.e.
#           20000 for 20k and 4000 for 100k; 15-50 s per run here)
#   NPROCS  MPI process counts to run ("THREADS"; the Debian LIGGGHTS build has
#           no OpenMP, so parallelism is MPI only)      (default: 1 2, or 1
#           if mpirun is missing). 1 runs the binary directly, pinned with
#           taskset to core PIN1; >1 via mpirun, which binds each process to
#           a core by default (Open MPI, np <= 2).
# environment:
#   LIGGGHTS=liggghts  MPIRUN=mpirun  SEED=1  SHRINK=0.98  V0=0.05  REPEATS=1
#   PACKINGS=a.data,b.data  existing packings, one per N, instead of make_packing's
#            (the jammed ones of compress_packing: with SHRINK=1 V0=0)
#   ROLLING=epsd2 (rolling_friction model; off/cdt only for comparisons)
#   PIN1=0   core for 1-process runs (empty: no pinning). Unpinned 20k
#            1-process runs were 15-50 % slower and noisy on the 2-core VM.
#   WORKDIR=<temp dir> (packings, logs)   KEEP=0 (1 keeps WORKDIR)
#   WAIT_IDLE=0  on a shared machine: before each run wait up to this many
#                seconds for the other processes to use < 0.1 core, and
#                rerun (up to RETRIES=3 times) a run during which they used
#                more than 0.15 core; the last try is reported either way.
#
# Prints one table row per run: N, processes, steps, loop wall seconds (the
# "Loop time" LIGGGHTS reports, setup excluded), particle-steps per second
# and per second per core, and the mean contacts per particle (compute
# contact/atom) at the first and the last step, and how many cores other
# processes used during the run (the numbers are only meaningful on
# otherwise idle cores).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
input="$here/in.gapgraded"
gen_src="$root/tests/bench/packing/make_packing.cpp"

LIGGGHTS="${LIGGGHTS:-liggghts}"
MPIRUN="${MPIRUN:-mpirun}"
SEED="${SEED:-1}"
SHRINK="${SHRINK:-0.98}"
V0="${V0:-0.05}"
IFS=, read -r -a packings <<< "${PACKINGS:-}"
ROLLING="${ROLLING:-epsd2}"
PIN1="${PIN1-0}"
REPEATS="${REPEATS:-1}"
KEEP="${KEEP:-0}"
WAIT_IDLE="${WAIT_IDLE:-0}"
RETRIES="${RETRIES:-3}"

IFS=, read -r -a sizes <<< "${1:-20000,100000}"
steps_list=()
if [[ $# -ge 2 ]]; then IFS=, read -r -a steps_list <<< "$2"; fi
shift $(( $# < 2 ? $# : 2 ))

if ! command -v "$LIGGGHTS" > /dev/null; then
  echo "error: '$LIGGGHTS' not found (apt-get install -y liggghts)" >&2
  exit 1
fi
have_mpirun=0
command -v "$MPIRUN" > /dev/null && have_mpirun=1
if [[ $# -gt 0 ]]; then
  nprocs=("$@")
elif [[ $have_mpirun -eq 1 ]]; then
  nprocs=(1 2)
else
  nprocs=(1)
fi

if [[ -n "${WORKDIR:-}" ]]; then
  work="$WORKDIR"; mkdir -p "$work"
else
  work="$(mktemp -d "${TMPDIR:-/tmp}/liggghts_baseline.XXXXXX")"
fi
if [[ "$KEEP" != 1 && -z "${WORKDIR:-}" ]]; then trap 'rm -rf "$work"' EXIT; fi

ncpu="$(nproc)"
mpi_flags=()
if [[ $have_mpirun -eq 1 ]]; then
  # Open MPI refuses to start as root without this flag.
  [[ "$(id -u)" -eq 0 ]] && mpi_flags+=(--allow-run-as-root)
fi

echo "# LIGGGHTS baseline  $(date -u '+%Y-%m-%dT%H:%M:%SZ')"
echo "# host: $(uname -srm), $ncpu cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
# (-log none: otherwise "liggghts -h" leaves a log.liggghts in the current directory)
echo "# liggghts: $(command -v "$LIGGGHTS") ($("$LIGGGHTS" -log none -h 2>&1 | head -1 | sed 's/^LIGGGHTS (//; s/)$//'))"
if [[ $have_mpirun -eq 1 ]]; then
  echo "# mpirun: $(command -v "$MPIRUN") ($("$MPIRUN" --version 2>&1 | head -1))"
else
  echo "# mpirun: not found, 1-process runs only"
fi
echo "# seed=$SEED shrink=$SHRINK v0=$V0 rolling=$ROLLING pin1=${PIN1:-none} repeats=$REPEATS workdir=$work"

g++ -O2 -std=c++17 "$gen_src" -o "$work/make_packing"

# CPU accounting to detect other work sharing the cores during a run:
# system-wide busy ticks (/proc/stat) minus the ticks of our own finished
# children (/proc/$$/stat cutime+cstime), divided by the elapsed ticks.
cpu_snapshot() {
  local c s
  c=($(head -1 /proc/stat))
  s=($(sed 's/^.*) //' /proc/$$/stat))   # fields after "(comm)": s[0] = state (field 3)
  echo "$(( c[1] + c[2] + c[3] + c[6] + c[7] + c[8] )) $(( c[1] + c[2] + c[3] + c[4] + c[5] + c[6] + c[7] + c[8] )) $(( s[13] + s[14] ))"
}
other_cores() {  # other_cores "SNAPSHOT_BEFORE" "SNAPSHOT_AFTER"
  awk -v n="$ncpu" -v a="$1" -v b="$2" 'BEGIN {
    split(a, x, " "); split(b, y, " ")
    dt = y[2] - x[2]; o = (y[1] - x[1]) - (y[3] - x[3])
    v = dt > 0 ? n * o / dt : 0; if (v < 0) v = 0; printf "%.2f", v }'
}

# Waits (at most WAIT_IDLE s) until other processes use < 0.1 core over 3 s.
wait_idle() {
  local t0=$SECONDS a o
  while :; do
    a="$(cpu_snapshot)"; sleep 3; o="$(other_cores "$a" "$(cpu_snapshot)")"
    awk -v o="$o" 'BEGIN {exit !(o < 0.1)}' && return 0
    if (( SECONDS - t0 >= WAIT_IDLE )); then
      echo "# not idle after ${WAIT_IDLE}s (others use $o cores); running anyway"; return 0
    fi
  done
}

rows=()
for idx in "${!sizes[@]}"; do
  n="${sizes[$idx]}"
  steps="${steps_list[$idx]:-${steps_list[0]:-}}"
  [[ -z "$steps" ]] && steps=$(( 400000000 / n < 100 ? 100 : 400000000 / n ))
  data="${packings[$idx]:-}"
  if [[ -z "$data" ]]; then
    data="$work/packing_$n.data"
    echo "# --- make_packing $n $data $SEED"
    "$work/make_packing" "$n" "$data" "$SEED" | sed 's/^/#   /'
  elif [[ ! -r "$data" ]]; then
    echo "error: packing '$data' not readable" >&2; exit 1
  else
    echo "# --- packing $data"
  fi
  for np in "${nprocs[@]}"; do
    if [[ "$np" -gt 1 && $have_mpirun -eq 0 ]]; then
      echo "# skipping np=$np: no mpirun" >&2; continue
    fi
    for rep in $(seq 1 "$REPEATS"); do
      log="$work/log.n${n}.np${np}.r${rep}"
      args=(-in "$input" -var data "$data" -var nsteps "$steps" -var shrink "$SHRINK" -var v0 "$V0" -var rolling "$ROLLING" -log "$log" -screen none)
      if [[ "$np" -eq 1 ]]; then
        cmd=("$LIGGGHTS" "${args[@]}")
        if [[ -n "$PIN1" ]] && command -v taskset > /dev/null; then cmd=(taskset -c "$PIN1" "${cmd[@]}"); fi
      else
        extra=()
        [[ "$np" -gt "$ncpu" ]] && extra+=(--oversubscribe)
        cmd=("$MPIRUN" "${mpi_flags[@]}" "${extra[@]}" -np "$np" "$LIGGGHTS" "${args[@]}")
      fi
      for try in $(seq 1 $(( WAIT_IDLE > 0 ? RETRIES + 1 : 1 ))); do
        (( WAIT_IDLE > 0 )) && wait_idle
        echo "# run: ${cmd[*]}"
        snap0="$(cpu_snapshot)"
        (cd "$work" && "${cmd[@]}") > "$work/stdout.n${n}.np${np}.r${rep}" 2>&1 || {
          echo "error: LIGGGHTS failed, see $log and $work/stdout.n${n}.np${np}.r${rep}" >&2
          tail -20 "$log" >&2 || true
          KEEP=1; trap - EXIT; exit 1
        }
        other="$(other_cores "$snap0" "$(cpu_snapshot)")"
        (( WAIT_IDLE > 0 )) || break
        awk -v o="$other" 'BEGIN {exit !(o <= 0.15)}' && break
        echo "# others used $other cores during the run (try $try)"
      done
      # "Loop time of T on P procs for S steps with M atoms"
      read -r loop p s m < <(awk '/^Loop time of/ {print $4, $6, $9, $12; exit}' "$log")
      # first and last thermo rows: Step Atoms KinEng rke cnavg cngavg CPU
      read -r cn0 cn1 < <(awk '/^ *Step /{t=1; next} /^Loop time/{t=0} t && $1 ~ /^[0-9]+$/ {if (!f) {a=$5; f=1}; b=$5} END {print a, b}' "$log")
      rows+=("$(awk -v n="$m" -v p="$p" -v s="$s" -v t="$loop" -v a="$cn0" -v b="$cn1" -v r="$rep" -v l="$other" \
        'BEGIN {ps = n * s / t; printf "%8d %5d %7d %4d %10.3f %14.4e %16.4e %8.3f %8.3f %6.2f", n, p, s, r, t, ps, ps / p, a, b, l}')")
      echo "${rows[-1]}"
    done
  done
done

echo
echo "# N = atoms; procs = MPI processes; loop_s = LIGGGHTS 'Loop time' (wall, setup excluded)"
echo "# particle-steps/s = N*steps/loop_s; per core = divided by procs; cn = contacts/particle (r < ri+rj)"
echo "# other = cores used by other processes during the run (>~0.1: the run shared the cores, discard it)"
printf '%8s %5s %7s %4s %10s %14s %16s %8s %8s %6s\n' N procs steps rep loop_s part-steps/s part-steps/s/core cn_start cn_end other
for r in "${rows[@]}"; do echo "$r"; done
