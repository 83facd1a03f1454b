# Instruction counts on the emulated targets (cross builds only):
# step_costs.elf, read by bench/target_resources.sh.
set(case_json ${PROJECT_SOURCE_DIR}/examples/cases/flat-circular-still-air.json)
set(case_header ${CMAKE_CURRENT_BINARY_DIR}/generated/drop_case.hpp)
add_custom_command(
  OUTPUT ${case_header}
  COMMAND ${CMAKE_COMMAND} -DCASE=${case_json} -DOUTPUT=${case_header}
          -P ${PROJECT_SOURCE_DIR}/examples/firmware/generate_case_header.cmake
  DEPENDS ${case_json} ${PROJECT_SOURCE_DIR}/examples/cases/flat-circular.csv
          ${PROJECT_SOURCE_DIR}/examples/firmware/generate_case_header.cmake
  COMMENT "Generating drop_case.hpp for step_costs")
add_executable(step_costs step_costs.cpp ${case_header})
set_target_properties(step_costs PROPERTIES SUFFIX .elf)
target_include_directories(step_costs PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated
                           ${PROJECT_SOURCE_DIR}/examples/firmware)
target_link_libraries(step_costs PRIVATE chutedyn::chutedyn chutedyn_port_cortex_m chutedyn_warnings)
# 2 x 17 simulators do not fit a small part's RAM (toolchains/cortex-m0.cmake).
if(DEFINED CHUTEDYN_RAM_SIZE)
  math(EXPR ram_bytes "${CHUTEDYN_RAM_SIZE}")
  if(ram_bytes LESS 65536)
    target_compile_definitions(step_costs PRIVATE CHUTEDYN_STEP_COSTS_COPIES=1
                               CHUTEDYN_STEP_COSTS_GRID=0)
  endif()
endif()

# step_profile.elf, read by bench/target_profile.sh (instructions of a step
# by function and source line).
add_executable(step_profile step_profile.cpp ${case_header})
set_target_properties(step_profile PROPERTIES SUFFIX .elf)
target_include_directories(step_profile PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated
                           ${PROJECT_SOURCE_DIR}/examples/firmware)
target_link_libraries(step_profile PRIVATE chutedyn::chutedyn chutedyn_port_cortex_m chutedyn_warnings)

# predict_costs.elf, read by bench/target_resources.sh: a landing
# prediction of 60 s and a steered step, on the shipped steerable case
# (its own drop_case.hpp, in a folder of its own).
set(steer_json ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical-steerable.json)
set(steer_header ${CMAKE_CURRENT_BINARY_DIR}/generated_steerable/drop_case.hpp)
add_custom_command(
  OUTPUT ${steer_header}
  COMMAND ${CMAKE_COMMAND} -DCASE=${steer_json} -DOUTPUT=${steer_header}
          -P ${PROJECT_SOURCE_DIR}/examples/firmware/generate_case_header.cmake
  DEPENDS ${steer_json} ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical.csv
          ${PROJECT_SOURCE_DIR}/examples/firmware/generate_case_header.cmake
  COMMENT "Generating drop_case.hpp (steerable) for predict_costs")
add_executable(predict_costs predict_costs.cpp ${steer_header})
set_target_properties(predict_costs PROPERTIES SUFFIX .elf)
target_include_directories(predict_costs PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated_steerable
                           ${PROJECT_SOURCE_DIR}/examples/firmware)
target_link_libraries(predict_costs PRIVATE chutedyn::chutedyn chutedyn_port_cortex_m chutedyn_warnings)
