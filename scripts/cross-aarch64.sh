#!/usr/bin/env bash
# The embedded predictor on 64-bit Arm: builds the predictor alone without exceptions and RTTI
# (SUFFUSION_EMBEDDED) for x86-64 and, with cmake/aarch64-linux-gnu.cmake, for aarch64; runs the
# fixed scenario of the C consumer (tests/install/consumer) natively and under qemu-aarch64;
# prints the code size on each architecture and exits 1 unless both print the same outputs,
# all digits. Installs the cross compiler and QEMU when missing. Results: docs/embedded.md.
# Usage: scripts/cross-aarch64.sh [CMAKE_OPTION...]   (for both builds, e.g. a compiler launcher;
#        the build type is the ci preset's, RelWithDebInfo, unless given)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh cross
source=$PWD
# shellcheck source=SCRIPTDIR/../tests/install/consumer_functions.sh
. tests/install/consumer_functions.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
toolchain=-DCMAKE_TOOLCHAIN_FILE=$source/cmake/aarch64-linux-gnu.cmake

mkdir "$work/x86-64" "$work/aarch64"
predictor_alone "$source" "$work/x86-64/build" "$work/x86-64/prefix" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSUFFUSION_EMBEDDED=ON "$@"
predictor_alone "$source" "$work/aarch64/build" "$work/aarch64/prefix" "$toolchain" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSUFFUSION_EMBEDDED=ON "$@"
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$work/x86-64/build/CMakeCache.txt")

consumer_outputs "$source" "$work/x86-64/prefix" "$work/x86-64" "$version"
consumer_cc=(aarch64-linux-gnu-gcc)
consumer_run=(qemu-aarch64 -L /usr/aarch64-linux-gnu)
# The cross build's package search stays in the sysroot but for the package named here.
consumer_outputs "$source" "$work/aarch64/prefix" "$work/aarch64" "$version" "$toolchain" \
  -Dsuffusion_DIR="$(dirname "$(find "$work/aarch64/prefix" -name suffusionConfig.cmake)")"

# Code: the .text sections of the library's objects, and all read-only sections (Berkeley
# `size` text: code, constants, unwind tables); then the consumer linked with it, where each
# inline function is once and only the objects the C ABI needs are in.
text_sections() { "$1" -A "$2" | awk '$1 ~ /^\.text/ { s += $2 } END { print s }'; }
berkeley_text() { "$1" -t "$2" | awk 'END { print $1 }'; }
x86_size=size
arm_size=aarch64-linux-gnu-size
x86_lib=$(find "$work/x86-64/prefix" -name libsuffusion_predictor.a)
arm_lib=$(find "$work/aarch64/prefix" -name libsuffusion_predictor.a)
printf '%-58s %8s %8s\n' "code size [bytes], SUFFUSION_EMBEDDED" x86-64 aarch64
printf '%-58s %8s %8s\n' "libsuffusion_predictor.a, .text sections" \
  "$(text_sections $x86_size "$x86_lib")" "$(text_sections $arm_size "$arm_lib")"
printf '%-58s %8s %8s\n' "libsuffusion_predictor.a, text (size -t)" \
  "$(berkeley_text $x86_size "$x86_lib")" "$(berkeley_text $arm_size "$arm_lib")"
printf '%-58s %8s %8s\n' "tests/install/consumer linked with it, text" \
  "$(berkeley_text $x86_size "$work/x86-64/consumer-pkgconfig")" \
  "$(berkeley_text $arm_size "$work/aarch64/consumer-pkgconfig")"

rows=$(($(wc -l <"$work/x86-64/outputs") - 1))
if cmp -s "$work/x86-64/outputs" "$work/aarch64/outputs"; then
  echo "cross-aarch64: the $rows outputs of x86-64 and aarch64 (qemu) are the same, all digits"
  exit 0
fi
# The largest relative difference over the numbers of all outputs, and where.
awk 'NR == FNR { for (i = 1; i <= NF; ++i) a[FNR, i] = $i; next }
     { for (i = 1; i <= NF; ++i) {
         x = a[FNR, i]; y = $i
         if (x == y) continue
         d = x - y; m = x < 0 ? -x : x; n = y < 0 ? -y : y
         r = (d < 0 ? -d : d) / (m > n ? m : n)
         if (r > worst) { worst = r; at = "line " FNR ", field " i }
     } }
     END { printf "cross-aarch64: the outputs differ; largest relative difference %.3g (%s)\n", worst, at }' \
  "$work/x86-64/outputs" "$work/aarch64/outputs"
diff "$work/x86-64/outputs" "$work/aarch64/outputs" | head -4
exit 1
