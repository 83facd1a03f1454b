# The core's tests on the emulated target (cross builds only).
add_executable(chutedyn_target_tests target_tests.cpp)
set_target_properties(chutedyn_target_tests PROPERTIES SUFFIX .elf)
target_link_libraries(chutedyn_target_tests PRIVATE chutedyn::chutedyn chutedyn_port
                      chutedyn_warnings)
add_test(NAME Target.CoreTests COMMAND chutedyn_target_tests)
# The exact count: a runner that ran fewer tests than written does not pass.
set_tests_properties(Target.CoreTests PROPERTIES
  PASS_REGULAR_EXPRESSION "\n14 tests run, 0 failed"
  FAIL_REGULAR_EXPRESSION "FAIL"
  TIMEOUT 600)

# The C API from C on the target: every call and error path, the snapshot
# round trip bit for bit, with the target's scalar.
add_executable(chutedyn_target_c_api_test ${PROJECT_SOURCE_DIR}/tests/c/c_api_test.c)
set_target_properties(chutedyn_target_c_api_test PROPERTIES SUFFIX .elf LINKER_LANGUAGE CXX)
target_link_libraries(chutedyn_target_c_api_test PRIVATE chutedyn::c chutedyn_warnings)
add_test(NAME Target.CApiFromC COMMAND chutedyn_target_c_api_test)
set_tests_properties(Target.CApiFromC PROPERTIES
  PASS_REGULAR_EXPRESSION "(^|\n)[0-9]+ checks, 0 failed" FAIL_REGULAR_EXPRESSION "check failed"
  TIMEOUT 600)
# The actuator port from C on the target, through the C API.
add_executable(chutedyn_target_actuator_port_test ${PROJECT_SOURCE_DIR}/tests/c/actuator_port_c_test.c)
set_target_properties(chutedyn_target_actuator_port_test PROPERTIES SUFFIX .elf LINKER_LANGUAGE CXX)
target_link_libraries(chutedyn_target_actuator_port_test PRIVATE chutedyn::c chutedyn_port chutedyn_warnings)
add_test(NAME Target.ActuatorPortFromC COMMAND chutedyn_target_actuator_port_test)
set_tests_properties(Target.ActuatorPortFromC PROPERTIES
  PASS_REGULAR_EXPRESSION "(^|\n)[0-9]+ checks, 0 failed" FAIL_REGULAR_EXPRESSION "check failed"
  TIMEOUT 600)
add_test(NAME Target.CApiObjectHasNoHeapOrExceptionSymbols
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DOBJECTS=$<TARGET_FILE:chutedyn_c>"
                 -P ${PROJECT_SOURCE_DIR}/tests/cmake/check_object_symbols.cmake)
