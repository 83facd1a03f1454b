# Turns a drop case (JSON) and its aerodynamic table (CSV) into a C++ header
# of constants, so the firmware flies exactly the case file's numbers
# without retyping them. Run at build time:
#   cmake -DCASE=case.json -DOUTPUT=drop_case.hpp -P generate_case_header.cmake
# Only what a firmware needs: still air (the firmware has no wind sensor
# attached here), the canopy, payload, initial state and integration keys.
if(NOT CASE OR NOT OUTPUT)
  message(FATAL_ERROR "usage: cmake -DCASE=... -DOUTPUT=... -P generate_case_header.cmake")
endif()
file(READ "${CASE}" json)
get_filename_component(case_dir "${CASE}" DIRECTORY)
get_filename_component(case_file "${CASE}" NAME)

# The value of a key path, or a default when the key is absent.
function(case_value out default)
  string(JSON value ERROR_VARIABLE err GET "${json}" ${ARGN})
  if(err)
    if("${default}" STREQUAL "REQUIRED")
      string(JOIN "." key ${ARGN})
      message(FATAL_ERROR "${case_file}: ${key}: missing")
    endif()
    set(value "${default}")
  endif()
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

case_value(wind_type REQUIRED wind type)
if(NOT wind_type STREQUAL "still")
  message(FATAL_ERROR "${case_file}: the firmware example flies still-air cases only (wind.type is ${wind_type})")
endif()

set(lines "")
macro(emit name)
  case_value(v ${ARGN})
  string(APPEND lines "inline constexpr double ${name} = ${v};\n")
endmacro()
emit(rho 1.225 environment rho)
emit(g 9.80665 environment g)
emit(nominal_diameter REQUIRED canopy nominal_diameter)
emit(inflated_diameter REQUIRED canopy inflated_diameter)
emit(apex_to_centroid REQUIRED canopy apex_to_centroid)
emit(ellipsoid_axis_ratio 0.5 canopy ellipsoid_axis_ratio)
emit(canopy_mass REQUIRED canopy mass)
emit(canopy_inertia_equatorial REQUIRED canopy inertia_equatorial)
emit(canopy_inertia_axial REQUIRED canopy inertia_axial)
emit(payload_mass REQUIRED payload mass)
emit(payload_distance REQUIRED payload distance)
emit(payload_drag_coefficient REQUIRED payload drag_coefficient)
emit(payload_reference_area REQUIRED payload reference_area)
emit(payload_inertia_equatorial REQUIRED payload inertia_equatorial)
emit(payload_inertia_axial REQUIRED payload inertia_axial)
foreach(k u v w x1 y1 z1)
  emit(initial_${k} 0 initial ${k})
endforeach()
foreach(k p_deg_s q_deg_s r_deg_s theta_deg phi_deg psi_deg)
  emit(initial_${k} 0 initial ${k})
endforeach()
emit(step_s REQUIRED integration step)
emit(duration_s REQUIRED integration duration)
emit(output_interval_s REQUIRED integration output_interval)
case_value(name REQUIRED name)

case_value(table_file REQUIRED canopy aero_table)
file(STRINGS "${case_dir}/${table_file}" table_lines)
set(rows "")
set(count 0)
set(header_seen FALSE)
foreach(line IN LISTS table_lines)
  string(STRIP "${line}" line)
  if(line STREQUAL "")
    continue()
  endif()
  if(NOT header_seen)
    string(REPLACE " " "" compact "${line}")
    if(NOT compact STREQUAL "alpha_deg,CL,CD,CM_apex")
      message(FATAL_ERROR "${table_file}: expected the header alpha_deg,CL,CD,CM_apex")
    endif()
    set(header_seen TRUE)
    continue()
  endif()
  string(REPLACE "," ";" cells "${line}")
  list(LENGTH cells n)
  if(NOT n EQUAL 4)
    message(FATAL_ERROR "${table_file}: expected 4 numbers in '${line}'")
  endif()
  list(JOIN cells ", " joined)
  string(APPEND rows "    {${joined}},\n")
  math(EXPR count "${count} + 1")
endforeach()

file(CONFIGURE OUTPUT "${OUTPUT}" CONTENT "// Generated at build time from ${case_file} and ${table_file} by
// examples/firmware/generate_case_header.cmake: do not edit.
#ifndef DROP_CASE_HPP
#define DROP_CASE_HPP

namespace drop_case {

inline constexpr const char* name = \"${name}\";
${lines}
// alpha_deg, CL, CD, CM_apex
inline constexpr int table_rows = ${count};
inline constexpr double table[table_rows][4] = {
${rows}};

}  // namespace drop_case

#endif  // DROP_CASE_HPP
")
