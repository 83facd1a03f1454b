# chutedyn.fmu (lib/docs/integration.md): an FMI 2.0 co-simulation FMU over
# the C API. The shared library binaries/linux64/chutedyn.so exports only
# the fmi2 functions; modelDescription.xml is written by a host program from
# the same variable list (fmu_variables.hpp); resources/ holds the default
# case and its table. The unpacked tree is ${CHUTEDYN_FMU_DIR}, the zip
# ${PROJECT_BINARY_DIR}/chutedyn.fmu.
set(CHUTEDYN_FMU_DIR ${CMAKE_CURRENT_BINARY_DIR}/chutedyn.fmu.d CACHE INTERNAL "")
set(CHUTEDYN_FMU_FILE ${PROJECT_BINARY_DIR}/chutedyn.fmu CACHE INTERNAL "")
set(_fmu_default_case ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical-steerable.json)
set(_fmu_default_table ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical.csv)

# Everything the shared object links is position independent.
set_target_properties(chutedyn_c chutedyn_case chutedyn_port_host PROPERTIES
  POSITION_INDEPENDENT_CODE ON)

add_library(chutedyn_fmu_variables STATIC fmu_variables.cpp)
target_include_directories(chutedyn_fmu_variables PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chutedyn_fmu_variables PUBLIC chutedyn::chutedyn chutedyn_c
                      PRIVATE chutedyn_warnings)
set_target_properties(chutedyn_fmu_variables PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(chutedyn_fmu MODULE fmu_instance.cpp fmu_functions.cpp)
target_link_libraries(chutedyn_fmu PRIVATE chutedyn_fmu_variables chutedyn_case chutedyn_c
                      nlohmann_json::nlohmann_json chutedyn_warnings)
set_target_properties(chutedyn_fmu PROPERTIES
  OUTPUT_NAME chutedyn PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${CHUTEDYN_FMU_DIR}/binaries/linux64
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  UNITY_BUILD OFF)
# No symbol of the static libraries leaks out, none is left undefined.
target_link_options(chutedyn_fmu PRIVATE -Wl,--exclude-libs,ALL
                    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
# (Not with sanitizers: their runtime is the importer's, left undefined here.)
if(NOT CHUTEDYN_SANITIZE)
  target_link_options(chutedyn_fmu PRIVATE -Wl,-z,defs)
endif()
set_property(TARGET chutedyn_fmu APPEND PROPERTY LINK_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
if(CMAKE_CXX_FLAGS MATCHES "--coverage")
  target_link_options(chutedyn_fmu PRIVATE --coverage)
endif()

add_executable(write_model_description write_model_description.cpp)
target_link_libraries(write_model_description PRIVATE chutedyn_fmu_variables chutedyn_case
                      chutedyn_warnings)

add_custom_command(
  OUTPUT ${CHUTEDYN_FMU_DIR}/modelDescription.xml
  COMMAND write_model_description ${_fmu_default_case} ${CHUTEDYN_FMU_DIR}/modelDescription.xml
  DEPENDS write_model_description ${_fmu_default_case} ${_fmu_default_table}
  COMMENT "modelDescription.xml of chutedyn.fmu" VERBATIM)
add_custom_command(
  OUTPUT ${CHUTEDYN_FMU_DIR}/resources/default-case.json ${CHUTEDYN_FMU_DIR}/resources/aeroconical.csv
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CHUTEDYN_FMU_DIR}/resources
  COMMAND ${CMAKE_COMMAND} -E copy ${_fmu_default_case} ${CHUTEDYN_FMU_DIR}/resources/default-case.json
  COMMAND ${CMAKE_COMMAND} -E copy ${_fmu_default_table} ${CHUTEDYN_FMU_DIR}/resources/aeroconical.csv
  DEPENDS ${_fmu_default_case} ${_fmu_default_table} VERBATIM)
add_custom_command(
  OUTPUT ${CHUTEDYN_FMU_FILE}
  COMMAND ${CMAKE_COMMAND} -E rm -f ${CHUTEDYN_FMU_FILE}
  COMMAND ${CMAKE_COMMAND} -E chdir ${CHUTEDYN_FMU_DIR}
          ${CMAKE_COMMAND} -E tar cf ${CHUTEDYN_FMU_FILE} --format=zip
          modelDescription.xml binaries resources
  DEPENDS chutedyn_fmu ${CHUTEDYN_FMU_DIR}/modelDescription.xml
          ${CHUTEDYN_FMU_DIR}/resources/default-case.json ${CHUTEDYN_FMU_DIR}/resources/aeroconical.csv
  COMMENT "chutedyn.fmu" VERBATIM)
add_custom_target(chutedyn_fmu_package ALL DEPENDS ${CHUTEDYN_FMU_FILE})
install(FILES ${CHUTEDYN_FMU_FILE} DESTINATION share/chutedyn COMPONENT fmu)
