# Fails if lib/single_include/chutedyn/chutedyn.hpp is not what
# lib/tools/amalgamate.cmake makes of the current headers.
#   cmake -DSOURCE_DIR=... -DWORK_DIR=... -P check_single_header.cmake
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} -DOUTPUT=${WORK_DIR}/chutedyn.hpp
                        -P ${SOURCE_DIR}/lib/tools/amalgamate.cmake RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "amalgamation failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/chutedyn.hpp
                        ${SOURCE_DIR}/lib/single_include/chutedyn/chutedyn.hpp RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lib/single_include/chutedyn/chutedyn.hpp is stale: run cmake -P lib/tools/amalgamate.cmake")
endif()
message(STATUS "the single header is current")
