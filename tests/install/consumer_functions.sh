# shellcheck shell=bash
# Functions of the install checks, sourced by tests/install/installed_consumer.sh and
# scripts/cross-aarch64.sh. Set consumer_cc (the C compiler of the pkg-config build, default
# gcc) and consumer_run (a command that runs the programs, e.g. an emulator) to cross-compile.
consumer_cc=(gcc)
consumer_run=()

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
  pc_dir=$(find "$prefix" -name suffusion.pc -printf '%h\n' | head -1)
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
  pc_dir=$(find "$prefix" -name suffusion.pc -printf '%h\n' | head -1)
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
