# shellcheck shell=bash
# Functions of the install checks, sourced by tests/install/installed_consumer.sh,
# tests/install/installed_monitor_example.sh and scripts/cross-aarch64.sh. Set consumer_cc (the
# C compiler of the pkg-config build, default gcc) and consumer_run (a command that runs the
# programs, e.g. an emulator) to cross-compile.
consumer_cc=(gcc)
consumer_run=()

# suffusion_pc_dir PREFIX: the folder of the suffusion.pc installed in PREFIX.
suffusion_pc_dir() {
  find "$1" -name suffusion.pc -printf '%h\n' | head -1
}

# predictor_alone SOURCE_DIR BUILD_DIR PREFIX [CMAKE_OPTION...]: configures, builds and installs
# the predictor library alone (SUFFUSION_PREDICTOR_ONLY), warnings as errors.
predictor_alone() {
  local source=$1 build=$2 prefix=$3
  shift 3
  cmake -S "$source" -B "$build" -G Ninja -DSUFFUSION_PREDICTOR_ONLY=ON -DSUFFUSION_WERROR=ON "$@" \
    >/dev/null
  cmake --build "$build" >/dev/null
  cmake --install "$build" --prefix "$prefix" >/dev/null
}

# consumer_outputs SOURCE_DIR PREFIX WORK VERSION [CMAKE_OPTION...]: builds the C consumer
# against the predictor in PREFIX with pkg-config and with find_package(suffusion VERSION EXACT)
# (the CMAKE_OPTIONs configure that build), runs both and writes the output to WORK/outputs;
# fails unless pkg-config reports VERSION and both print the same, starting with VERSION.
consumer_outputs() {
  local source=$1 prefix=$2 work=$3 version=$4
  shift 4
  local pc_dir
  pc_dir=$(suffusion_pc_dir "$prefix")
  local pc_version
  pc_version=$(PKG_CONFIG_PATH=$pc_dir pkg-config --modversion suffusion)
  if [ "$pc_version" != "$version" ]; then
    echo "suffusion.pc in $prefix has version $pc_version, not $version" >&2
    return 1
  fi
  # shellcheck disable=SC2046  # pkg-config's flags are words
  "${consumer_cc[@]}" -std=c99 -Wall -Wextra -Werror "$source/tests/install/consumer/consumer.c" \
    $(PKG_CONFIG_PATH=$pc_dir pkg-config --cflags --libs suffusion) -o "$work/consumer-pkgconfig"
  cmake -S "$source/tests/install/consumer" -B "$work/consumer-cmake" -G Ninja \
    -DCMAKE_PREFIX_PATH="$prefix" -DSUFFUSION_EXPECTED_VERSION="$version" "$@" >/dev/null
  cmake --build "$work/consumer-cmake" >/dev/null
  # The library directory, for a shared predictor.
  LD_LIBRARY_PATH="$(dirname "$pc_dir")" "${consumer_run[@]}" "$work/consumer-pkgconfig" \
    >"$work/outputs"
  LD_LIBRARY_PATH="$(dirname "$pc_dir")" "${consumer_run[@]}" "$work/consumer-cmake/consumer" \
    >"$work/outputs-cmake"
  if ! cmp -s "$work/outputs" "$work/outputs-cmake"; then
    echo "the pkg-config and find_package consumers of $prefix print different outputs" >&2
    return 1
  fi
  if [ "$(head -1 "$work/outputs")" != "suffusion $version" ]; then
    echo "the consumer of $prefix reports '$(head -1 "$work/outputs")', not suffusion $version" >&2
    return 1
  fi
}

# dam_consumer_outputs SOURCE_DIR PREFIX WORK CLI: the dam model from C. Exports the C header of
# tests/install/consumer/dam_params.toml with CLI (`suffusion export --c-header`), builds
# dam_consumer.c against the predictor in PREFIX with pkg-config and with find_package (in
# WORK/consumer-cmake, which consumer_outputs configured), runs both on dam_heads.csv into
# WORK/dam-outputs, and fails unless they print the same and their final crest settlement is
# that of `CLI predict` on dam_scene.toml (the same readings) within 1e-12 relative.
dam_consumer_outputs() {
  local source=$1 prefix=$2 work=$3 cli=$4
  local consumer=$source/tests/install/consumer
  local pc_dir
  pc_dir=$(suffusion_pc_dir "$prefix")
  mkdir -p "$work/dam"
  "$cli" export "$consumer/dam_params.toml" --c-header -o "$work/dam/dam_params.h"
  # shellcheck disable=SC2046  # pkg-config's flags are words
  "${consumer_cc[@]}" -std=c99 -Wall -Wextra -Werror -I"$work/dam" "$consumer/dam_consumer.c" \
    $(PKG_CONFIG_PATH=$pc_dir pkg-config --cflags --libs suffusion) -o "$work/dam/consumer-pkgconfig"
  cmake -S "$consumer" -B "$work/consumer-cmake" -DSUFFUSION_DAM_PARAMS_DIR="$work/dam" >/dev/null
  cmake --build "$work/consumer-cmake" --target dam_consumer >/dev/null
  LD_LIBRARY_PATH="$(dirname "$pc_dir")" "${consumer_run[@]}" "$work/dam/consumer-pkgconfig" \
    "$consumer/dam_heads.csv" >"$work/dam-outputs"
  LD_LIBRARY_PATH="$(dirname "$pc_dir")" "${consumer_run[@]}" "$work/consumer-cmake/dam_consumer" \
    "$consumer/dam_heads.csv" >"$work/dam-outputs-cmake"
  if ! cmp -s "$work/dam-outputs" "$work/dam-outputs-cmake"; then
    echo "the pkg-config and find_package dam consumers of $prefix print different outputs" >&2
    return 1
  fi
  "$cli" -q predict "$consumer/dam_scene.toml" -o "$work/dam/predicted.h5" >/dev/null
  local predicted consumed
  predicted=$("$cli" export "$work/dam/predicted.h5" --summary | awk -F, '$1 == "final_settlement_crest" { print $2 }')
  consumed=$(awk '$1 == "final_settlement_crest" { print $2 }' "$work/dam-outputs")
  if ! awk -v a="$consumed" -v b="$predicted" \
      'BEGIN { d = a - b; if (d < 0) d = -d; s = b < 0 ? -b : b; exit !(a != "" && b != "" && d <= 1e-12 * s) }'; then
    echo "the dam consumer of $prefix ends at a crest settlement of '$consumed' m, suffusion predict at '$predicted' m" >&2
    return 1
  fi
}

