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
# Tolerances. The two runs execute the same arithmetic in the same order
# (IEEE single or double, no FMA contraction in ISO C++ mode on either); they
# differ only where the C libraries' sin, cos, atan2 and sqrt (glibc and
# picolibc, both within an ulp or so) round differently. The reference case
# settles on a stable limit cycle that does not amplify such differences:
# measured float M4F against host float 3.1e-5 m and 5.9e-5 deg at most over
# 40 s, double M7 against host double identical to 12 digits. For scale, a
# perturbation of every operation (float against double) moves it by
# 0.013 deg and 0.2 mm. Float tolerances: 1 mm, 1 mm/s, 5e-3 deg/s, 1e-3 deg
# (15 to 30 times the measured differences, 10 times below float against
# double); double: 1e-6 in every unit (ten orders above double rounding).
set(CHUTEDYN_HOST_CLI "" CACHE FILEPATH "Host chutedyn CLI, for comparing the firmware's CSV")
if(CHUTEDYN_HOST_CLI)
  if(CHUTEDYN_SCALAR STREQUAL "float")
    set(tolerances --position-m 1e-3 --velocity-m-s 1e-3 --rate-deg-s 5e-3 --angle-deg 1e-3)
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
