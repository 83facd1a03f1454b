# The Python module (lib/docs/python.md): _chutedyn, a pybind11 extension
# over the host tools' case reader and runners, and chutedyn.py beside it,
# both in ${PROJECT_BINARY_DIR}/python (a folder PYTHONPATH can name) and
# installed into the interpreter's site-packages (component "python").
#
# The interpreter is Debian's /usr/bin/python3 where it exists (its numpy
# and pytest are Debian's packages), else the first python3 found; set
# CHUTEDYN_PYTHON_EXECUTABLE to choose another.
if(EXISTS /usr/bin/python3)
  set(_chutedyn_python_default /usr/bin/python3)
else()
  find_program(_chutedyn_python_default NAMES python3)
endif()
set(CHUTEDYN_PYTHON_EXECUTABLE "${_chutedyn_python_default}" CACHE FILEPATH
    "The Python interpreter the module is built for")

set(Python_EXECUTABLE "${CHUTEDYN_PYTHON_EXECUTABLE}")
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  if(CHUTEDYN_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "CHUTEDYN_PYTHON=ON needs pybind11-dev and python3-dev "
                        "(for ${CHUTEDYN_PYTHON_EXECUTABLE})")
  endif()
  message(STATUS "chutedyn: no Python module (apt-get install pybind11-dev python3-dev python3-numpy)")
  set(CHUTEDYN_PYTHON_BUILT OFF PARENT_SCOPE)
  return()
endif()

find_package(nlohmann_json 3 REQUIRED)
# The host tools' libraries go into a shared object.
set_target_properties(chutedyn_case chutedyn_port_host PROPERTIES POSITION_INDEPENDENT_CODE ON)
pybind11_add_module(_chutedyn MODULE
  src/module.cpp src/case_object.cpp src/run_binding.cpp src/simulator_object.cpp src/analyses.cpp)
target_link_libraries(_chutedyn PRIVATE chutedyn_case nlohmann_json::nlohmann_json chutedyn_warnings)
set_target_properties(_chutedyn PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  # One translation unit: the sources share pybind11's parsing and the
  # simulators' instantiations, which dominate their compile time.
  UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
# A build with gcov's counters (CI's coverage build sets them in the flags
# of every compile and of executables only): the module links libgcov too,
# or the interpreter could not load it.
if(CMAKE_CXX_FLAGS MATCHES "--coverage")
  target_link_options(_chutedyn PRIVATE --coverage)
endif()
add_custom_command(TARGET _chutedyn POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/chutedyn.py
          ${PROJECT_BINARY_DIR}/python/chutedyn.py
  VERBATIM)
add_custom_target(chutedyn_python DEPENDS _chutedyn)

# site-packages of the interpreter, relative to the install prefix where it
# lies under it (Debian: lib/python3.X/dist-packages under /usr/local), so
# that --prefix moves it.
execute_process(
  COMMAND "${Python_EXECUTABLE}" -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE _chutedyn_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${_chutedyn_platlib}" NORMALIZE _chutedyn_under_prefix)
if(_chutedyn_under_prefix)
  cmake_path(RELATIVE_PATH _chutedyn_platlib BASE_DIRECTORY "${CMAKE_INSTALL_PREFIX}")
else()
  set(_chutedyn_platlib
      "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages")
endif()
set(CHUTEDYN_PYTHON_INSTALL_DIR "${_chutedyn_platlib}" CACHE STRING
    "Where the module is installed (relative: under CMAKE_INSTALL_PREFIX)")
install(TARGETS _chutedyn LIBRARY DESTINATION ${CHUTEDYN_PYTHON_INSTALL_DIR} COMPONENT python)
install(FILES chutedyn.py DESTINATION ${CHUTEDYN_PYTHON_INSTALL_DIR} COMPONENT python)

set(CHUTEDYN_PYTHON_BUILT ON PARENT_SCOPE)
