/* The list of every chutedyn status, in C and C++: the one definition behind
 * chutedyn::Status (core/status.hpp), its names and texts, and the C API's
 * chutedyn_status (c_api.h). A new status is one line here, at the end
 * (the values are the C API's ABI: never renumber one).
 *
 *   X(C_NAME, cpp_name, value, "text")
 *
 * The text names the field with the case-file key where there is one, and
 * says what is kept when a step fails. */
#ifndef CHUTEDYN_CORE_STATUS_LIST_H
#define CHUTEDYN_CORE_STATUS_LIST_H

/* clang-format off */
#define CHUTEDYN_STATUS_LIST(X) \
  X(OK, ok, 0, "ok") \
  /* Parameters (model/parameters.hpp) */ \
  X(CANOPY_NOMINAL_DIAMETER_INVALID, canopy_nominal_diameter_invalid, 1, "canopy.nominal_diameter must be finite and > 0") \
  X(CANOPY_INFLATED_DIAMETER_INVALID, canopy_inflated_diameter_invalid, 2, "canopy.inflated_diameter must be finite and > 0") \
  X(CANOPY_APEX_TO_CENTROID_INVALID, canopy_apex_to_centroid_invalid, 3, "canopy.apex_to_centroid must be finite and >= 0") \
  X(CANOPY_AXIS_RATIO_INVALID, canopy_axis_ratio_invalid, 4, "canopy.ellipsoid_axis_ratio must be in (0, 1]") \
  X(CANOPY_MASS_INVALID, canopy_mass_invalid, 5, "canopy.mass must be finite and >= 0") \
  X(CANOPY_INERTIA_EQUATORIAL_INVALID, canopy_inertia_equatorial_invalid, 6, "canopy.inertia_equatorial must be finite and >= 0") \
  X(CANOPY_INERTIA_AXIAL_INVALID, canopy_inertia_axial_invalid, 7, "canopy.inertia_axial must be finite and >= 0") \
  X(APPARENT_MASS_OVERRIDE_INVALID, apparent_mass_override_invalid, 8, "canopy.apparent_mass_coefficients must be finite and >= 0") \
  X(PAYLOAD_MASS_INVALID, payload_mass_invalid, 9, "payload.mass must be finite and >= 0") \
  X(PAYLOAD_DISTANCE_INVALID, payload_distance_invalid, 10, "payload.distance must be finite and >= 0") \
  X(PAYLOAD_DRAG_COEFFICIENT_INVALID, payload_drag_coefficient_invalid, 11, "payload.drag_coefficient must be finite and >= 0") \
  X(PAYLOAD_REFERENCE_AREA_INVALID, payload_reference_area_invalid, 12, "payload.reference_area must be finite and >= 0") \
  X(PAYLOAD_INERTIA_EQUATORIAL_INVALID, payload_inertia_equatorial_invalid, 13, "payload.inertia_equatorial must be finite and >= 0") \
  X(PAYLOAD_INERTIA_AXIAL_INVALID, payload_inertia_axial_invalid, 14, "payload.inertia_axial must be finite and >= 0") \
  X(AIR_DENSITY_INVALID, air_density_invalid, 15, "environment.rho must be finite and >= 0") \
  X(GRAVITY_INVALID, gravity_invalid, 16, "environment.g must be finite and >= 0") \
  X(TOTAL_MASS_NOT_POSITIVE, total_mass_not_positive, 17, "canopy.mass + payload.mass must be > 0") \
  X(PITCH_COUPLING_SINGULAR, pitch_coupling_singular, 18, "mass matrix singular: M1*I2 <= A3^2 (or M2*I1 with plane symmetry; payload.mass * payload.distance too large for the inertias)") \
  X(AXIAL_INERTIA_NOT_POSITIVE, axial_inertia_not_positive, 19, "mass matrix singular: I3 <= 0 (canopy.inertia_axial + payload.inertia_axial + included air)") \
  /* Single-angle aerodynamic table (aero/table.hpp) */ \
  X(TABLE_TOO_SHORT, table_too_short, 20, "canopy.aero_table needs at least 2 points") \
  X(TABLE_TOO_LONG, table_too_long, 21, "canopy.aero_table has more points than CHUTEDYN_TABLE_CAPACITY") \
  X(TABLE_VALUE_NOT_FINITE, table_value_not_finite, 22, "canopy.aero_table holds a non-finite value") \
  X(TABLE_START_NOT_ZERO, table_start_not_zero, 23, "canopy.aero_table must start at alpha = 0 deg") \
  X(TABLE_NOT_MONOTONIC, table_not_monotonic, 24, "canopy.aero_table angles must be strictly increasing") \
  X(TABLE_END_BELOW_90_DEG, table_end_below_90_deg, 25, "canopy.aero_table must reach alpha = 90 deg (beyond it the table is mirrored)") \
  X(TABLE_END_ABOVE_180_DEG, table_end_above_180_deg, 26, "canopy.aero_table must end at or below alpha = 180 deg") \
  /* Wind sources with a validate() */ \
  X(WIND_PARAMETER_INVALID, wind_parameter_invalid, 27, "wind: a parameter is invalid (non-finite, non-positive duration or zero direction)") \
  X(WIND_PROFILE_TOO_SHORT, wind_profile_too_short, 28, "wind profile needs at least 2 points") \
  X(WIND_PROFILE_TOO_LONG, wind_profile_too_long, 29, "wind profile has more points than CHUTEDYN_WIND_PROFILE_CAPACITY") \
  X(WIND_PROFILE_VALUE_NOT_FINITE, wind_profile_value_not_finite, 30, "wind profile holds a non-finite value") \
  X(WIND_PROFILE_NOT_MONOTONIC, wind_profile_not_monotonic, 31, "wind profile altitudes must be strictly increasing") \
  X(TURBULENCE_PARAMETER_INVALID, turbulence_parameter_invalid, 32, "dryden: w20 must be finite and >= 0, airspeed_floor and the altitude limits finite and > 0") \
  X(WIND_SUM_FULL, wind_sum_full, 33, "wind sum: no free slot of that kind (see WindMix capacities)") \
  X(SENSOR_CONFIG_INVALID, sensor_config_invalid, 34, "wind sensor: limits must be finite and > 0 (max_speed, max_rate, stale_timeout), hold_time >= 0") \
  X(SENSOR_MISSING_READ, sensor_missing_read, 35, "wind sensor: the read function pointer is null") \
  /* Initialisation and stepping */ \
  X(NOT_INITIALISED, not_initialised, 36, "simulator not initialised (init() failed or not called)") \
  X(INITIAL_STATE_NOT_FINITE, initial_state_not_finite, 37, "initial state holds a non-finite value") \
  X(STEP_SIZE_INVALID, step_size_invalid, 38, "integration.step must be finite and > 0") \
  X(EULER_SINGULARITY, euler_singularity, 39, "Euler-angle singularity: |cos(theta)| fell below the limit (theta near +-90 deg); state before the step kept") \
  X(WIND_NOT_FINITE, wind_not_finite, 40, "wind source returned a non-finite air velocity; state before the step kept") \
  X(STATE_NOT_FINITE, state_not_finite, 41, "the step produced a non-finite state; state before the step kept") \
  /* Variable-step (ADSBH) mode (analysis/variable_step.hpp) */ \
  X(TOLERANCE_INVALID, tolerance_invalid, 42, "tolerance must be finite and > 0") \
  X(STEP_SIZE_UNDERFLOW, step_size_underflow, 43, "variable step: error above tolerance at the smallest allowed step; state kept") \
  X(TIME_NOT_ON_GRID, time_not_on_grid, 44, "variable step: target time is not a multiple of the maximum step") \
  /* Snapshots (sim/snapshot.hpp) */ \
  X(SNAPSHOT_BUFFER_TOO_SMALL, snapshot_buffer_too_small, 45, "snapshot: the buffer is smaller than snapshot_size()") \
  X(SNAPSHOT_NOT_A_SNAPSHOT, snapshot_not_a_snapshot, 46, "snapshot: the buffer does not start with a snapshot header (magic)") \
  X(SNAPSHOT_VERSION_UNSUPPORTED, snapshot_version_unsupported, 47, "snapshot: written by another snapshot format version") \
  X(SNAPSHOT_PLATFORM_MISMATCH, snapshot_platform_mismatch, 48, "snapshot: written with another scalar type or byte order") \
  X(SNAPSHOT_CONFIG_MISMATCH, snapshot_config_mismatch, 49, "snapshot: written by a simulator with other parameters, table, step, start time or wind type; nothing restored") \
  X(SNAPSHOT_CORRUPT, snapshot_corrupt, 50, "snapshot: size, CRC-32 or a reserved header byte does not match (damaged or truncated); nothing restored") \
  X(SNAPSHOT_VALUE_INVALID, snapshot_value_invalid, 51, "snapshot: holds a non-finite or out-of-range value; nothing restored") \
  /* Inputs at run time */ \
  X(WIND_MODE_INVALID, wind_mode_invalid, 52, "wind input mode must be hold or ramp") \
  /* Atmosphere (model/atmosphere.hpp) */ \
  X(ATMOSPHERE_INVALID, atmosphere_invalid, 53, "environment.atmosphere must be constant_density or us1976, with a finite origin altitude") \
  X(ALTITUDE_OUTSIDE_ATMOSPHERE, altitude_outside_atmosphere, 54, "altitude outside the standard atmosphere's range (-5 km to 20 km above mean sea level); state before the step kept") \
  /* Stability analysis (analysis/stability.hpp) */ \
  X(TRIM_NOT_CONVERGED, trim_not_converged, 55, "stability: no steady descent found from this guess (Newton's iteration did not converge, or left the Euler range)") \
  X(EIGENVALUES_NOT_CONVERGED, eigenvalues_not_converged, 56, "stability: the Jacobian is not finite or its eigenvalues did not converge") \
  /* Plane symmetry (model/parameters.hpp) */ \
  X(PLANE_SYMMETRY_INVALID, plane_symmetry_invalid, 57, "canopy.plane_symmetry: inertia_y, k2 and k2p must be finite and >= 0") \
  /* Equations of motion (model/parameters.hpp) */ \
  X(EQUATIONS_OF_MOTION_INVALID, equations_of_motion_invalid, 58, "equations_of_motion: neither paper nor kirchhoff (or table_includes_munk_moment without kirchhoff)") \
  /* Two-angle aerodynamic grid (aero/grid.hpp) */ \
  X(AERO_GRID_SHAPE_INVALID, aero_grid_shape_invalid, 59, "canopy.aero_grid: an array missing, or fewer than 2 or more than 1024 angles on an axis") \
  X(AERO_GRID_VALUE_NOT_FINITE, aero_grid_value_not_finite, 60, "canopy.aero_grid holds a non-finite angle or coefficient") \
  X(AERO_GRID_ALPHA_INVALID, aero_grid_alpha_invalid, 61, "canopy.aero_grid alpha must start at 0 deg, increase strictly and end in [90, 180] deg") \
  X(AERO_GRID_AZIMUTH_INVALID, aero_grid_azimuth_invalid, 62, "canopy.aero_grid azimuth must start at 0 deg, increase strictly and end at 180 deg") \
  X(AERO_GRID_POLE_NOT_UNIQUE, aero_grid_pole_not_unique, 63, "canopy.aero_grid: at alpha = 0 (and 180) deg the coefficients must not depend on the azimuth") \
  X(AERO_GRID_NOT_PLANE_SYMMETRIC, aero_grid_not_plane_symmetric, 64, "canopy.aero_grid: cy, cl and cn must be zero at azimuth 0 and 180 deg (symmetry about the x-z plane)") \
  /* The model's compile-time options (model/options.hpp) */ \
  X(EQUATIONS_OF_MOTION_NOT_IN_MODEL, equations_of_motion_not_in_model, 65, "model.equations_of_motion: the simulator's model does not compile these equations in (choose them in its model options, model/options.hpp)") \
  X(ATMOSPHERE_NOT_IN_MODEL, atmosphere_not_in_model, 66, "environment.atmosphere: the simulator's model does not compile this atmosphere in (choose it in its model options, model/options.hpp)") \
  /* Single-angle aerodynamic table, continued */ \
  X(TABLE_CHANGED_OUTSIDE_ADD_POINT, table_changed_outside_add_point, 67, "canopy.aero_table: its arrays were written other than through add_point (the coefficients it derives no longer match)") \
  X(INITIAL_STATE_IMPLAUSIBLE, initial_state_implausible, 68, "initial state beyond the plausibility limits (core/state_limits.hpp): |position| > 1e7 m, |velocity| > 1e4 m/s, |rate| > 1e3 rad/s or |angle| > 1e6 rad") \
  X(START_TIME_TOO_LARGE, start_time_too_large, 69, "start time too large for the step: the scalar's spacing there is more than 1/16 of the step (the time would not advance evenly)") \
  X(TABLE_DRAG_NEGATIVE, table_drag_negative, 70, "canopy.aero_table: a drag coefficient CD is negative (thrust: a sign error)") \
  /* Control channels (control/channels.hpp, MODEL.md section 8) */ \
  X(CONTROL_CHANNEL_COUNT_INVALID, control_channel_count_invalid, 71, "controls.channels: more channels than the simulator's control capacity (or a negative count)") \
  X(CONTROL_TIME_CONSTANT_INVALID, control_time_constant_invalid, 72, "controls.channels: time_constant must be finite and >= 0") \
  X(CONTROL_COEFFICIENT_NOT_FINITE, control_coefficient_not_finite, 73, "controls.channels: a coefficient increment (cx, cy, cz, cl_apex, cm_apex, cn_apex) is not finite") \
  X(CONTROL_POSITION_INVALID, control_position_invalid, 74, "controls.initial: an initial position or command must be finite and in [-1, 1]") \
  X(CONTROL_CHANNEL_INVALID, control_channel_invalid, 75, "control channel: no such channel (index outside 0 .. count - 1); nothing changed") \
  X(CONTROL_COMMAND_NOT_FINITE, control_command_not_finite, 76, "control command is NaN or infinite; the previous command is kept") \
  /* Landing-point prediction (guidance/landing_predictor.hpp) */ \
  X(PREDICTION_GROUND_INVALID, prediction_ground_invalid, 77, "landing prediction: the ground's z1 must be finite (and the step limit > 0)") \
  X(PREDICTION_STEP_LIMIT, prediction_step_limit, 78, "landing prediction: the ground was not reached within the step limit") \
  /* The actuator port's adapter (port/actuator_port.h) */ \
  X(ACTUATOR_CHANNELS_INVALID, actuator_channels_invalid, 79, "actuator port: channels must be 1 .. CHUTEDYN_ACTUATOR_MAX_CHANNELS (8)") \
  X(ACTUATOR_TIMING_INVALID, actuator_timing_invalid, 80, "actuator port: step_s and stale_timeout_s must be finite and > 0") \
  X(ACTUATOR_FALLBACK_INVALID, actuator_fallback_invalid, 81, "actuator port: fallback must be hold (0) or neutral (1)") \
  X(ACTUATOR_RATE_INVALID, actuator_rate_invalid, 82, "actuator port: max_rate_per_s must be finite and >= 0 (0: no limit)") \
  X(ACTUATOR_MISSING_READ, actuator_missing_read, 83, "actuator port: the read function pointer is null") \
  X(ACTUATOR_FAULT_INVALID, actuator_fault_invalid, 84, "actuator fault: unknown kind, or a value not finite (stuck: in [-1, 1])") \
  /* WGS84 positions (earth/wgs84.hpp) */ \
  X(GEODETIC_INVALID, geodetic_invalid, 85, "geodetic position: latitude in [-90, 90] deg, longitude in [-180, 180] deg, height in [-10, 1000] km, finite; an ECEF point more than 100 km from the centre") \
  /* The unsteady damping term (model/parameters.hpp) */ \
  X(CANOPY_PITCH_DAMPING_INVALID, canopy_pitch_damping_invalid, 86, "canopy pitch_damping (C_mq) must be finite") \
  X(PITCH_DAMPING_NOT_IN_MODEL, pitch_damping_not_in_model, 87, "canopy.pitch_damping (C_mq) is not 0 but the simulator's model has no damping term (model/options.hpp)") \
  /* Drops flown in lanes (analysis/lane_drops.hpp) */ \
  X(LANES_CONFIGURATION_DIFFERS, lanes_configuration_differs, 88, "lanes: the drops packed into one value differ in what every lane shares (an enumeration, a switch or the table's length)")
/* clang-format on */

#endif /* CHUTEDYN_CORE_STATUS_LIST_H */
