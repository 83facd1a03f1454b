// bench/lanes_benchmark.cpp built for AVX-512 (8 doubles a register; the
// flags are bench/CMakeLists.txt's), with its own Catch2 main. ctest starts
// it only where /proc/cpuinfo lists avx512f.
#define CATCH_CONFIG_MAIN
#include "lanes_benchmark.cpp"  // NOLINT(bugprone-suspicious-include): the same benchmark, rebuilt
