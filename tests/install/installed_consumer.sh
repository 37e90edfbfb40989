#!/usr/bin/env bash
# Installs the build into a temporary prefix and builds a plain C consumer against it twice:
# with pkg-config and gcc, and with CMake's find_package(suffusion), both of which must report
# VERSION, the project's.
# Usage: installed_consumer.sh BUILD_DIR SOURCE_DIR VERSION
set -euo pipefail
build=$1
source=$2
version=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
libdir=$(find "$work/prefix" -name suffusion.pc -printf '%h\n' | head -1)
pc_version=$(PKG_CONFIG_PATH=$libdir pkg-config --modversion suffusion)
[ "$pc_version" = "$version" ] || { echo "suffusion.pc has version $pc_version, not $version" >&2; exit 1; }
PKG_CONFIG_PATH=$libdir gcc -std=c99 -Wall -Wextra -Werror "$source/tests/install/consumer/consumer.c" \
  $(PKG_CONFIG_PATH=$libdir pkg-config --cflags --libs suffusion) -o "$work/consumer-pkgconfig"
"$work/consumer-pkgconfig"
cmake -S "$source/tests/install/consumer" -B "$work/cmake-build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DSUFFUSION_EXPECTED_VERSION="$version" >/dev/null
cmake --build "$work/cmake-build" >/dev/null
"$work/cmake-build/consumer"
echo "installed consumer: pkg-config and find_package builds ran"
