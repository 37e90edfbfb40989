#!/usr/bin/env bash
# Installs the build into a temporary prefix and builds a plain C consumer against it twice:
# with pkg-config and gcc, and with CMake's find_package(suffusion).
# Usage: installed_consumer.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
libdir=$(find "$work/prefix" -name suffusion.pc -printf '%h\n' | head -1)
PKG_CONFIG_PATH=$libdir gcc -std=c99 -Wall -Wextra -Werror "$source/tests/install/consumer/consumer.c" \
  $(PKG_CONFIG_PATH=$libdir pkg-config --cflags --libs suffusion) -o "$work/consumer-pkgconfig"
"$work/consumer-pkgconfig"
cmake -S "$source/tests/install/consumer" -B "$work/cmake-build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/cmake-build" >/dev/null
"$work/cmake-build/consumer"
echo "installed consumer: pkg-config and find_package builds ran"
