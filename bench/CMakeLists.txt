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

add_executable(chutedyn_bench step_benchmark.cpp wind_benchmark.cpp)
target_link_libraries(chutedyn_bench PRIVATE chutedyn_case chutedyn_port Catch2::Catch2 chutedyn_warnings)
target_compile_definitions(chutedyn_bench PRIVATE CHUTEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(CHUTEDYN_BUILD_TESTS AND TARGET chutedyn_tests)
  # Only proves the benchmarks run; timings are never asserted in a test.
  add_test(NAME Bench.BenchmarksRun
           COMMAND chutedyn_bench "[benchmark]" --benchmark-samples 2 --benchmark-resamples 10)
endif()
