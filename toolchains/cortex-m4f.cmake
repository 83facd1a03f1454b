# Cortex-M4 with single-precision FPU (fpv4-sp-d16), hard-float ABI; float
# is the default scalar (the FPU has no double). Emulated by QEMU's
# mps2-an386 board.
#   cmake -S . -B build-m4f --toolchain toolchains/cortex-m4f.cmake
set(CHUTEDYN_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(CHUTEDYN_QEMU_MACHINE mps2-an386)
set(CHUTEDYN_QEMU_CPU cortex-m4)
set(CHUTEDYN_TARGET_SCALAR float)
include(${CMAKE_CURRENT_LIST_DIR}/cortex-m-common.cmake)
