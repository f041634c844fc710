# Cross-compiling the OpenCV-free core (reference model, geometry, driver),
# elas-board and their tests for the Zynq-7000's Cortex-A9:
#   cmake -S . -B build-arm -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-armhf.cmake
# Tests run under qemu-arm (no binfmt needed). For production, set
# CMAKE_SYSROOT to the PetaLinux SDK sysroot so glibc matches the board.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
set(CMAKE_LIBRARY_ARCHITECTURE arm-linux-gnueabihf)
set(CMAKE_C_FLAGS_INIT "-mcpu=cortex-a9 -mfpu=neon -mfloat-abi=hard")
set(CMAKE_CXX_FLAGS_INIT "-mcpu=cortex-a9 -mfpu=neon -mfloat-abi=hard")
# LD_LIBRARY_PATH=/lib (inside the -L prefix): the cross glibc next to the
# cross ld.so, before the multiarch /lib/arm-linux-gnueabihf that
# libpng-dev:armhf brings with Debian's own libc6:armhf; a mix of the two
# crashes in the first pthread_create.
set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-arm;-L;/usr/arm-linux-gnueabihf;-E;LD_LIBRARY_PATH=/lib")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# The OpenCV tools stay on the build machine; the board gets elas-board.
# Of the verilated models only verif/soc's small synthesis (D = 64) is
# built, for the fake-UIO frame under qemu-arm.
set(ELAS_BUILD_TOOLS OFF CACHE BOOL "" FORCE)
set(ELAS_VERIF_SUBDIRS "soc" CACHE STRING "verif/ subdirectories to build")
