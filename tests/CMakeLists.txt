# GoogleTest suite. Every test case is registered with ctest by name.
find_package(GTest)
if(NOT GTest_FOUND)
  message(WARNING "GoogleTest not found (apt-get install libgtest-dev): tests are not built")
  return()
endif()
include(GoogleTest)
if(NOT TARGET chutedyn_cli)
  message(FATAL_ERROR "the tests run the CLI: configure with CHUTEDYN_BUILD_TOOLS=ON")
endif()
find_package(nlohmann_json 3 REQUIRED)

set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${scratch})

# How the GoogleTest programs are compiled in the default (RelWithDebInfo)
# build: -O1, which compiles them in far less time than -O2 and runs the
# suite in about the same time, and in unity groups of files, so
# the simulators that several files fly are instantiated and optimised once
# per group instead of once per file (bench/RESULTS.md has the figures).
# Results do not depend on it: x86-64 without contraction
# (-ffp-contract=off) rounds the same at every -O, and the golden and
# host-versus-CLI comparisons are bit for bit at both levels. Each test
# file's helpers are in its own anonymous namespace, which a group merges:
# two files of one program may not define the same helper name (the
# compiler says so).
add_library(chutedyn_test_program INTERFACE)
target_link_libraries(chutedyn_test_program INTERFACE chutedyn_test_build)
target_compile_options(chutedyn_test_program INTERFACE $<$<CONFIG:RelWithDebInfo>:-O1>)

# Everything that needs the case reader, the CLI or both scalars, in four
# named unity groups of about the same compile time (33 to 41 s of CPU
# each, measured; bench/RESULTS.md). A file belongs to the group that
# lists it, whatever is added elsewhere; a new file joins the group with
# the least time. Their order does not matter: listed heaviest first or
# last, a fresh build took the same time (bench/RESULTS.md), since the
# program's objects start only once the libraries it links are built.
set(chutedyn_tests_group1
  control_case_test.cpp
  control_test.cpp
  dis_entity_state_test.cpp
  dispersion_test.cpp
  fused_test.cpp
  lane_flight_test.cpp
  lanes_test.cpp
  numerics_test.cpp
  parameters_test.cpp
  plane_symmetry_test.cpp
  progress_test.cpp
  run_specialised_test.cpp
  version_test.cpp
  wgs84_test.cpp
  wind_cases_test.cpp)
set(chutedyn_tests_group2
  aero_test.cpp
  c_api_controls_test.cpp
  c_api_null_arguments_test.cpp
  cli_hostile_input_test.cpp
  cli_usage_test.cpp
  control_modes_test.cpp
  eigen_small_test.cpp
  faults_test.cpp
  forces_test.cpp
  free_fall_test.cpp
  integrator_test.cpp
  quaternion_test.cpp
  reference_cases_test.cpp
  trainer_frame_test.cpp
  trig_test.cpp)
set(chutedyn_tests_group3
  actuator_port_test.cpp
  c_api_storage_test.cpp
  case_file_test.cpp
  conservation_test.cpp
  failed_step_test.cpp
  golden_test.cpp
  guidance_test.cpp
  kirchhoff_test.cpp
  mass_matrix_test.cpp
  nmea_test.cpp
  pitch_damping_test.cpp
  predictor_test.cpp
  random_test.cpp
  snapshot_test.cpp
  summary_test.cpp)
set(chutedyn_tests_group4
  aero_grid_test.cpp
  animate_test.cpp
  atmosphere_test.cpp
  csv_diff_test.cpp
  dryden_test.cpp
  lamb_test.cpp
  map_output_test.cpp
  parameter_fields_test.cpp
  sensor_wind_test.cpp
  shard_test.cpp
  sounding_test.cpp
  stability_test.cpp
  stages_test.cpp
  state_limits_test.cpp
  wind_models_test.cpp)
set(chutedyn_tests_sources)
foreach(group 1 2 3 4)
  set_source_files_properties(${chutedyn_tests_group${group}}
    PROPERTIES UNITY_GROUP tests_group${group})
  list(APPEND chutedyn_tests_sources ${chutedyn_tests_group${group}})
endforeach()
add_executable(chutedyn_tests ${chutedyn_tests_sources})
target_link_libraries(chutedyn_tests PRIVATE
  chutedyn_case chutedyn_port_host chutedyn_realtime chutedyn::c nlohmann_json::nlohmann_json
  GTest::gtest_main chutedyn_warnings chutedyn_test_program)
