#!/usr/bin/env bash
# Installs the Debian 12 packages that suffusion's build and tests need, and nothing else.
# Idempotent: when every package is already present it prints one line and changes nothing.
# Usage: scripts/install-deps.sh [cross|fuzz]   (as root, or with sudo available)
#   cross: also what scripts/cross-aarch64.sh needs, the aarch64 cross compiler and QEMU
#   fuzz: also what scripts/fuzz.sh needs, clang and its libFuzzer
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config git  # build tools
  libeigen3-dev                         # dense/sparse linear algebra
  libsuitesparse-dev                    # UMFPACK, compared with MUMPS in the FEM benches
  libmumps-seq-dev                      # MUMPS (sequential): fem_ref's sparse direct solves
  libopenblas0-pthread                  # BLAS for MUMPS' frontal matrices (6x reference BLAS)
  libsundials-dev                       # CVODE/KINSOL/IDA (pulls an MPI/PETSc tree)
  libnlopt-cxx-dev                      # calibration
  libhdf5-dev                           # run files (serial build)
  zlib1g-dev                            # run-file checksums (CRC-32)
  libgsl-dev                            # splines, RNG, least-squares covariance
  libtomlplusplus-dev                   # scene configs
  libcli11-dev                          # command line
  libgtest-dev libbenchmark-dev         # tests and benchmarks
  python3-h5py                          # test: a run file opens in h5py
  gnuplot-nox                           # charts of `suffusion report`
)
if [ "${1:-}" = fuzz ]; then
  packages+=(
    clang-14 libclang-rt-14-dev         # libFuzzer and the sanitizers (scripts/fuzz.sh)
  )
fi
if [ "${1:-}" = cross ]; then
  packages+=(
    g++-aarch64-linux-gnu               # the predictor for 64-bit Arm
    qemu-user                           # runs its C consumer (qemu-aarch64)
  )
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
