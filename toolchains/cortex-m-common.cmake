# Shared part of the Cortex-M toolchain files: Debian's gcc-arm-none-eabi
# with picolibc (packages gcc-arm-none-eabi, picolibc-arm-none-eabi,
# libstdc++-arm-none-eabi-picolibc), semihosting start-up and I/O for the
# emulated runs, and QEMU (qemu-system-arm) as the emulator ctest uses.
#
# Set before including: CHUTEDYN_CPU_FLAGS, CHUTEDYN_QEMU_MACHINE,
# CHUTEDYN_QEMU_CPU, CHUTEDYN_TARGET_SCALAR; optionally CHUTEDYN_FLASH_SIZE
# and CHUTEDYN_RAM_SIZE (bytes).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# No executable can run at configure time: test the compiler with a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Flight-software flags: no exceptions, no RTTI, sections for --gc-sections.
# -fno-math-errno: nothing reads errno, and a square root is then its one
# FPU instruction, without a test and a call of sqrtf to set errno.
# EIGEN_MAX_STATIC_ALIGN_BYTES=0: Eigen aligns fixed-size objects to 16
# bytes on every ARM, for SIMD that the M profile does not have; without it
# no stack frame is realigned or padded and no object carries padding. It
# changes the layout of Eigen's types, so every translation unit of a
# firmware must be compiled with it (toolchains/README.md).
set(CMAKE_C_FLAGS_INIT "${CHUTEDYN_CPU_FLAGS} --specs=picolibc.specs -ffunction-sections -fdata-sections -fno-math-errno")
set(CMAKE_CXX_FLAGS_INIT
    "${CHUTEDYN_CPU_FLAGS} --specs=picolibcpp.specs -ffunction-sections -fdata-sections -fno-math-errno -fno-exceptions -fno-rtti -fno-threadsafe-statics -DEIGEN_MAX_STATIC_ALIGN_BYTES=0")
# The memory map, settable by the toolchain file: by default the MPS2
# boards' (QEMU hw/arm/mps2.c): 4 MiB of SSRAM1 at 0 for code, 4 MiB of
# SSRAM2/3 at 0x20000000 for data. The stack region is picolibc's linker
# script's (its .stack section: 2 KiB with this picolibc, whose script does
# take no __stack_size from the command line; arm-none-eabi-size -A shows it).
if(NOT DEFINED CHUTEDYN_FLASH_SIZE)
  set(CHUTEDYN_FLASH_SIZE 0x00400000)
endif()
if(NOT DEFINED CHUTEDYN_RAM_SIZE)
  set(CHUTEDYN_RAM_SIZE 0x00400000)
endif()
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "--crt0=semihost --oslib=semihost -Wl,--gc-sections -Wl,--defsym=__flash=0x00000000 -Wl,--defsym=__flash_size=${CHUTEDYN_FLASH_SIZE} -Wl,--defsym=__ram=0x20000000 -Wl,--defsym=__ram_size=${CHUTEDYN_RAM_SIZE}")

# Eigen is header-only: the host's copy serves the target too.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)

set(CHUTEDYN_SCALAR ${CHUTEDYN_TARGET_SCALAR} CACHE STRING "Default scalar of chutedyn::Real")
set(CMAKE_CROSSCOMPILING_EMULATOR
    ${CMAKE_CURRENT_LIST_DIR}/qemu-run;${CHUTEDYN_QEMU_MACHINE};${CHUTEDYN_QEMU_CPU}
    CACHE STRING "How ctest runs a target program")
