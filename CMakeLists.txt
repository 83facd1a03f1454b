cmake_minimum_required(VERSION 3.25)

project(chutedyn
  VERSION 0.1.0
  DESCRIPTION "Real-time six-degree-of-freedom model of a fully deployed parachute"
  LANGUAGES C CXX)

include(GNUInstallDirs)

# ISO C++17 for the project's own targets (consumers get cxx_std_17 from
# the target's compile features).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# C99 for the port layer's C sources and the C tests.
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

# Optimised with debug info unless asked otherwise: the CLI and the
# benchmarks are meant to be run, and warnings differ with optimisation.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CHUTEDYN_SCALAR "double" CACHE STRING "Default scalar of chutedyn::Real (float or double)")
set_property(CACHE CHUTEDYN_SCALAR PROPERTY STRINGS float double)
if(NOT CHUTEDYN_SCALAR MATCHES "^(float|double)$")
  message(FATAL_ERROR "CHUTEDYN_SCALAR must be float or double, not '${CHUTEDYN_SCALAR}'")
endif()

if(CMAKE_CROSSCOMPILING)
  set(_chutedyn_host_default OFF)
else()
  set(_chutedyn_host_default ${PROJECT_IS_TOP_LEVEL})
endif()
option(CHUTEDYN_WERROR "Treat warnings as errors in chutedyn's own targets" OFF)
option(CHUTEDYN_BUILD_TOOLS "Build the host command-line tool (needs nlohmann-json3-dev)"
       ${_chutedyn_host_default})
option(CHUTEDYN_BUILD_TESTS "Build the GoogleTest suite (needs googletest)" ${_chutedyn_host_default})
option(CHUTEDYN_BUILD_BENCH "Build the Catch2 benchmarks (needs catch2)" ${_chutedyn_host_default})
option(CHUTEDYN_FUZZ "Build the libFuzzer targets (clang): the NMEA parser; with the tools, the readers (tests/fuzz)" OFF)
set(CHUTEDYN_PYTHON "AUTO" CACHE STRING
    "Build the Python module (needs pybind11-dev, python3-dev): AUTO (if found), ON or OFF")
set_property(CACHE CHUTEDYN_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(CHUTEDYN_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")

option(CHUTEDYN_TEST_DEBUG_INFO
       "Debug information in the tests and benchmarks of a RelWithDebInfo build" OFF)
option(CHUTEDYN_FULL_DEBUG_INFO
       "Full debug information (-g) in the host programs of a RelWithDebInfo build" OFF)

# The host programs of a RelWithDebInfo build (the CLI, the examples, the
# Python module, the FMU) carry line tables and function names (-g1:
# backtraces, profilers and addr2line work; the code is the same bytes)
# but no description of local variables, which doubles their compile time;
# -DCHUTEDYN_FULL_DEBUG_INFO=ON or a Debug build gives full -g. Cross
# builds keep the toolchain's own flags.
if(NOT CHUTEDYN_FULL_DEBUG_INFO AND NOT CMAKE_CROSSCOMPILING)
  add_compile_options($<$<AND:$<CONFIG:RelWithDebInfo>,$<COMPILE_LANGUAGE:C,CXX>>:-g1>)
endif()

# What the test and benchmark programs add to their compile options: no
# debug information in the default (RelWithDebInfo) build unless asked for,
# since -g is about 40 % of their compile time and a test is debugged in a
# Debug build (-DCMAKE_BUILD_TYPE=Debug keeps -g; README, "Tests").
add_library(chutedyn_test_build INTERFACE)
if(NOT CHUTEDYN_TEST_DEBUG_INFO)
  target_compile_options(chutedyn_test_build INTERFACE $<$<CONFIG:RelWithDebInfo>:-g0>)
endif()

if(CHUTEDYN_SANITIZE)
  add_compile_options(-fsanitize=${CHUTEDYN_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${CHUTEDYN_SANITIZE})
endif()

# Fuzzing instruments everything built (the readers and the core they
# drive); the fuzz targets link libFuzzer's main themselves.
if(CHUTEDYN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The core: header-only, Eigen only.
add_subdirectory(lib)
# The wind-sensor hook and its backends.
add_subdirectory(port)

if(CHUTEDYN_BUILD_TOOLS)
  add_subdirectory(examples)
  # The Python module over the host tools (lib/python, lib/docs/python.md).
  if(NOT CHUTEDYN_PYTHON STREQUAL "OFF" AND NOT CHUTEDYN_FUZZ AND NOT CHUTEDYN_SANITIZE)
    add_subdirectory(lib/python)
  endif()
  if(CHUTEDYN_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()

if(CHUTEDYN_BUILD_TESTS)
  include(CTest)
  add_subdirectory(tests)
endif()

if(CHUTEDYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Cross builds (toolchains/): the example firmware and the core's tests on
# the target, run by ctest through CMAKE_CROSSCOMPILING_EMULATOR.
if(CMAKE_CROSSCOMPILING)
  enable_testing()
  add_subdirectory(examples/firmware)
  add_subdirectory(examples/guidance)
  add_subdirectory(tests/target)
  add_subdirectory(bench/target)
endif()
