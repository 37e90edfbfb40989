#!/usr/bin/env bash
# The predictor as its consumers get it. Installs BUILD_DIR (its static predictor) into a
# temporary prefix; builds the predictor alone again as KIND (in BUILD_DIR/predictor-KIND, kept
# for the next run) and installs it into another:
#   shared    a shared library (SUFFUSION_PREDICTOR_SHARED), which must export the C ABI only
#             (suffusion_*) under the SONAME libsuffusion_predictor.so.MAJOR.MINOR;
#   embedded  without exceptions and RTTI (SUFFUSION_EMBEDDED), whose objects must neither
#             throw, catch nor carry type information.
# Against each, a plain C consumer is built with pkg-config and with find_package and run: all
# must print the same outputs, all digits, and VERSION. So is the dam consumer, with the C header
# that BUILD_DIR's `suffusion export --c-header` makes of its parameter file: its final crest
# settlement must be `suffusion predict`'s on the same readings.
# Usage: installed_consumer.sh BUILD_DIR SOURCE_DIR VERSION shared|embedded [CMAKE_OPTION...]
#   (the CMAKE_OPTIONs configure the second build: BUILD_DIR's compiler and build type)
set -euo pipefail
build=$1
source=$2
version=$3
kind=$4
shift 4
# shellcheck source=SCRIPTDIR/consumer_functions.sh
. "$source/tests/install/consumer_functions.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

mkdir "$work/static" "$work/$kind"
cmake --install "$build" --prefix "$work/static/prefix" >/dev/null
cli=$build/apps/suffusion
[ -x "$cli" ] || { echo "installed_consumer: $cli not found; build the suffusion target first" >&2; exit 1; }
consumer_outputs "$source" "$work/static/prefix" "$work/static" "$version"
dam_consumer_outputs "$source" "$work/static/prefix" "$work/static" "$cli"

case $kind in
  shared) option=-DSUFFUSION_PREDICTOR_SHARED=ON ;;
  embedded) option=-DSUFFUSION_EMBEDDED=ON ;;
  *) echo "unknown kind $kind" >&2; exit 2 ;;
esac
predictor_alone "$source" "$build/predictor-$kind" "$work/$kind/prefix" "$option" "$@"
consumer_outputs "$source" "$work/$kind/prefix" "$work/$kind" "$version"
dam_consumer_outputs "$source" "$work/$kind/prefix" "$work/$kind" "$cli"
for outputs in outputs dam-outputs; do
  if ! cmp -s "$work/static/$outputs" "$work/$kind/$outputs"; then
    echo "the $kind predictor's $outputs differ from the static one's:" >&2
    diff "$work/static/$outputs" "$work/$kind/$outputs" | head -5 >&2
    exit 1
  fi
done

if [ "$kind" = shared ]; then
  library=$(find "$work/shared/prefix" -name 'libsuffusion_predictor.so.*.*.*')
  soname=$(objdump -p "$library" | awk '$1 == "SONAME" { print $2 }')
  if [ "$soname" != "libsuffusion_predictor.so.${version%.*}" ]; then
    echo "the shared predictor's SONAME is '$soname'" >&2
    exit 1
  fi
  exported=$(nm -D --defined-only "$library" | awk '{ print $NF }')
  if grep -v '^suffusion_' <<<"$exported"; then
    echo "the shared predictor exports the symbols above, beyond the C ABI" >&2
    exit 1
  fi
  if ! grep -qx suffusion_create <<<"$exported"; then
    echo "the shared predictor does not export suffusion_create" >&2
    exit 1
  fi
  echo "shared predictor: $soname exports $(wc -l <<<"$exported") symbols, all suffusion_*"
else
  # Undefined references to the C++ runtime's throw, catch and personality routines, and
  # type information (_ZTI) of any class, defined or not.
  found=$(nm -A "$(find "$work/embedded/prefix" -name libsuffusion_predictor.a)" |
            grep -E ' U (__cxa_throw|__cxa_begin_catch|__gxx_personality_v0)$| _ZTI' || true)
  if [ -n "$found" ]; then
    echo "the embedded predictor still has exception or RTTI symbols:" >&2
    echo "$found" | head -5 >&2
    exit 1
  fi
fi
echo "installed consumer: static and $kind predictors, pkg-config and find_package builds, same outputs;" \
  "the dam consumer's final crest settlement is suffusion predict's"
