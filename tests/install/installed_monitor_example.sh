#!/usr/bin/env bash
# The integrator's example, examples/dam_monitor, as an integrator builds it. Installs BUILD_DIR
# (its static predictor) into a temporary prefix, builds the example against it with pkg-config
# and with find_package and runs both on the dam twin's readings (monitor_example_outputs of
# consumer_functions.sh: the same output, exit 0, an ALARM in force on the day the twin's crest
# passes 18 mm, day 69). Then checks that
#   - its alarms are those of `suffusion monitor configs/scenes/monitor/dam-twin.toml` (the
#     time-to-limit events: level, day and lead to 0.1 d), which it mirrors;
#   - on a damaged copy of the readings (a malformed line, NaN, empty and text cells, a time
#     going back, a negative head) it names every damaged line on standard error, goes on,
#     exits 0 and still has the ALARM in force on that day.
# Usage: installed_monitor_example.sh BUILD_DIR SOURCE_DIR [CMAKE_OPTION...]
#   (the CMAKE_OPTIONs configure the example's find_package build: BUILD_DIR's compiler)
set -euo pipefail
build=$1
source=$2
shift 2
# shellcheck source=SCRIPTDIR/consumer_functions.sh
. "$source/tests/install/consumer_functions.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cli=$build/apps/suffusion
[ -x "$cli" ] || { echo "installed_monitor_example: $cli not found; build the suffusion target first" >&2; exit 1; }
cmake --install "$build" --prefix "$work/prefix" >/dev/null
monitor_example_outputs "$source" "$work/prefix" "$work" "$cli" "$@"
example=$work/monitor/dam_monitor

# The alarms against suffusion monitor's, as "LEVEL DAY LEAD_D" lines (lead: inf beyond the
# horizon). The monitor file is dam-twin.toml with its files' paths made absolute and its log
# committed at the end only (committing each reading, the default, takes seconds).
twin=$source/configs/scenes/monitor/dam-twin.toml
sed -e "s|\"dam-twin-readings.csv\"|\"$source/configs/scenes/monitor/dam-twin-readings.csv\"|" \
  -e "s|\"../../params/dam-coarse.toml\"|\"$source/configs/params/dam-coarse.toml\"|" "$twin" >"$work/twin.toml"
printf '\n[output]\ncommit_every = 100000\n' >>"$work/twin.toml"
"$cli" -q monitor "$work/twin.toml" --log "$work/twin.h5" >"$work/cli.jsonl"
sed -nE 's/^\{"time_d": ([^,]+), .*"kind": "time_to_limit", .*"value": ([^,]+), .*"text": "([A-Z]+) .*/\3 \1 \2/p' \
  "$work/cli.jsonl" |
  awk '{ printf "%s %.6g %s\n", $1, $2, $3 == "null" ? "inf" : sprintf("%.1f", $3 / 86400) }' >"$work/cli-alarms"
awk '$1 ~ /^(WARNING|ALARM|CLEARED)$/ && $2 == "day" {
       lead = "inf"
       for (k = 4; k < NF; ++k) if ($k == "in") lead = sprintf("%.1f", $(k + 1))
       printf "%s %.6g %s\n", $1, $3, lead
     }' "$work/monitor-outputs" >"$work/example-alarms"
if [ ! -s "$work/cli-alarms" ] || ! cmp -s "$work/cli-alarms" "$work/example-alarms"; then
  echo "the dam monitor example's alarms (right) are not suffusion monitor's (left):" >&2
  diff "$work/cli-alarms" "$work/example-alarms" >&2 || true
  exit 1
fi

# A damaged copy of the readings: its lines 6, 12 and 18 get a NaN crest settlement, an empty
# slope settlement and a text toe settlement; a malformed line, a reading going back to day 2 and
# one with a negative head come after its lines 8, 20 and 30. The copy's damaged lines are then
# 6, 9, 13, 19, 22 and 33.
readings=$source/configs/scenes/monitor/dam-twin-readings.csv
awk -F, -v OFS=, '
  NR == 6 { $3 = "nan" }
  NR == 12 { $4 = "" }
  NR == 18 { $5 = "n/a" }
  { print }
  NR == 8 { print "a line that is no reading" }
  NR == 20 { print "2,3.6,1.0,1.0,1.0" }
  NR == 30 { print $1 + 0.5 ",-1,1.0,1.0,1.0" }' "$readings" >"$work/damaged.csv"
if ! LD_LIBRARY_PATH="$(dirname "$(suffusion_pc_dir "$work/prefix")")" "${consumer_run[@]}" "$example" \
    "$work/damaged.csv" >"$work/damaged-outputs" 2>"$work/damaged-errors"; then
  echo "the dam monitor example stopped on the damaged readings:" >&2
  cat "$work/damaged-errors" >&2
  exit 1
fi
for line in 6 9 13 19 22 33; do
  if ! grep -q "^line $line: " "$work/damaged-errors"; then
    echo "the dam monitor example does not name damaged line $line on standard error; it says:" >&2
    cat "$work/damaged-errors" >&2
    exit 1
  fi
done
if ! grep -q ' 3 lines skipped, 3 values left out;' "$work/damaged-outputs"; then
  echo "the dam monitor example's summary of the damaged readings is not 3 lines skipped, 3 values left out:" >&2
  tail -1 "$work/damaged-outputs" >&2
  exit 1
fi
crossing=$(twin_crossing_day "$source") || exit 1
in_force=$(monitor_level_before "$crossing" <"$work/damaged-outputs")
if [ "$in_force" != ALARM ]; then
  echo "on the damaged readings, the dam monitor example's level before day $crossing is '$in_force', not ALARM" >&2
  exit 1
fi
echo "installed dam monitor example: pkg-config and find_package builds print the same $(grep -c . "$work/monitor-outputs")" \
  "lines, the alarms of suffusion monitor; damaged lines named, the ALARM in force on day $crossing"
