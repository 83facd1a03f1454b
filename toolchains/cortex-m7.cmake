# Cortex-M7 with double-precision FPU (fpv5-d16), hard-float ABI; double is
# the default scalar. Emulated by QEMU's mps2-an500 board.
#   cmake -S . -B build-m7 --toolchain toolchains/cortex-m7.cmake
set(CHUTEDYN_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(CHUTEDYN_QEMU_MACHINE mps2-an500)
set(CHUTEDYN_QEMU_CPU cortex-m7)
set(CHUTEDYN_TARGET_SCALAR double)
include(${CMAKE_CURRENT_LIST_DIR}/cortex-m-common.cmake)