set_target_properties(chutedyn_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
# The headers every test file reads, parsed once per target.
set(test_pch <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Core> <chutedyn/chutedyn.hpp>
    <cmath> <string> <vector>)
target_precompile_headers(chutedyn_tests PRIVATE ${test_pch})
target_compile_definitions(chutedyn_tests PRIVATE
  CHUTEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CHUTEDYN_CLI="$<TARGET_FILE:chutedyn_cli>"
  CHUTEDYN_SENSOR_EXAMPLE="$<TARGET_FILE:sensor_in_the_loop>"
  CHUTEDYN_TEST_SCRATCH="${scratch}"
  CHUTEDYN_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(chutedyn_tests chutedyn_cli sensor_in_the_loop)
# 600 s: the Monte Carlo tests take 240 s under ASan with the fake stacks CI
# uses to find a view that outlived its table (.ci/run), 4 s in a plain build.
gtest_discover_tests(chutedyn_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# chutedyn identify (Ceres Solver: where libceres-dev is found).
if(TARGET chutedyn_identify)
  add_executable(chutedyn_identify_tests identify_test.cpp)
  target_link_libraries(chutedyn_identify_tests PRIVATE chutedyn_identify nlohmann_json::nlohmann_json
                        GTest::gtest_main chutedyn_warnings chutedyn_test_program)
  target_compile_definitions(chutedyn_identify_tests PRIVATE
    CHUTEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CHUTEDYN_CLI="$<TARGET_FILE:chutedyn_cli>"
    CHUTEDYN_TEST_SCRATCH="${scratch}")
  add_dependencies(chutedyn_identify_tests chutedyn_cli)
  gtest_discover_tests(chutedyn_identify_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()

# Allocation counting replaces malloc and operator new for the whole process,
# which the sanitizers' runtimes also do: only without sanitizers.
if(NOT CHUTEDYN_SANITIZE)
  add_executable(chutedyn_alloc_tests no_allocation_test.cpp)
  target_link_libraries(chutedyn_alloc_tests PRIVATE chutedyn_case chutedyn_port chutedyn::c
                        GTest::gtest_main chutedyn_warnings chutedyn_test_program)
  target_compile_definitions(chutedyn_alloc_tests PRIVATE
    CHUTEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(chutedyn_alloc_tests DISCOVERY_TIMEOUT 60)
endif()

# The core under flight-software flags; its object is also checked with nm.
# The port layer's C source is part of it.
add_library(chutedyn_restricted_core OBJECT restricted/restricted_core.cpp
            ${PROJECT_SOURCE_DIR}/port/src/nmea_mwv.c)
target_include_directories(chutedyn_restricted_core PRIVATE ${PROJECT_SOURCE_DIR}/port/include)
target_link_libraries(chutedyn_restricted_core PRIVATE chutedyn::chutedyn chutedyn_warnings
                      chutedyn_test_build)
target_compile_options(chutedyn_restricted_core PRIVATE
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti> -UNDEBUG)
target_compile_definitions(chutedyn_restricted_core PRIVATE EIGEN_NO_MALLOC)
add_executable(chutedyn_restricted_check restricted/restricted_main.cpp
               $<TARGET_OBJECTS:chutedyn_restricted_core>)
target_link_libraries(chutedyn_restricted_check PRIVATE chutedyn_warnings m)
add_test(NAME RestrictedBuild.NoExceptionsNoRttiNoEigenMallocRuns
         COMMAND chutedyn_restricted_check)
add_test(NAME RestrictedBuild.ObjectHasNoHeapOrExceptionSymbols
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
                 "-DOBJECTS=$<TARGET_OBJECTS:chutedyn_restricted_core>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_object_symbols.cmake)

# One translation unit per public header, including only that header
# (twice, for the include guard): every header stands on its own.
file(GLOB_RECURSE public_headers RELATIVE ${PROJECT_SOURCE_DIR}/lib/include
     ${PROJECT_SOURCE_DIR}/lib/include/chutedyn/*.hpp ${PROJECT_SOURCE_DIR}/lib/include/chutedyn/*.h)
file(GLOB_RECURSE port_headers RELATIVE ${PROJECT_SOURCE_DIR}/port/include
     ${PROJECT_SOURCE_DIR}/port/include/chutedyn/*.h ${PROJECT_SOURCE_DIR}/port/include/chutedyn/*.hpp)

# Whether a header includes <Eigen/Core>, itself or through the project's
# headers it includes (a scan of their #include lines; each header once,
# remembered in a global property, so include cycles end).
function(chutedyn_reaches_eigen header out)
  get_property(known GLOBAL PROPERTY chutedyn_reaches_eigen_${header} SET)
  if(known)
    get_property(reaches GLOBAL PROPERTY chutedyn_reaches_eigen_${header})
    set(${out} ${reaches} PARENT_SCOPE)
    return()
  endif()
  set_property(GLOBAL PROPERTY chutedyn_reaches_eigen_${header} OFF)
  set(path "")
  foreach(root ${PROJECT_SOURCE_DIR}/lib/include ${PROJECT_SOURCE_DIR}/port/include)
    if(EXISTS ${root}/${header})
      set(path ${root}/${header})
    endif()
  endforeach()
  set(reaches OFF)
  if(path)
    file(STRINGS ${path} includes REGEX "^#include [<\"](Eigen/|chutedyn/)")
    foreach(line IN LISTS includes)
      if(line MATCHES "^#include <Eigen/")
        set(reaches ON)
      elseif(line MATCHES "^#include [<\"](chutedyn/[^>\"]+)[>\"]")
        chutedyn_reaches_eigen(${CMAKE_MATCH_1} inner)
        if(inner)
          set(reaches ON)
        endif()
      endif()
    endforeach()
  endif()
  set_property(GLOBAL PROPERTY chutedyn_reaches_eigen_${header} ${reaches})
  set(${out} ${reaches} PARENT_SCOPE)
endfunction()

# Two groups. A C++ header that includes <Eigen/Core> (directly or through
# the project's headers) sees, alone, what <Eigen/Core> brings with it
# whatever comes first: its translation units start from a precompiled
# <Eigen/Core>, which is most of their compile time, and they prove the
# same (the project's headers include before they declare). Every other
# header, and every C translation unit, is compiled without it, so no
# missing standard include is hidden by Eigen's.
set(header_sources "")
set(header_sources_eigen "")
foreach(header IN LISTS public_headers port_headers)
  string(MAKE_C_IDENTIFIER ${header} id)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cpp)
  file(CONFIGURE OUTPUT ${src} CONTENT
       "#include \"${header}\"\n#include \"${header}\"\nint ${id}_compiles = 0;\n")
  chutedyn_reaches_eigen(${header} reaches)
  if(reaches)
    list(APPEND header_sources_eigen ${src})
  else()
    list(APPEND header_sources ${src})
  endif()
  # The C headers must also compile as C.
  if(header MATCHES "\\.h$")
    set(csrc ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}_c.c)
    file(CONFIGURE OUTPUT ${csrc} CONTENT
         "#include \"${header}\"\n#include \"${header}\"\nint ${id}_c_compiles = 0;\n")
    list(APPEND header_sources ${csrc})
  endif()
endforeach()
add_library(chutedyn_header_check OBJECT ${header_sources})
add_library(chutedyn_header_check_eigen OBJECT ${header_sources_eigen})
foreach(check chutedyn_header_check chutedyn_header_check_eigen)
  target_link_libraries(${check} PRIVATE chutedyn::chutedyn chutedyn_warnings chutedyn_test_build)
  target_include_directories(${check} PRIVATE ${PROJECT_SOURCE_DIR}/port/include)
endforeach()
target_precompile_headers(chutedyn_header_check_eigen PRIVATE <Eigen/Core>)
add_dependencies(chutedyn_header_check chutedyn_header_check_eigen)
# Built by the test below, so a header that does not stand alone fails a test.
add_test(NAME Headers.EachPublicHeaderCompilesAlone
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target chutedyn_header_check)

add_test(NAME Readme.MinimalExampleIsTheBuiltExample
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DSOURCE=${PROJECT_SOURCE_DIR}/examples/minimal/minimal_drop.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_readme_example.cmake)
add_test(NAME Readme.MinimalExampleRuns COMMAND minimal_drop)
set_tests_properties(Readme.MinimalExampleRuns PROPERTIES
  PASS_REGULAR_EXPRESSION "t = 40 s: [0-9.]+ m below the start")

add_test(NAME ExamplesReadme.CExampleIsTheBuiltExample
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/examples/README.md
                 -DSOURCE=${PROJECT_SOURCE_DIR}/examples/c_api/c_drop.c -DMARKER=c-example -DFENCE=c
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_readme_example.cmake)
add_test(NAME ExamplesReadme.CExampleRuns COMMAND c_drop)
set_tests_properties(ExamplesReadme.CExampleRuns PROPERTIES
  PASS_REGULAR_EXPRESSION "^ok: x1 1[0-9][0-9]\\.[0-9] m, z1 3[0-9][0-9]\\.[0-9] m")

add_test(NAME Install.FindPackageFromAnInstallPrefix
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/install_consumer.cmake)
set_tests_properties(Install.FindPackageFromAnInstallPrefix PROPERTIES TIMEOUT 300)

# Guidance in the loop on the host (examples/guidance/CMakeLists.txt says
# what the targets check): the guided drop lands within 5 m of the target,
# the unguided one beyond 50 m, and the program's CSV is the CLI's run of
# the same case and scalar exactly.
add_test(NAME Guidance.HostProgramLandsNearTheTargetAsTheCliDoes
         COMMAND ${CMAKE_COMMAND} -DEMULATOR= -DPROGRAM=$<TARGET_FILE:guided_drop>
                 -DHOST_CLI=$<TARGET_FILE:chutedyn_cli>
                 -DCASE=${PROJECT_SOURCE_DIR}/examples/cases/aeroconical-guided.json
                 -DSCALAR=${CHUTEDYN_SCALAR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/guided
                 -DMAX_MISS_M=5 -DMIN_UNGUIDED_MISS_M=50
                 "-DTOLERANCES=--position-m;0;--velocity-m-s;0;--rate-deg-s;0;--angle-deg;0;--control;0"
                 -P ${PROJECT_SOURCE_DIR}/examples/guidance/check_guided_drop.cmake)

# The port layer from real C: compiled as C99, not C++.
add_executable(chutedyn_port_c_test c/port_c_test.c)
target_link_libraries(chutedyn_port_c_test PRIVATE chutedyn_port chutedyn_warnings)
set_target_properties(chutedyn_port_c_test PROPERTIES LINKER_LANGUAGE C)
add_test(NAME PortC.HookAndNmeaParserFromC COMMAND chutedyn_port_c_test)
set_tests_properties(PortC.HookAndNmeaParserFromC PROPERTIES
  PASS_REGULAR_EXPRESSION "^25 checks, 0 failed")

# The C API from real C, with the header's scalar matching the library's
# (every call and error path), and with the other scalar (refused).
add_executable(chutedyn_c_api_test c/c_api_test.c)
target_link_libraries(chutedyn_c_api_test PRIVATE chutedyn::c chutedyn_warnings)
set_target_properties(chutedyn_c_api_test PROPERTIES LINKER_LANGUAGE ${CHUTEDYN_C_LINKER_LANGUAGE})
add_test(NAME CApi.EveryCallAndErrorPathFromC COMMAND chutedyn_c_api_test)
set_tests_properties(CApi.EveryCallAndErrorPathFromC PROPERTIES
  PASS_REGULAR_EXPRESSION "^[0-9]+ checks, 0 failed")
# The actuator port from real C: flight software's hook, the adapter's
# checks and faults, through the C API's steerable simulator.
add_executable(chutedyn_actuator_port_c_test c/actuator_port_c_test.c)
target_link_libraries(chutedyn_actuator_port_c_test PRIVATE chutedyn::c chutedyn_port chutedyn_warnings)
set_target_properties(chutedyn_actuator_port_c_test PROPERTIES LINKER_LANGUAGE ${CHUTEDYN_C_LINKER_LANGUAGE})
add_test(NAME ActuatorPortC.ChecksFaultsAndFallbackFromC COMMAND chutedyn_actuator_port_c_test)
set_tests_properties(ActuatorPortC.ChecksFaultsAndFallbackFromC PROPERTIES
  PASS_REGULAR_EXPRESSION "^[0-9]+ checks, 0 failed")
add_executable(chutedyn_c_api_mismatch_test c/c_api_mismatch_test.c)
target_link_libraries(chutedyn_c_api_mismatch_test PRIVATE chutedyn::c chutedyn_warnings)
set_target_properties(chutedyn_c_api_mismatch_test PROPERTIES LINKER_LANGUAGE ${CHUTEDYN_C_LINKER_LANGUAGE})
add_test(NAME CApi.HeaderOfTheOtherScalarIsRefused COMMAND chutedyn_c_api_mismatch_test)
set_tests_properties(CApi.HeaderOfTheOtherScalarIsRefused PROPERTIES
  PASS_REGULAR_EXPRESSION "^[0-9]+ checks, 0 failed")
add_test(NAME CApi.ObjectHasNoHeapOrExceptionSymbols
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
                 "-DOBJECTS=$<TARGET_FILE:chutedyn_c>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_object_symbols.cmake)

# The Python module (lib/python, lib/docs/python.md) through pytest: its
# columns against the CLI's CSV, physics through it, snapshots, errors, the
# GIL; its installation; the example script. Registered where the module is
# built and the interpreter has numpy and pytest (python3-numpy,
# python3-pytest; matplotlib for the example).
if(CHUTEDYN_PYTHON_BUILT)
  execute_process(COMMAND ${CHUTEDYN_PYTHON_EXECUTABLE} -c "import numpy, pytest"
                  RESULT_VARIABLE chutedyn_no_pytest OUTPUT_QUIET ERROR_QUIET)
  execute_process(COMMAND ${CHUTEDYN_PYTHON_EXECUTABLE} -c "import matplotlib"
                  RESULT_VARIABLE chutedyn_no_matplotlib OUTPUT_QUIET ERROR_QUIET)
  set(python_env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
      CHUTEDYN_CLI=$<TARGET_FILE:chutedyn_cli> CHUTEDYN_CASES=${PROJECT_SOURCE_DIR}/examples/cases)
  if(chutedyn_no_pytest EQUAL 0)
    foreach(part Run Case Simulator Analyses)
      string(TOLOWER ${part} file)
      add_test(NAME Python.${part}
               COMMAND ${CHUTEDYN_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                       ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${file}.py)
      # A coverage build (Debug, gcov) flies a few hundred times slower: 900 s.
      set_tests_properties(Python.${part} PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 900
                           PASS_REGULAR_EXPRESSION " passed" FAIL_REGULAR_EXPRESSION "failed|error")
    endforeach()
  else()
    message(STATUS "chutedyn: no numpy or pytest for ${CHUTEDYN_PYTHON_EXECUTABLE}: the Python "
                   "tests are not registered (apt-get install python3-numpy python3-pytest)")
  endif()
  add_test(NAME Python.InstallsIntoSitePackages
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/python_install.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/scratch/Python.Install ${CHUTEDYN_PYTHON_INSTALL_DIR}
                   ${CHUTEDYN_PYTHON_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical-still-air.json)
  set_tests_properties(Python.InstallsIntoSitePackages PROPERTIES
    PASS_REGULAR_EXPRESSION "\nPASS" FAIL_REGULAR_EXPRESSION "FAIL:" TIMEOUT 120)
  if(chutedyn_no_matplotlib EQUAL 0)
    add_test(NAME Python.ExampleDrawsTheDropStudy
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/python_example.sh
                     ${CHUTEDYN_PYTHON_EXECUTABLE} ${PROJECT_BINARY_DIR}/python
                     ${PROJECT_SOURCE_DIR}/examples/python/drop_study.py
                     ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical-sounding.json
                     ${CMAKE_CURRENT_BINARY_DIR}/scratch/Python.Example)
    set_tests_properties(Python.ExampleDrawsTheDropStudy PROPERTIES
      PASS_REGULAR_EXPRESSION "\nPASS" FAIL_REGULAR_EXPRESSION "FAIL:" TIMEOUT 900)
  endif()
endif()

# The cluster scripts (examples/cluster) with Slurm's array environment set
# by hand: the tasks and the merge against the unsharded campaign.
add_test(NAME Cluster.ArrayScriptsMergeToTheUnshardedCampaign
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/cluster_scripts.sh $<TARGET_FILE:chutedyn_cli>
                 ${PROJECT_SOURCE_DIR}/examples/cluster
                 ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical-shear.json
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/Cluster.ArrayScripts)
set_tests_properties(Cluster.ArrayScriptsMergeToTheUnshardedCampaign PROPERTIES
  PASS_REGULAR_EXPRESSION "\nPASS" FAIL_REGULAR_EXPRESSION "FAIL:" TIMEOUT 300)

# A campaign on a one-node Slurm started and stopped by a ctest fixture
# (tests/cmake/slurm_fixture.sh, ../shared/design/SLURM-LOCAL.md): a 4-task
# array and the merge after it against the unsharded campaign. Needs
# Debian's slurm-wlm and munge (the README's test command installs them) and
# root (the local Slurm's SlurmUser).
find_program(CHUTEDYN_SBATCH sbatch)
execute_process(COMMAND id -u OUTPUT_VARIABLE chutedyn_uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(CHUTEDYN_SBATCH AND chutedyn_uid STREQUAL "0")
  set(slurm_dir ${CMAKE_CURRENT_BINARY_DIR}/slurm)
  set(slurm_fixture ${CMAKE_CURRENT_SOURCE_DIR}/cmake/slurm_fixture.sh)
  add_test(NAME Slurm.StartOneNode COMMAND ${slurm_fixture} start ${slurm_dir})
  add_test(NAME Slurm.StopOneNode COMMAND ${slurm_fixture} stop ${slurm_dir})
  add_test(NAME Slurm.ArrayOfFourShardsAndTheMergeAreTheUnshardedCampaign
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/slurm_campaign.sh $<TARGET_FILE:chutedyn_cli>
                   ${PROJECT_SOURCE_DIR}/examples/cluster
                   ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical-shear.json ${slurm_dir}
                   ${CMAKE_CURRENT_BINARY_DIR}/scratch/Slurm.Campaign)
  set_tests_properties(Slurm.StartOneNode PROPERTIES FIXTURES_SETUP slurm TIMEOUT 120)
  set_tests_properties(Slurm.StopOneNode PROPERTIES FIXTURES_CLEANUP slurm TIMEOUT 60)
  set_tests_properties(Slurm.ArrayOfFourShardsAndTheMergeAreTheUnshardedCampaign PROPERTIES
    FIXTURES_REQUIRED slurm TIMEOUT 300)
  set_tests_properties(Slurm.StartOneNode Slurm.StopOneNode
                       Slurm.ArrayOfFourShardsAndTheMergeAreTheUnshardedCampaign PROPERTIES
    PASS_REGULAR_EXPRESSION "\nPASS" FAIL_REGULAR_EXPRESSION "FAIL:" RESOURCE_LOCK slurm)
else()
  message(STATUS "chutedyn: no sbatch or not root: the Slurm campaign test is not built "
                 "(apt-get install slurm-wlm munge, as root)")
endif()

# The real-time examples: 100 Hz and 1 kHz loops (against the CLI's run),
# a clean stop on SIGINT, the trainer datagrams over loopback.
set(realtime_script ${CMAKE_CURRENT_SOURCE_DIR}/cmake/realtime_examples.sh)
add_test(NAME Realtime.FixedRateLoopAt100HzAnd1kHz
         COMMAND ${realtime_script} loop $<TARGET_FILE:realtime_drop> $<TARGET_FILE:chutedyn_cli>
                 ${PROJECT_SOURCE_DIR}/examples/cases/flat-circular-still-air.json)
add_test(NAME Realtime.StopsCleanlyOnSigint
         COMMAND ${realtime_script} sigint $<TARGET_FILE:realtime_drop>)
add_test(NAME Realtime.TrainerDatagramsOverLoopback
         COMMAND ${realtime_script} loopback $<TARGET_FILE:realtime_drop>
                 $<TARGET_FILE:trainer_receiver> 49517)
add_test(NAME Realtime.ControlTrainerTurnsTheCanopyThroughTheDatagrams
         COMMAND ${realtime_script} steer $<TARGET_FILE:realtime_drop>
                 $<TARGET_FILE:trainer_receiver> $<TARGET_FILE:trainer_stick>
                 $<TARGET_FILE:chutedyn_cli>
                 ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical-steerable.json 49520)
set_tests_properties(Realtime.FixedRateLoopAt100HzAnd1kHz Realtime.StopsCleanlyOnSigint
                     Realtime.TrainerDatagramsOverLoopback
                     Realtime.ControlTrainerTurnsTheCanopyThroughTheDatagrams PROPERTIES
  PASS_REGULAR_EXPRESSION "\nPASS" FAIL_REGULAR_EXPRESSION "FAIL:" TIMEOUT 60)
# The ones that keep a real-time rate or count datagrams run alone; a clean
# stop on SIGINT asserts no timing.
set_tests_properties(Realtime.FixedRateLoopAt100HzAnd1kHz Realtime.TrainerDatagramsOverLoopback
                     Realtime.ControlTrainerTurnsTheCanopyThroughTheDatagrams PROPERTIES
  RUN_SERIAL TRUE)

# The drop on a DIS network, decoded by a DIS implementation that is not
# ours: npm's open-dis (pinned), installed into the build tree by the
# fixture Npm.InstallOpenDis (the npm registry, as the brief allows for
# tests), then realtime_drop --dis and a Node receiver over loopback.
find_program(CHUTEDYN_NPM npm)
find_program(CHUTEDYN_NODE node)
if(CHUTEDYN_NPM AND CHUTEDYN_NODE)
  set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
  add_test(NAME Npm.InstallOpenDis
           COMMAND ${CHUTEDYN_NPM} install --no-audit --no-fund --prefix ${npm_dir} open-dis@1.3.6)
  set_tests_properties(Npm.InstallOpenDis PROPERTIES FIXTURES_SETUP open_dis TIMEOUT 300
                       RESOURCE_LOCK npm)
  add_test(NAME Dis.OpenDisDecodesTheDropsEntityStatePdus
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/dis_open_dis.sh $<TARGET_FILE:realtime_drop>
                   ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical-sounding.json ${npm_dir} 49530
                   ${CMAKE_CURRENT_SOURCE_DIR}/dis/receive_entity_state.js)
  set_tests_properties(Dis.OpenDisDecodesTheDropsEntityStatePdus PROPERTIES
    FIXTURES_REQUIRED open_dis PASS_REGULAR_EXPRESSION "\nPASS" FAIL_REGULAR_EXPRESSION "FAIL:"
    TIMEOUT 60 RUN_SERIAL TRUE)
else()
  message(STATUS "chutedyn: no npm or node: the DIS test against open-dis is not built "
                 "(apt-get install npm)")
endif()

# The browser trainer (examples/web) and chutedyn animate's SVG in Debian's
# Chromium, driven by npm's puppeteer-core (pinned; for Node 18 and later),
# installed into the build tree by the fixture Npm.InstallPuppeteerCore.
# The test serves the files itself and stops its server and the browser.
find_program(CHUTEDYN_CHROMIUM chromium)
if(CHUTEDYN_NPM AND CHUTEDYN_NODE AND CHUTEDYN_CHROMIUM AND TARGET web_trainer)
  set(browser_npm ${CMAKE_CURRENT_BINARY_DIR}/npm-browser)
  set(browser_out ${CMAKE_CURRENT_BINARY_DIR}/browser)
  add_test(NAME Npm.InstallPuppeteerCore
           COMMAND ${CHUTEDYN_NPM} install --no-audit --no-fund --prefix ${browser_npm}
                   puppeteer-core@24.43.1)
  set_tests_properties(Npm.InstallPuppeteerCore PROPERTIES FIXTURES_SETUP puppeteer TIMEOUT 300
                       RESOURCE_LOCK npm)
  add_test(NAME Browser.TrainerFliesInRealTimeAndTurns
           COMMAND ${CHUTEDYN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/browser_test.js
                   ${browser_npm} ${CHUTEDYN_CHROMIUM} ${browser_out} trainer ${CHUTEDYN_WEB_DIR})
  add_test(NAME Browser.AnimateSvgRendersAndPlays
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/browser_svg.sh $<TARGET_FILE:chutedyn_cli>
                   ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical-steerable.json ${browser_out}
                   ${CHUTEDYN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/browser_test.js
                   ${browser_npm} ${CHUTEDYN_CHROMIUM})
  set_tests_properties(Browser.TrainerFliesInRealTimeAndTurns Browser.AnimateSvgRendersAndPlays
    PROPERTIES FIXTURES_REQUIRED puppeteer PASS_REGULAR_EXPRESSION "\nPASS"
    FAIL_REGULAR_EXPRESSION "FAIL:" TIMEOUT 180)
  # The trainer keeps real time and runs alone; the SVG's test asserts no
  # rate and only keeps clear of the other browser.
  set_tests_properties(Browser.TrainerFliesInRealTimeAndTurns PROPERTIES RUN_SERIAL TRUE)
  set_tests_properties(Browser.AnimateSvgRendersAndPlays PROPERTIES RESOURCE_LOCK browser)
else()
  message(STATUS "chutedyn: no browser tests (they need npm, node, chromium and em++: "
                 "apt-get install npm chromium emscripten)")
endif()

# The FMU (examples/fmu, lib/docs/integration.md): unpacked from
# chutedyn.fmu, its modelDescription.xml checked by xmllint, its exports
# listed, and driven by an importer in C (dlopen) against the CLI's CSV of
# the same case with the case's command schedule as inputs.
if(TARGET chutedyn_fmu)
  add_executable(fmu_importer fmu/fmu_importer.c)
  target_include_directories(fmu_importer PRIVATE ${PROJECT_SOURCE_DIR}/examples/fmu)
  target_link_libraries(fmu_importer PRIVATE ${CMAKE_DL_LIBS} m)
  target_compile_options(fmu_importer PRIVATE -Wall -Wextra $<$<BOOL:${CHUTEDYN_WERROR}>:-Werror>)
  # malloc is counted where no sanitizer replaces it.
  if(NOT CHUTEDYN_SANITIZE)
    target_compile_definitions(fmu_importer PRIVATE CHUTEDYN_FMU_COUNT_ALLOCATIONS=1)
  endif()
  # Linked as C++: the FMU it loads needs the C++ runtime (and, under
  # sanitizers, their C++ parts).
  set_target_properties(fmu_importer PROPERTIES ENABLE_EXPORTS ON LINKER_LANGUAGE CXX)
  add_dependencies(fmu_importer chutedyn_fmu_package)
  add_test(NAME Fmu.ImporterFliesRewindsAndRefusesMisuse
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/fmu_check.sh ${CHUTEDYN_FMU_FILE}
                   $<TARGET_FILE:fmu_importer> $<TARGET_FILE:chutedyn_cli>
                   ${PROJECT_SOURCE_DIR}/examples/cases/aeroconical-steerable.json
                   ${CMAKE_CURRENT_BINARY_DIR}/fmu-check ${CMAKE_COMMAND} ${CHUTEDYN_SCALAR})
  set_tests_properties(Fmu.ImporterFliesRewindsAndRefusesMisuse PROPERTIES
    PASS_REGULAR_EXPRESSION "\nPASS" FAIL_REGULAR_EXPRESSION "FAIL:" TIMEOUT 120)
endif()

# The physics tests with fused multiply-add (fused.hpp), as the Cortex-M
# targets compute: on this host std::fma, correctly rounded like the
# targets' instruction (and the target suite below, fused, for the same).
add_executable(chutedyn_fused_tests
  conservation_test.cpp
  forces_test.cpp
  free_fall_test.cpp
  fused_test.cpp
  integrator_test.cpp
  lanes_test.cpp
  trig_test.cpp)
target_link_libraries(chutedyn_fused_tests PRIVATE chutedyn_case GTest::gtest_main
                      chutedyn_warnings chutedyn_test_program)
# One unity unit whatever the number of files (batch size 0).
set_target_properties(chutedyn_fused_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_precompile_headers(chutedyn_fused_tests PRIVATE ${test_pch})
target_compile_definitions(chutedyn_fused_tests PRIVATE CHUTEDYN_FUSED_MULTIPLY_ADD=1
  CHUTEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(chutedyn_fused_tests TEST_PREFIX Fused. DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300)

# The target suite (tests/target) also runs on the host, with the build's
# default scalar, so a failure there is seen before the emulator. -O2, as the
# firmware is built.
add_executable(chutedyn_target_tests_host target/target_tests.cpp)
target_link_libraries(chutedyn_target_tests_host PRIVATE chutedyn::chutedyn chutedyn_port
                      chutedyn_warnings chutedyn_test_build)
add_test(NAME TargetSuite.OnTheHost COMMAND chutedyn_target_tests_host)
set_tests_properties(TargetSuite.OnTheHost PROPERTIES
  PASS_REGULAR_EXPRESSION "\n14 tests run, 0 failed" FAIL_REGULAR_EXPRESSION "FAIL")
add_executable(chutedyn_target_tests_host_fused target/target_tests.cpp)
target_link_libraries(chutedyn_target_tests_host_fused PRIVATE chutedyn::chutedyn chutedyn_port
                      chutedyn_warnings chutedyn_test_build)
target_compile_definitions(chutedyn_target_tests_host_fused PRIVATE CHUTEDYN_FUSED_MULTIPLY_ADD=1)
add_test(NAME TargetSuite.OnTheHostFused COMMAND chutedyn_target_tests_host_fused)
set_tests_properties(TargetSuite.OnTheHostFused PROPERTIES
  PASS_REGULAR_EXPRESSION "\n14 tests run, 0 failed" FAIL_REGULAR_EXPRESSION "FAIL")

add_test(NAME SingleHeader.IsCurrent
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/single_header
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_single_header.cmake)

# Build order, for a parallel build's wall time: nearly every program waits
# for the tools' library (chutedyn_case), so the programs nothing depends on
# that take long to compile (the header check, the restricted core, the
# host copies of the target suite) wait for it instead of delaying it.
add_dependencies(chutedyn_header_check_eigen chutedyn_case)
add_dependencies(chutedyn_restricted_core chutedyn_case)
add_dependencies(chutedyn_target_tests_host chutedyn_case)
add_dependencies(chutedyn_target_tests_host_fused chutedyn_case)