# monitor_example_outputs SOURCE_DIR PREFIX WORK CLI [CMAKE_OPTION...]: the integrator's example
# examples/dam_monitor against the predictor in PREFIX. Exports the C header of
# configs/params/dam-coarse.toml with CLI, builds dam_monitor.c with pkg-config (its README's
# line) and with find_package (in WORK/monitor-cmake; the CMAKE_OPTIONs configure it), runs both
# on the dam twin's readings into WORK/monitor-outputs, and fails unless both exit 0 and print
# the same, and the level in force when the twin's crest passes 18 mm (twin_crossing_day) is an
# ALARM.
# The pkg-config build stays as WORK/monitor/dam_monitor.
monitor_example_outputs() {
  local source=$1 prefix=$2 work=$3 cli=$4
  shift 4
  local example=$source/examples/dam_monitor
  local readings=$source/configs/scenes/monitor/dam-twin-readings.csv
  local pc_dir
  pc_dir=$(suffusion_pc_dir "$prefix")
  mkdir -p "$work/monitor"
  "$cli" export "$source/configs/params/dam-coarse.toml" --c-header -o "$work/monitor/dam_params.h"
  # shellcheck disable=SC2046  # pkg-config's flags are words
  "${consumer_cc[@]}" -std=c11 -Wall -Wextra -Werror -pedantic -I"$work/monitor" "$example/dam_monitor.c" \
    $(PKG_CONFIG_PATH=$pc_dir pkg-config --cflags --libs suffusion) -o "$work/monitor/dam_monitor"
  cmake -S "$example" -B "$work/monitor-cmake" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
    -DDAM_PARAMS_DIR="$work/monitor" "$@" >/dev/null
  cmake --build "$work/monitor-cmake" >/dev/null
  local build program
  for build in pkgconfig cmake; do
    program=$work/monitor/dam_monitor
    [ "$build" = cmake ] && program=$work/monitor-cmake/dam_monitor
    if ! LD_LIBRARY_PATH="$(dirname "$pc_dir")" "${consumer_run[@]}" "$program" "$readings" \
        >"$work/monitor-outputs-$build" 2>"$work/monitor-errors-$build"; then
      echo "the $build build of the dam monitor example failed on the twin's readings:" >&2
      head -5 "$work/monitor-errors-$build" >&2
      return 1
    fi
  done
  if ! cmp -s "$work/monitor-outputs-pkgconfig" "$work/monitor-outputs-cmake"; then
    echo "the pkg-config and find_package dam monitor examples of $prefix print different outputs:" >&2
    diff "$work/monitor-outputs-pkgconfig" "$work/monitor-outputs-cmake" | head -5 >&2
    return 1
  fi
  cp "$work/monitor-outputs-pkgconfig" "$work/monitor-outputs"
  local crossing in_force
  crossing=$(twin_crossing_day "$source") || return 1
  in_force=$(monitor_level_before "$crossing" <"$work/monitor-outputs")
  if [ "$in_force" != ALARM ]; then
    echo "the dam monitor example's level before day $crossing (the twin's crest at 18 mm) is '$in_force', not ALARM:" >&2
    cat "$work/monitor-outputs" >&2
    return 1
  fi
}

# twin_crossing_day SOURCE_DIR: the day on which the dam twin's true crest settlement
# (configs/scenes/monitor/dam-twin-truth.csv) first reaches 18 mm: 69.
twin_crossing_day() {
  local truth=$1/configs/scenes/monitor/dam-twin-truth.csv
  if ! awk -F, 'NR == 1 && $3 != "settlement_crest_m" { exit 1 }
                NR > 1 && $3 + 0 >= 0.018 { print $1; found = 1; exit }
                END { exit !found }' "$truth"; then
    echo "$truth: no settlement_crest_m column reaching 0.018 m" >&2
    return 1
  fi
}

# monitor_level_before DAY: of the dam monitor example's output (standard input), the level in
# force before DAY (the last change before it; "none" without one, CLEARED after a clearing).
monitor_level_before() {
  awk -v day="$1" '$1 ~ /^(WARNING|ALARM|CLEARED)$/ && $2 == "day" && $3 + 0 < day + 0 { level = $1 }
                   END { print level == "" ? "none" : level }'
}
