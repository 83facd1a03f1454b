# Catch2 benchmarks (hidden from normal test runs by the [.] tag).
find_package(Catch2 2.13)
if(NOT Catch2_FOUND)
  message(WARNING "Catch2 2.13 not found (apt-get install catch2): benchmarks are not built")
  return()
endif()
if(NOT TARGET chutedyn_case)
  message(WARNING "benchmarks read the reference case: configure with CHUTEDYN_BUILD_TOOLS=ON")
  return()
endif()

find_package(Boost 1.74)
if(NOT Boost_FOUND)
  message(WARNING "Boost not found (apt-get install libboost-dev): benchmarks are not built")
  return()
endif()

add_executable(chutedyn_bench step_benchmark.cpp wind_benchmark.cpp integrator_comparison.cpp
               jitter.cpp two_cores.cpp lanes_benchmark.cpp campaign_lanes_benchmark.cpp)
find_package(Threads REQUIRED)
target_link_libraries(chutedyn_bench PRIVATE chutedyn_case chutedyn_port Catch2::Catch2
                      Boost::headers Threads::Threads chutedyn_warnings chutedyn_test_build)
target_compile_definitions(chutedyn_bench PRIVATE CHUTEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# One translation unit: Catch2's and odeint's headers and the simulators the
# files share are compiled once (113 s -> 83 s of CPU; bench/RESULTS.md).
# The deterministic counts come from chutedyn_step_count, built on its own.
set_target_properties(chutedyn_bench PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
# odeint copies steppers whose scratch std::arrays are not initialised until
# first use; GCC then warns inside boost's headers. Not our code, only here.
target_compile_options(chutedyn_bench PRIVATE
  $<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized -Wno-maybe-uninitialized>)

# The lanes benchmark again, built for AVX-512 (8 doubles a register) where
# the compiler targets x86-64: unfused (CHUTEDYN_FUSED_MULTIPLY_ADD=0) and
# Eigen aligned as in the baseline build, so its drops, one by one and in
# lanes, are the bits of the baseline build's. Not in a default build: the
# campaign benchmark ([campaign-lanes]) measures the AVX-512 and AVX2 lanes
# through the campaign's own flyers, and this -O3 copy of the model took
# about 23 s of the test build's CPU; CI builds and runs it on its own.
option(CHUTEDYN_BENCH_LANES_AVX512
       "Build the model-step lanes benchmark for AVX-512 (chutedyn_lanes_avx512)" OFF)
if(CHUTEDYN_BENCH_LANES_AVX512 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_executable(chutedyn_lanes_avx512 lanes_benchmark_avx512.cpp)
  target_link_libraries(chutedyn_lanes_avx512 PRIVATE chutedyn_case chutedyn_port Catch2::Catch2
                        chutedyn_warnings chutedyn_test_build)
  target_compile_definitions(chutedyn_lanes_avx512 PRIVATE
    CHUTEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CHUTEDYN_FUSED_MULTIPLY_ADD=0
    EIGEN_MAX_ALIGN_BYTES=16)
  target_compile_options(chutedyn_lanes_avx512 PRIVATE -O3 -mavx512f -mfma)
endif()

# The soak: 10^8 steps of the reference drops and the energy drift of the
# conservation case over 10^7 (bench/soak.cpp; CI runs it, RESULTS.md has
# its figures).
add_executable(chutedyn_soak soak.cpp)
target_link_libraries(chutedyn_soak PRIVATE chutedyn_case chutedyn_warnings)
target_compile_definitions(chutedyn_soak PRIVATE CHUTEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A fixed amount of work for callgrind (bench/callgrind_counts.sh).
add_executable(chutedyn_step_count step_count.cpp)
target_link_libraries(chutedyn_step_count PRIVATE chutedyn_case chutedyn_warnings)
target_compile_definitions(chutedyn_step_count PRIVATE CHUTEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The steered simulator in a binary of its own: instantiated beside the
# plain one, it changes GCC's inlining of the plain one's step (float: 1591
# -> 1614 instructions), which would then not measure the plain simulator.
add_executable(chutedyn_step_count_steered step_count.cpp)
target_link_libraries(chutedyn_step_count_steered PRIVATE chutedyn_case chutedyn_warnings)
target_compile_definitions(chutedyn_step_count_steered PRIVATE
  CHUTEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CHUTEDYN_STEP_COUNT_STEERED=1)

if(CHUTEDYN_BUILD_TESTS AND TARGET chutedyn_tests)
  # Only proves the benchmarks run (two samples, no warm-up, no bootstrap,
  # which is most of their time); timings are never asserted in a test.
  add_test(NAME Bench.BenchmarksRun
           COMMAND chutedyn_bench "[benchmark]" --benchmark-samples 2 --benchmark-resamples 10
                   --benchmark-warmup-time 0 --benchmark-no-analysis)
  add_test(NAME Bench.RatioTableRuns COMMAND chutedyn_bench "[ratios]")
  set_tests_properties(Bench.RatioTableRuns PROPERTIES
    PASS_REGULAR_EXPRESSION "double, median of 41 interleaved rounds")
  add_test(NAME Bench.StepCountRuns COMMAND chutedyn_step_count float 100 worst)
  set_tests_properties(Bench.StepCountRuns PROPERTIES PASS_REGULAR_EXPRESSION "^100 steps")
  add_test(NAME Bench.SteeredStepCountRuns COMMAND chutedyn_step_count_steered float 100 steered)
  set_tests_properties(Bench.SteeredStepCountRuns PROPERTIES PASS_REGULAR_EXPRESSION "^100 steps")
  add_test(NAME Bench.TwoCoresRuns COMMAND chutedyn_bench "[cores]")
  set_tests_properties(Bench.TwoCoresRuns PROPERTIES
    ENVIRONMENT CHUTEDYN_BENCH_QUICK=1 RUN_SERIAL TRUE TIMEOUT 300
    PASS_REGULAR_EXPRESSION "double, .*results identical: yes")
  add_test(NAME Bench.CampaignLanesRuns COMMAND chutedyn_bench "[campaign-lanes]")
  set_tests_properties(Bench.CampaignLanesRuns PROPERTIES ENVIRONMENT CHUTEDYN_BENCH_QUICK=1
    PASS_REGULAR_EXPRESSION "one by one .* ms.*; CSV identical: yes")
  add_test(NAME Bench.LanesRuns COMMAND chutedyn_bench "[lanes]")
  set_tests_properties(Bench.LanesRuns PROPERTIES
    PASS_REGULAR_EXPRESSION "one by one .* ns, in 8 lanes .* ns")
  if(TARGET chutedyn_lanes_avx512)
    add_test(NAME Bench.LanesAvx512Runs COMMAND sh -c
             "grep -qw avx512f /proc/cpuinfo || { echo 'skipped: no avx512f'; exit 77; }; exec \"$0\" '[lanes]'"
             $<TARGET_FILE:chutedyn_lanes_avx512>)
    set_tests_properties(Bench.LanesAvx512Runs PROPERTIES SKIP_RETURN_CODE 77
      PASS_REGULAR_EXPRESSION "one by one .* ns, in 8 lanes .* ns")
  endif()
  add_test(NAME Bench.JitterRuns COMMAND chutedyn_bench "[jitter]")
  set_tests_properties(Bench.JitterRuns PROPERTIES
    PASS_REGULAR_EXPRESSION "worst: symmetric, decaying, gusts.*\n.*\ndouble" TIMEOUT 300)
endif()
