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
set(lines "")
# Still air or a steady wind (wind_velocity: 0 in still air).
if(wind_type STREQUAL "still")
  set(wind_velocity "0, 0, 0")
elseif(wind_type STREQUAL "steady")
  set(cells "")
  foreach(i 0 1 2)
    case_value(v REQUIRED wind velocity ${i})
    list(APPEND cells "${v}")
  endforeach()
  list(JOIN cells ", " wind_velocity)
else()
  message(FATAL_ERROR "${case_file}: the firmware examples fly still air or a steady wind only (wind.type is ${wind_type})")
endif()
string(APPEND lines "inline constexpr double wind_velocity[3] = {${wind_velocity}};\n")
macro(emit name)
  case_value(v ${ARGN})
  string(APPEND lines "inline constexpr double ${name} = ${v};\n")
endmacro()
emit(origin_altitude 0 environment origin_altitude)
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


# Control channels (controls.channels, examples/cases/README.md): per
# channel time_constant, cx, cy, cz, cl_apex, cm_apex, cn_apex, the initial
# command (the schedule's first row) and position (controls.initial; 0
# without). The rest of the schedule is the firmware's to fly. No channels:
# control_channels = 0 and one row of zeros (an array cannot be empty).
string(JSON channel_count ERROR_VARIABLE err LENGTH "${json}" controls channels)
if(err)
  set(channel_count 0)
endif()
set(control_rows "")
set(control_names "")
if(channel_count GREATER 0)
  math(EXPR last "${channel_count} - 1")
  foreach(i RANGE ${last})
    case_value(v REQUIRED controls channels ${i} name)
    list(APPEND control_names "\"${v}\"")
    set(cells "")
    foreach(k time_constant cx cy cz cl_apex cm_apex cn_apex)
      case_value(v 0 controls channels ${i} ${k})
      list(APPEND cells "${v}")
    endforeach()
    math(EXPR column "${i} + 1")
    case_value(v 0 controls schedule 0 ${column})
    list(APPEND cells "${v}")
    case_value(v 0 controls initial ${i})
    list(APPEND cells "${v}")
    list(JOIN cells ", " joined)
    string(APPEND control_rows "    {${joined}},\n")
  endforeach()
else()
  set(control_rows "    {0, 0, 0, 0, 0, 0, 0, 0, 0},\n")
  set(control_names "\"\"")
endif()
list(JOIN control_names ", " control_names)

# Guidance (guidance.*, examples/cases/README.md), with the reader's
# defaults; guidance_enabled 0 without the block. The slip channels by
# their index in controls.channels.
string(JSON guidance_type ERROR_VARIABLE err TYPE "${json}" guidance)
if(err)
  string(APPEND lines "inline constexpr bool guidance_enabled = false;\n")
else()
  string(APPEND lines "inline constexpr bool guidance_enabled = true;\n")
  case_value(v REQUIRED guidance target 0)
  string(APPEND lines "inline constexpr double guidance_target[2] = {${v}, ")
  case_value(v REQUIRED guidance target 1)
  string(APPEND lines "${v}};\n")
  case_value(v REQUIRED guidance authority 0)
  string(APPEND lines "inline constexpr double guidance_authority[2] = {${v}, ")
  case_value(v REQUIRED guidance authority 1)
  string(APPEND lines "${v}};\n")
  set(indices "")
  foreach(k 0 1)
    case_value(slip REQUIRED guidance slip_channels ${k})
    set(found -1)
    math(EXPR last "${channel_count} - 1")
    foreach(i RANGE ${last})
      case_value(n REQUIRED controls channels ${i} name)
      if(n STREQUAL slip)
        set(found ${i})
      endif()
    endforeach()
    if(found LESS 0)
      message(FATAL_ERROR "${case_file}: guidance.slip_channels: ${slip} is not a channel")
    endif()
    list(APPEND indices ${found})
  endforeach()
  list(JOIN indices ", " joined)
  string(APPEND lines "inline constexpr int guidance_slip_channels[2] = {${joined}};\n")
  emit(guidance_gain 0.8 guidance gain)
  emit(guidance_wind_time_constant_s 4 guidance wind_time_constant)
  emit(guidance_min_time_to_go_s 2 guidance min_time_to_go)
  emit(guidance_predict_interval_s 1 guidance predict_interval)
  emit(guidance_scratch_step_s 0.1 guidance scratch_step)
  emit(guidance_gnss_interval_s 0.2 guidance gnss interval)
  emit(guidance_gnss_sigma_position_m 1.5 guidance gnss sigma_position)
  emit(guidance_gnss_sigma_velocity_m_s 0.1 guidance gnss sigma_velocity)
  case_value(v 1 guidance gnss seed)
  string(APPEND lines "inline constexpr unsigned long long guidance_gnss_seed = ${v}u;\n")
endif()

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
// time_constant_s, cx, cy, cz, cl_apex, cm_apex, cn_apex, initial command, initial position
inline constexpr int control_channels = ${channel_count};
inline constexpr double control[${channel_count} > 0 ? ${channel_count} : 1][9] = {
${control_rows}};
inline constexpr const char* control_names[${channel_count} > 0 ? ${channel_count} : 1] = {${control_names}};

// alpha_deg, CL, CD, CM_apex
inline constexpr int table_rows = ${count};
inline constexpr double table[table_rows][4] = {
${rows}};

}  // namespace drop_case

#endif  // DROP_CASE_HPP
")
