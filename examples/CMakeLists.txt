# Host tools and examples. They may use the heap, exceptions and the
# standard library freely; the core they call may not.
find_package(nlohmann_json 3 REQUIRED)

# Case-file reader, shared by the CLI and the tests.
add_library(chutedyn_case STATIC cli/case_file.cpp cli/run_case.cpp cli/plot.cpp cli/csv_diff.cpp
            cli/animate.cpp cli/modes.cpp cli/dispersion.cpp cli/output_set.cpp cli/shard.cpp cli/campaign_file.cpp cli/campaign_summary.cpp
            cli/usage.cpp cli/progress.cpp cli/map_output.cpp cli/recorded_drop.cpp cli/lane_campaign.cpp)
# The usage names the build's default scalar.
set_source_files_properties(cli/usage.cpp PROPERTIES
  COMPILE_DEFINITIONS CHUTEDYN_SCALAR_NAME="${CHUTEDYN_SCALAR}")
target_include_directories(chutedyn_case PUBLIC cli guidance)
find_package(Threads REQUIRED)  # the Monte Carlo mode's workers
target_link_libraries(chutedyn_case
  PUBLIC chutedyn::chutedyn chutedyn_port_host Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json chutedyn_warnings)
# Compiled as two translation units that a 2-core build runs side by side:
# the runner (most of the simulators' instantiations) alone, the rest in one
# unity batch (they share the parsing of Eigen and nlohmann-json).
# cli/usage.cpp stays a unit of its own: CMake leaves a source with its own
# COMPILE_DEFINITIONS (the scalar's name, above) out of unity batches.
set_target_properties(chutedyn_case PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
get_target_property(_case_sources chutedyn_case SOURCES)
set_source_files_properties(${_case_sources} PROPERTIES UNITY_GROUP tools)
set_source_files_properties(cli/run_case.cpp PROPERTIES UNITY_GROUP runner)

# Campaign drops in SIMD lanes (cli/lane_campaign.hpp): cli/lane_flyer.cpp
# built once per instruction set (AVX-512: 8 doubles a register; AVX2: 4),
# unfused and with Eigen aligned as the baseline's (the same bits as the
# baseline's drops), each then linked into one relocatable object whose
# symbols are all local but its flyer's (ld -r --force-group-allocation,
# objcopy --keep-global-symbol; GCC emits its inline variables weak, not
# unique, to be localised): no other unit can link to a template instance
# compiled for registers the CPU may lack. Chosen at run time
# (__builtin_cpu_supports). GCC or Clang, x86-64, GNU binutils.
option(CHUTEDYN_LANE_FLYERS "Build the campaign's lane flyers for wider registers (x86-64)" ON)
# GNU ld (lld has no --force-group-allocation) and GNU objcopy, whichever
# linker the compiler uses.
find_program(CHUTEDYN_GNU_LD NAMES ld.bfd)
find_program(CHUTEDYN_GNU_OBJCOPY NAMES objcopy)
# chutedyn_lane_flyer(NAME WIDTH FLAG...): chutedyn_fly_lanes_NAME, WIDTH
# drops a flight, compiled with FLAG..., into chutedyn_case.
function(chutedyn_lane_flyer name width)
  set(units chutedyn_lane_flyer_${name}_units)
  set(flyer chutedyn_fly_lanes_${name})
  set(object ${CMAKE_CURRENT_BINARY_DIR}/lane_flyer_${name}.o)
  add_library(${units} OBJECT cli/lane_flyer.cpp)
  target_include_directories(${units} PRIVATE cli guidance)
  target_link_libraries(${units} PRIVATE chutedyn::chutedyn chutedyn_warnings)
  target_compile_definitions(${units} PRIVATE CHUTEDYN_LANE_WIDTH=${width}
    CHUTEDYN_LANE_FLYER=${flyer} CHUTEDYN_FUSED_MULTIPLY_ADD=0 EIGEN_MAX_ALIGN_BYTES=16)
  target_compile_options(${units} PRIVATE -O3 ${ARGN} -fno-math-errno
    $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  # chutedyn_case is position-independent where the Python module links it.
  set_target_properties(${units} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_custom_command(OUTPUT ${object}
    COMMAND ${CHUTEDYN_GNU_LD} -r --force-group-allocation $<TARGET_OBJECTS:${units}>
            -o ${object}.all.o
    COMMAND ${CHUTEDYN_GNU_OBJCOPY} --keep-global-symbol=${flyer} ${object}.all.o ${object}
    DEPENDS ${units} $<TARGET_OBJECTS:${units}>
    COMMAND_EXPAND_LISTS VERBATIM
    COMMENT "Localising the ${name} lane flyer's symbols")
  set_source_files_properties(${object} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
  target_sources(chutedyn_case PRIVATE ${object})
  string(TOUPPER ${name} upper)
  target_compile_definitions(chutedyn_case PRIVATE CHUTEDYN_HAVE_LANE_FLYER_${upper}=1)
endfunction()
if(CHUTEDYN_LANE_FLYERS AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CHUTEDYN_GNU_LD AND CHUTEDYN_GNU_OBJCOPY)
  chutedyn_lane_flyer(avx512 8 -mavx512f -mfma)
  chutedyn_lane_flyer(avx2 4 -mavx2 -mfma)
endif()

add_executable(chutedyn_cli cli/main.cpp)
target_link_libraries(chutedyn_cli PRIVATE chutedyn_case chutedyn_warnings)

# chutedyn identify (lib/docs/identification.md): Ceres Solver from Debian's
# libceres-dev, where it is found (the command says so where it is not).
find_package(Ceres 2 QUIET)
if(Ceres_FOUND)
  add_library(chutedyn_identify STATIC cli/identify.cpp)
  target_include_directories(chutedyn_identify PUBLIC cli)
  target_link_libraries(chutedyn_identify PUBLIC chutedyn_case Ceres::ceres
                        PRIVATE nlohmann_json::nlohmann_json chutedyn_warnings)
  target_link_libraries(chutedyn_cli PRIVATE chutedyn_identify)
  target_compile_definitions(chutedyn_cli PRIVATE CHUTEDYN_HAVE_CERES=1)
else()
  message(STATUS "chutedyn: no Ceres Solver: chutedyn identify is not built (apt-get install libceres-dev)")
endif()
target_compile_definitions(chutedyn_cli PRIVATE CHUTEDYN_SCALAR_NAME="${CHUTEDYN_SCALAR}")
set_target_properties(chutedyn_cli PROPERTIES
  OUTPUT_NAME chutedyn
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS chutedyn_cli)

# The dozen-line use of the library shown in the README.
add_executable(minimal_drop minimal/minimal_drop.cpp)
target_link_libraries(minimal_drop PRIVATE chutedyn::chutedyn chutedyn_warnings)

# Guidance in the loop: the shipped guided case on the host (as firmware in
# cross builds: the same source).
add_subdirectory(guidance)

# Sensor in the loop: log replay and an NMEA byte stream through the port layer.
add_executable(sensor_in_the_loop sensor/sensor_in_the_loop.cpp)
target_link_libraries(sensor_in_the_loop PRIVATE chutedyn_case chutedyn_port_host chutedyn_warnings)
target_compile_definitions(sensor_in_the_loop PRIVATE CHUTEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Real time: a fixed-rate loop against the monotonic clock, the trainer
# datagram and its receiver (Linux/POSIX host code).
add_library(chutedyn_realtime STATIC realtime/fixed_rate_loop.cpp realtime/trainer_frame.cpp
            realtime/dis_entity_state.cpp)
target_include_directories(chutedyn_realtime PUBLIC realtime)
target_link_libraries(chutedyn_realtime PUBLIC chutedyn::chutedyn PRIVATE chutedyn_warnings)
add_executable(realtime_drop realtime/realtime_drop.cpp)
target_link_libraries(realtime_drop PRIVATE chutedyn_case chutedyn_realtime chutedyn::port
                      nlohmann_json::nlohmann_json chutedyn_warnings)
target_compile_definitions(realtime_drop PRIVATE CHUTEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(trainer_receiver realtime/trainer_receiver.cpp)
target_link_libraries(trainer_receiver PRIVATE chutedyn_realtime chutedyn_warnings)
add_executable(trainer_stick realtime/trainer_stick.cpp)
target_link_libraries(trainer_stick PRIVATE chutedyn_realtime chutedyn_warnings)

# The FMI 2.0 co-simulation FMU over the C API (fmu/, lib/docs/integration.md).
# Not in fuzzing builds (nothing there loads a shared object).
if(NOT CHUTEDYN_FUZZ)
  add_subdirectory(fmu)
endif()

# The browser trainer: the core in WebAssembly and its page (web/).
add_subdirectory(web)

# The C API example of examples/README.md, compiled as C99. Written as a
# user writes it, with plain double literals: with a float library they
# narrow to float, which -Wconversion would flag, so it gets -Wall -Wextra.
add_executable(c_drop c_api/c_drop.c)
target_link_libraries(c_drop PRIVATE chutedyn::c)
target_compile_options(c_drop PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${CHUTEDYN_WERROR}>:-Werror>)
set_target_properties(c_drop PROPERTIES LINKER_LANGUAGE ${CHUTEDYN_C_LINKER_LANGUAGE})
