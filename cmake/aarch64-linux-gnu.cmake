# Toolchain file: 64-bit Arm Linux with Debian's cross compiler (g++-aarch64-linux-gnu), for
# the predictor alone (SUFFUSION_PREDICTOR_ONLY). scripts/cross-aarch64.sh uses it.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Eigen is headers only: the host's package serves every architecture.
set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen's CMake package, the host's")
# Programs built here run under user-mode QEMU (Debian's qemu-user) with the cross sysroot.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu)
