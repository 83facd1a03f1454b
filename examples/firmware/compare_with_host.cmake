# Runs the firmware in the emulator and the host CLI on the same case and
# scalar, and compares the two CSVs with `chutedyn diff` within TOLERANCES.
#   cmake -DEMULATOR="qemu-run;machine;cpu" -DFIRMWARE=drop_firmware.elf
#         -DHOST_CLI=/path/to/chutedyn -DCASE=case.json -DSCALAR=float
#         -DWORK_DIR=dir -DTOLERANCES="--position-m;1e-3;..." -P compare_with_host.cmake
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${EMULATOR} ${FIRMWARE}
                OUTPUT_FILE ${WORK_DIR}/firmware.csv RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the firmware exited with ${rc}")
endif()
execute_process(COMMAND ${HOST_CLI} run ${CASE} --scalar ${SCALAR} -o ${WORK_DIR}/host.csv
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the host CLI exited with ${rc}")
endif()
execute_process(COMMAND ${HOST_CLI} diff ${WORK_DIR}/firmware.csv ${WORK_DIR}/host.csv ${TOLERANCES}
                OUTPUT_VARIABLE report RESULT_VARIABLE rc)
message("${report}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "firmware and host ${SCALAR} runs differ beyond the tolerances (exit ${rc})")
endif()
