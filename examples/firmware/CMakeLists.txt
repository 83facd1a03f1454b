# The example firmware (cross builds only): drop_firmware.elf flies the
# project's flat-circular-still-air case with its numbers generated from the
# case file at build time.
set(case_json ${PROJECT_SOURCE_DIR}/examples/cases/flat-circular-still-air.json)
set(case_table ${PROJECT_SOURCE_DIR}/examples/cases/flat-circular.csv)
set(case_header ${CMAKE_CURRENT_BINARY_DIR}/generated/drop_case.hpp)
add_custom_command(
  OUTPUT ${case_header}
  COMMAND ${CMAKE_COMMAND} -DCASE=${case_json} -DOUTPUT=${case_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_case_header.cmake
  DEPENDS ${case_json} ${case_table} ${CMAKE_CURRENT_SOURCE_DIR}/generate_case_header.cmake
  COMMENT "Generating drop_case.hpp from flat-circular-still-air.json")

add_executable(drop_firmware drop_firmware.cpp ${case_header})
set_target_properties(drop_firmware PROPERTIES SUFFIX .elf)
target_include_directories(drop_firmware PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(drop_firmware PRIVATE chutedyn::chutedyn chutedyn_port chutedyn_port_cortex_m
                      chutedyn_warnings)
target_compile_options(drop_firmware PRIVATE -fstack-usage)
target_link_options(drop_firmware PRIVATE -Wl,-Map=$<TARGET_FILE_DIR:drop_firmware>/drop_firmware.map)

add_test(NAME Firmware.FliesTheReferenceDrop COMMAND drop_firmware)
set_tests_properties(Firmware.FliesTheReferenceDrop PROPERTIES
  PASS_REGULAR_EXPRESSION "# NMEA sentences 400, wind samples accepted 400"
  TIMEOUT 300)

# The firmware's trajectory against the host CLI's, same case, same scalar.
# Give the host tool with -DCHUTEDYN_HOST_CLI=/path/to/build/chutedyn.
#
# Two firmware builds. drop_firmware fuses multiply-adds as these FPUs do
# (fused.hpp; the host's default build does not), so it agrees with the
# host to tolerances: each fused operation rounds once instead of twice,
# and those last-bit differences move the swing a little. Measured on the
# reference drop (40 s), M4F float against host float: at most 3.1e-5 m
# (one float ulp of z1 at 309 m), 2.6e-6 m/s, 2.1e-5 deg/s and 2.1e-5 deg;
# M7 double against host double: identical in all printed digits. The
# tolerances: float 1 mm, 1e-4 m/s, 1e-3 deg/s and 1e-3 deg (30 to 50 times
# the measured difference and 13 times below the float/double spread of
# 0.013 deg), double 1e-6 in every unit.
#
# drop_firmware_unfused is the same program built with
# CHUTEDYN_FUSED_MULTIPLY_ADD=0: tolerance none. The two runs then execute
# the same IEEE arithmetic in the same order (single or double, no FMA
# contraction: lib/CMakeLists.txt) and the model calls no C library
# function whose rounding could differ: sin, cos and atan2 are the core's
# own (trig.hpp), sqrt and division are exact roundings everywhere. So it
# prints the host's CSV digit for digit (float on the M4F, double on the
# M7). Where that would not hold: the host reads state components below
# 1e-8 (float) as zero and the Cortex-M FPUs, which handle subnormals at
# full speed, do not (numerics.hpp); a case whose states pass that close to
# zero may differ in the last digits from then on. The reference case
# does not.
add_executable(drop_firmware_unfused drop_firmware.cpp ${case_header})
set_target_properties(drop_firmware_unfused PROPERTIES SUFFIX .elf)
target_include_directories(drop_firmware_unfused PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(drop_firmware_unfused PRIVATE chutedyn::chutedyn chutedyn_port
                      chutedyn_port_cortex_m chutedyn_warnings)
target_compile_definitions(drop_firmware_unfused PRIVATE CHUTEDYN_FUSED_MULTIPLY_ADD=0)

set(CHUTEDYN_HOST_CLI "" CACHE FILEPATH "Host chutedyn CLI, for comparing the firmware's CSV")
if(CHUTEDYN_HOST_CLI)
  if(CHUTEDYN_SCALAR STREQUAL "float")
    set(tolerances --position-m 1e-3 --velocity-m-s 1e-4 --rate-deg-s 1e-3 --angle-deg 1e-3)
  else()
    set(tolerances --position-m 1e-6 --velocity-m-s 1e-6 --rate-deg-s 1e-6 --angle-deg 1e-6)
  endif()
  add_test(NAME Firmware.MatchesTheHostRun
           COMMAND ${CMAKE_COMMAND} "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
                   -DFIRMWARE=$<TARGET_FILE:drop_firmware> -DHOST_CLI=${CHUTEDYN_HOST_CLI}
                   -DCASE=${case_json} -DSCALAR=${CHUTEDYN_SCALAR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/compare "-DTOLERANCES=${tolerances}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_host.cmake)
  set_tests_properties(Firmware.MatchesTheHostRun PROPERTIES TIMEOUT 300)
  set(exact --position-m 0 --velocity-m-s 0 --rate-deg-s 0 --angle-deg 0)
  add_test(NAME Firmware.UnfusedMatchesTheHostRunExactly
           COMMAND ${CMAKE_COMMAND} "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
                   -DFIRMWARE=$<TARGET_FILE:drop_firmware_unfused> -DHOST_CLI=${CHUTEDYN_HOST_CLI}
                   -DCASE=${case_json} -DSCALAR=${CHUTEDYN_SCALAR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/compare_unfused "-DTOLERANCES=${exact}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_host.cmake)
  set_tests_properties(Firmware.UnfusedMatchesTheHostRunExactly PROPERTIES TIMEOUT 300)
else()
  message(STATUS "CHUTEDYN_HOST_CLI not set: the firmware is not compared with the host run")
endif()

# The linked firmware holds no heap or exception machinery: no malloc, free,
# operator new/delete, __cxa_throw (arm-none-eabi-nm on the ELF).
add_test(NAME Firmware.HasNoHeapOrExceptionSymbols
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:drop_firmware>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware_symbols.cmake)

# The core alone, for the resource report (bench/target_resources.sh).
add_library(chutedyn_core_object OBJECT core_object.cpp)
target_link_libraries(chutedyn_core_object PRIVATE chutedyn::chutedyn chutedyn_port chutedyn_warnings)
target_compile_options(chutedyn_core_object PRIVATE -fstack-usage -fcallgraph-info=su)
