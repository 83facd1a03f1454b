# Runs guided_drop (in the emulator for a cross build), checks that the
# guided flight lands within MAX_MISS_M of the target and the unguided one
# farther than MIN_UNGUIDED_MISS_M (the guidance did the work), and
# compares its CSV with the host CLI's run of the same case and scalar
# (`chutedyn diff` within TOLERANCES).
#   cmake "-DEMULATOR=qemu-run;machine;cpu" (empty on the host) -DPROGRAM=guided_drop[.elf]
#         -DHOST_CLI=/path/to/chutedyn -DCASE=aeroconical-guided.json -DSCALAR=float
#         -DWORK_DIR=dir -DMAX_MISS_M=5 -DMIN_UNGUIDED_MISS_M=50
#         "-DTOLERANCES=--position-m;1e-3;..." -P check_guided_drop.cmake
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${EMULATOR} ${PROGRAM} OUTPUT_FILE ${WORK_DIR}/program.csv
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "guided_drop exited with ${rc}")
endif()
file(STRINGS ${WORK_DIR}/program.csv report REGEX "^# ")
foreach(line IN LISTS report)
  message("${line}")
endforeach()
string(REGEX MATCH "# guided landing: [^;]*miss from the target ([0-9.]+) m" _ "${report}")
set(guided ${CMAKE_MATCH_1})
string(REGEX MATCH "# unguided landing: [^;]*miss from the target ([0-9.]+) m" _ "${report}")
set(unguided ${CMAKE_MATCH_1})
if(guided STREQUAL "" OR unguided STREQUAL "")
  message(FATAL_ERROR "guided_drop printed no landing lines")
endif()
if(guided GREATER ${MAX_MISS_M})
  message(FATAL_ERROR "the guided landing is ${guided} m from the target (at most ${MAX_MISS_M})")
endif()
if(NOT unguided GREATER ${MIN_UNGUIDED_MISS_M})
  message(FATAL_ERROR "the unguided landing is only ${unguided} m from the target: the case does not test the guidance")
endif()
execute_process(COMMAND ${HOST_CLI} run ${CASE} --scalar ${SCALAR} -o ${WORK_DIR}/host.csv
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the host CLI exited with ${rc}")
endif()
execute_process(COMMAND ${HOST_CLI} diff ${WORK_DIR}/program.csv ${WORK_DIR}/host.csv ${TOLERANCES}
                OUTPUT_VARIABLE diff RESULT_VARIABLE rc)
message("${diff}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "guided_drop and the host CLI's ${SCALAR} runs differ beyond the tolerances (exit ${rc})")
endif()
