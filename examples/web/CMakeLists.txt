# The browser trainer (README.md here): web_trainer.cpp compiled to
# WebAssembly by Debian's emscripten (em++), and the page, into
# ${PROJECT_BINARY_DIR}/web, a folder any static web server can serve.
# Built when em++ is found (apt-get install emscripten).
find_program(CHUTEDYN_EMXX em++)
if(NOT CHUTEDYN_EMXX)
  message(STATUS "chutedyn: no em++: the browser trainer is not built (apt-get install emscripten)")
  return()
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)  # EIGEN3_INCLUDE_DIR
set(CHUTEDYN_WEB_DIR ${PROJECT_BINARY_DIR}/web CACHE INTERNAL "")
set(_web_case ${CMAKE_CURRENT_SOURCE_DIR}/trainer-case.json)
set(_web_header ${CMAKE_CURRENT_BINARY_DIR}/generated/drop_case.hpp)
add_custom_command(
  OUTPUT ${_web_header}
  COMMAND ${CMAKE_COMMAND} -DCASE=${_web_case} -DOUTPUT=${_web_header}
          -P ${PROJECT_SOURCE_DIR}/examples/firmware/generate_case_header.cmake
  DEPENDS ${_web_case} ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical.csv
          ${PROJECT_SOURCE_DIR}/examples/firmware/generate_case_header.cmake
  COMMENT "Generating drop_case.hpp from trainer-case.json" VERBATIM)
file(GLOB_RECURSE _web_core_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lib/include/*.hpp
     ${PROJECT_SOURCE_DIR}/lib/include/*.h)
set(_web_exports
  _trainer_init _trainer_step _trainer_command _trainer_predict _trainer_view _trainer_view_size
  _trainer_channels _trainer_channel_name _trainer_step_s _trainer_payload_distance_m
  _trainer_canopy_diameter_m)
list(JOIN _web_exports "," _web_exports)
# The core's own rules hold in the browser too: no exceptions, no RTTI, no
# heap in Eigen, the warnings as errors. NODE_PATH: em++'s own JavaScript
# tools find Debian's node modules whichever node runs them.
add_custom_command(
  OUTPUT ${CHUTEDYN_WEB_DIR}/trainer_core.js ${CHUTEDYN_WEB_DIR}/trainer_core.wasm
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CHUTEDYN_WEB_DIR}
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs
          ${CHUTEDYN_EMXX} -std=c++17 -O2 -fno-exceptions -fno-rtti -DEIGEN_NO_MALLOC
          -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror
          -I ${CMAKE_CURRENT_BINARY_DIR}/generated -I ${PROJECT_SOURCE_DIR}/examples/firmware
          -I ${PROJECT_SOURCE_DIR}/lib/include -isystem ${EIGEN3_INCLUDE_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/web_trainer.cpp -o ${CHUTEDYN_WEB_DIR}/trainer_core.js
          -sMODULARIZE=1 -sEXPORT_NAME=createTrainerCore -sENVIRONMENT=web -sFILESYSTEM=0
          -sALLOW_MEMORY_GROWTH=0 -sEXPORTED_FUNCTIONS=${_web_exports}
          -sEXPORTED_RUNTIME_METHODS=cwrap,HEAPF64
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web_trainer.cpp ${_web_header} ${_web_core_headers}
          ${PROJECT_SOURCE_DIR}/examples/firmware/case_structs.hpp
  COMMENT "em++ web_trainer.cpp (WebAssembly)" VERBATIM)
add_custom_command(
  OUTPUT ${CHUTEDYN_WEB_DIR}/index.html ${CHUTEDYN_WEB_DIR}/trainer.js
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CHUTEDYN_WEB_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/index.html
          ${CMAKE_CURRENT_SOURCE_DIR}/trainer.js ${CHUTEDYN_WEB_DIR}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/index.html ${CMAKE_CURRENT_SOURCE_DIR}/trainer.js VERBATIM)
add_custom_target(web_trainer ALL DEPENDS ${CHUTEDYN_WEB_DIR}/trainer_core.js
                  ${CHUTEDYN_WEB_DIR}/index.html)
