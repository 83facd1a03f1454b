# Cortex-M0 (ARMv6-M, no FPU: float in software, soft-float ABI); float is
# the default scalar. Emulated by QEMU's microbit board (nRF51822): 256 KiB
# of flash at 0, 16 KiB of RAM at 0x20000000 (the linker refuses a program
# that does not fit; the 2 KiB stack region is in it, and a step's painted
# stack, bench/TARGETS.md, well inside that).
#   cmake -S . -B build-m0 --toolchain toolchains/cortex-m0.cmake
set(CHUTEDYN_CPU_FLAGS "-mcpu=cortex-m0 -mthumb -mfloat-abi=soft")
set(CHUTEDYN_QEMU_MACHINE microbit)
set(CHUTEDYN_QEMU_CPU cortex-m0)
set(CHUTEDYN_TARGET_SCALAR float)
set(CHUTEDYN_FLASH_SIZE 0x00040000)
set(CHUTEDYN_RAM_SIZE 0x00004000)
include(${CMAKE_CURRENT_LIST_DIR}/cortex-m-common.cmake)
