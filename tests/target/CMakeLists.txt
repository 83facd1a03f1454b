# The core's tests on the emulated target (cross builds only).
add_executable(chutedyn_target_tests target_tests.cpp)
set_target_properties(chutedyn_target_tests PROPERTIES SUFFIX .elf)
target_link_libraries(chutedyn_target_tests PRIVATE chutedyn::chutedyn chutedyn_port
                      chutedyn_warnings)
add_test(NAME Target.CoreTests COMMAND chutedyn_target_tests)
# The exact count: a runner that ran fewer tests than written does not pass.
set_tests_properties(Target.CoreTests PROPERTIES
  PASS_REGULAR_EXPRESSION "\n13 tests run, 0 failed"
  FAIL_REGULAR_EXPRESSION "FAIL"
  TIMEOUT 600)
