# Guidance in the loop (examples/guidance/README.md): guided_drop flies the
# shipped guided case with its numbers generated from the case file at
# build time, on the host (examples/CMakeLists.txt) and as Cortex-M
# firmware (examples/firmware/CMakeLists.txt): the same source.
set(guided_json ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical-guided.json)
set(guided_header ${CMAKE_CURRENT_BINARY_DIR}/generated_guided/drop_case.hpp)
add_custom_command(
  OUTPUT ${guided_header}
  COMMAND ${CMAKE_COMMAND} -DCASE=${guided_json} -DOUTPUT=${guided_header}
          -P ${PROJECT_SOURCE_DIR}/examples/firmware/generate_case_header.cmake
  DEPENDS ${guided_json} ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical.csv
          ${PROJECT_SOURCE_DIR}/examples/firmware/generate_case_header.cmake
  COMMENT "Generating drop_case.hpp from aeroconical-guided.json")
add_executable(guided_drop guided_drop.cpp ${guided_header})
target_include_directories(guided_drop PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated_guided
                           ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/examples/firmware)
target_link_libraries(guided_drop PRIVATE chutedyn::chutedyn chutedyn_port chutedyn_warnings)
if(CMAKE_CROSSCOMPILING)
  set_target_properties(guided_drop PROPERTIES SUFFIX .elf)
  target_link_libraries(guided_drop PRIVATE chutedyn_port_cortex_m)
endif()

# The guided landing within 5 m of the target (measured: 0.88 m in double,
# 1.12 m in float on the host and the Cortex-M4F; the GNSS noise alone is
# 1.5 m per axis), the unguided one beyond 50 m (111 m), and the trajectory
# the CLI's `chutedyn run` of the same case and scalar: on the host exactly
# (the same code), on a target within the firmware tolerances of
# examples/firmware/CMakeLists.txt (fused multiply-adds; measured on the
# Cortex-M4F against host float: 3.1e-5 m, 9.6e-7 m/s, 2.8e-6 deg/s,
# 7.6e-6 deg, 1.2e-7 in the positions).
if(CMAKE_CROSSCOMPILING)
  if(CHUTEDYN_HOST_CLI)
    if(CHUTEDYN_SCALAR STREQUAL "float")
      set(guided_tolerances --position-m 1e-3 --velocity-m-s 1e-4 --rate-deg-s 1e-3
                            --angle-deg 1e-3 --control 1e-5)
    else()
      set(guided_tolerances --position-m 1e-6 --velocity-m-s 1e-6 --rate-deg-s 1e-6
                            --angle-deg 1e-6 --control 1e-6)
    endif()
    add_test(NAME Guidance.FirmwareLandsNearTheTargetAsTheHostDoes
             COMMAND ${CMAKE_COMMAND} "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
                     -DPROGRAM=$<TARGET_FILE:guided_drop> -DHOST_CLI=${CHUTEDYN_HOST_CLI}
                     -DCASE=${guided_json} -DSCALAR=${CHUTEDYN_SCALAR}
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/guided -DMAX_MISS_M=5
                     -DMIN_UNGUIDED_MISS_M=50 "-DTOLERANCES=${guided_tolerances}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_guided_drop.cmake)
    set_tests_properties(Guidance.FirmwareLandsNearTheTargetAsTheHostDoes PROPERTIES TIMEOUT 600)
  endif()
  add_test(NAME Guidance.FirmwareHasNoHeapOrExceptionSymbols
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:guided_drop>
                   -P ${PROJECT_SOURCE_DIR}/examples/firmware/check_firmware_symbols.cmake)
endif()
# On the host: Guidance.HostProgramLandsNearTheTargetAsTheCliDoes (tests/CMakeLists.txt).
