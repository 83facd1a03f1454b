/* The list of every physical parameter (chutedyn::Parameters,
 * model/parameters.hpp), in C and C++: one line per field drives the checks
 * (Parameters::validate_fields), the snapshot fingerprint, the conversion
 * between scalars, the case-file reader and the C API's chutedyn_params
 * (c_api.h: its fields, in this order, and their mapping). A new parameter
 * is a member of Parameters plus one line here.
 *
 *   X(path, c_type, c_name, key, check, status, presence)
 *
 *   path      the member of Parameters (nested members with dots)
 *   c_type    REAL (chutedyn_real), FLAG (int32_t: nonzero is true) or ENUM
 *             (int32_t: the enumerator's value)
 *   c_name    the field of chutedyn_params
 *   key       the case-file key (examples/cases/README.md); a FLAG whose key
 *             names an object (other keys start with it) is that object's
 *             presence
 *   check     POSITIVE (finite, > 0), NON_NEGATIVE (finite, >= 0),
 *             UNIT_INTERVAL (in (0, 1]), FINITE, ANY (a flag), ENUMERATOR
 *             (one of the enumeration's values)
 *   status    the chutedyn::Status of a value that fails the check
 *   presence  REQUIRED or OPTIONAL in a case file (the member's default
 *             applies when an optional key is absent); a key inside an
 *             object is looked for only when the object is given */
#ifndef CHUTEDYN_MODEL_PARAMETER_LIST_H
#define CHUTEDYN_MODEL_PARAMETER_LIST_H

/* clang-format off */
#define CHUTEDYN_PARAMETER_LIST(X) \
  X(canopy.nominal_diameter_m, REAL, nominal_diameter_m, "canopy.nominal_diameter", POSITIVE, canopy_nominal_diameter_invalid, REQUIRED) \
  X(canopy.inflated_diameter_m, REAL, inflated_diameter_m, "canopy.inflated_diameter", POSITIVE, canopy_inflated_diameter_invalid, REQUIRED) \
  X(canopy.apex_to_centroid_m, REAL, apex_to_centroid_m, "canopy.apex_to_centroid", NON_NEGATIVE, canopy_apex_to_centroid_invalid, REQUIRED) \
  X(canopy.ellipsoid_axis_ratio, REAL, ellipsoid_axis_ratio, "canopy.ellipsoid_axis_ratio", UNIT_INTERVAL, canopy_axis_ratio_invalid, OPTIONAL) \
  X(canopy.mass_kg, REAL, canopy_mass_kg, "canopy.mass", NON_NEGATIVE, canopy_mass_invalid, REQUIRED) \
  X(canopy.inertia_equatorial_kg_m2, REAL, canopy_inertia_equatorial_kg_m2, "canopy.inertia_equatorial", NON_NEGATIVE, canopy_inertia_equatorial_invalid, REQUIRED) \
  X(canopy.inertia_axial_kg_m2, REAL, canopy_inertia_axial_kg_m2, "canopy.inertia_axial", NON_NEGATIVE, canopy_inertia_axial_invalid, REQUIRED) \
  X(canopy.override_apparent_mass, FLAG, override_apparent_mass, "canopy.apparent_mass_coefficients", ANY, ok, OPTIONAL) \
  X(canopy.apparent_mass.k1, REAL, k1, "canopy.apparent_mass_coefficients.k1", NON_NEGATIVE, apparent_mass_override_invalid, REQUIRED) \
  X(canopy.apparent_mass.k3, REAL, k3, "canopy.apparent_mass_coefficients.k3", NON_NEGATIVE, apparent_mass_override_invalid, REQUIRED) \
  X(canopy.apparent_mass.k1p, REAL, k1p, "canopy.apparent_mass_coefficients.k1p", NON_NEGATIVE, apparent_mass_override_invalid, REQUIRED) \
  X(canopy.apparent_mass.k3p, REAL, k3p, "canopy.apparent_mass_coefficients.k3p", NON_NEGATIVE, apparent_mass_override_invalid, REQUIRED) \
  X(payload.mass_kg, REAL, payload_mass_kg, "payload.mass", NON_NEGATIVE, payload_mass_invalid, REQUIRED) \
  X(payload.distance_m, REAL, payload_distance_m, "payload.distance", NON_NEGATIVE, payload_distance_invalid, REQUIRED) \
  X(payload.drag_coefficient, REAL, payload_drag_coefficient, "payload.drag_coefficient", NON_NEGATIVE, payload_drag_coefficient_invalid, REQUIRED) \
  X(payload.reference_area_m2, REAL, payload_reference_area_m2, "payload.reference_area", NON_NEGATIVE, payload_reference_area_invalid, REQUIRED) \
  X(payload.inertia_equatorial_kg_m2, REAL, payload_inertia_equatorial_kg_m2, "payload.inertia_equatorial", NON_NEGATIVE, payload_inertia_equatorial_invalid, REQUIRED) \
  X(payload.inertia_axial_kg_m2, REAL, payload_inertia_axial_kg_m2, "payload.inertia_axial", NON_NEGATIVE, payload_inertia_axial_invalid, REQUIRED) \
  X(environment.air_density_kg_m3, REAL, air_density_kg_m3, "environment.rho", NON_NEGATIVE, air_density_invalid, OPTIONAL) \
  X(environment.gravity_m_s2, REAL, gravity_m_s2, "environment.g", NON_NEGATIVE, gravity_invalid, OPTIONAL) \
  X(environment.atmosphere, ENUM, atmosphere, "environment.atmosphere", ENUMERATOR, atmosphere_invalid, OPTIONAL) \
  X(environment.origin_altitude_msl_m, REAL, origin_altitude_msl_m, "environment.origin_altitude_msl", FINITE, atmosphere_invalid, OPTIONAL) \
  X(equations_of_motion, ENUM, equations_of_motion, "model.equations_of_motion", ENUMERATOR, equations_of_motion_invalid, OPTIONAL) \
  X(table_includes_munk_moment, FLAG, table_includes_munk_moment, "model.table_includes_munk_moment", ANY, ok, OPTIONAL) \
  X(canopy.plane_symmetry.enabled, FLAG, plane_symmetric, "canopy.plane_symmetry", ANY, ok, OPTIONAL) \
  X(canopy.plane_symmetry.inertia_y_kg_m2, REAL, canopy_inertia_y_kg_m2, "canopy.plane_symmetry.inertia_y", NON_NEGATIVE, plane_symmetry_invalid, REQUIRED) \
  X(canopy.plane_symmetry.k2, REAL, k2, "canopy.plane_symmetry.k2", NON_NEGATIVE, plane_symmetry_invalid, REQUIRED) \
  X(canopy.plane_symmetry.k2p, REAL, k2p, "canopy.plane_symmetry.k2p", NON_NEGATIVE, plane_symmetry_invalid, REQUIRED) \
  X(canopy.pitch_damping, REAL, canopy_pitch_damping, "canopy.pitch_damping", FINITE, canopy_pitch_damping_invalid, OPTIONAL)
/* clang-format on */

#endif /* CHUTEDYN_MODEL_PARAMETER_LIST_H */
