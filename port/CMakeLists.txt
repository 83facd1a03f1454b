# port/: the wind-sensor and actuator hooks, their adapters and backends.
#   chutedyn::port       C99 NMEA 0183 MWV parser and sensor, the C hooks, the
#                        actuator adapter (C), and the wind sensor's C++
#                        adapter and log replay (headers); no heap, builds
#                        for any target.
#   chutedyn_port_host   host only: reading text files whole and checked,
#                        loading wind logs from them.
add_library(chutedyn_port STATIC src/actuator_port.c src/nmea_mwv.c src/sim_uart.c)
add_library(chutedyn::port ALIAS chutedyn_port)
target_include_directories(chutedyn_port PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(chutedyn_port PUBLIC chutedyn::chutedyn PRIVATE $<BUILD_INTERFACE:chutedyn_warnings>)
target_link_libraries(chutedyn_port PUBLIC m)
set_target_properties(chutedyn_port PROPERTIES OUTPUT_NAME chutedyn_port EXPORT_NAME port)

install(DIRECTORY include/chutedyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN host EXCLUDE)
install(TARGETS chutedyn_port EXPORT chutedynTargets)

# Cortex-M backend: SysTick tick source (start-up, FPU enable and
# semihosting come from picolibc's crt0 and libsemihost).
if(CMAKE_SYSTEM_PROCESSOR STREQUAL "arm")
  add_library(chutedyn_port_cortex_m STATIC cortex_m/systick.c)
  add_library(chutedyn::port_cortex_m ALIAS chutedyn_port_cortex_m)
  target_link_libraries(chutedyn_port_cortex_m PUBLIC chutedyn_port
                        PRIVATE $<BUILD_INTERFACE:chutedyn_warnings>)
endif()

if(NOT CMAKE_CROSSCOMPILING)
  add_library(chutedyn_port_host STATIC host/text_file.cpp host/wind_log.cpp)
  target_link_libraries(chutedyn_port_host PUBLIC chutedyn_port PRIVATE chutedyn_warnings)
endif()

# libFuzzer target for the NMEA parser (clang only): -DCHUTEDYN_FUZZ=ON.
if(CHUTEDYN_FUZZ)
  add_executable(nmea_fuzz fuzz/nmea_fuzz.c src/nmea_mwv.c)
  target_include_directories(nmea_fuzz PRIVATE include)
  target_compile_options(nmea_fuzz PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all)
  target_link_options(nmea_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(nmea_fuzz PRIVATE m chutedyn_warnings)
endif()
