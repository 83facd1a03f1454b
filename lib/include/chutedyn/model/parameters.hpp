// The physical description of the system: canopy, payload, environment and
// the equations' options, in SI units. Every field is listed once more, with
// its check and case-file key, in model/parameter_list.h (the one list the
// checks, the fingerprint, the case reader and the C API use).
#ifndef CHUTEDYN_MODEL_PARAMETERS_HPP
#define CHUTEDYN_MODEL_PARAMETERS_HPP

#include <cstddef>

#include "chutedyn/core/status.hpp"
#include "chutedyn/model/apparent_mass.hpp"
#include "chutedyn/model/atmosphere.hpp"
#include "chutedyn/model/parameter_fields.hpp"

namespace chutedyn {

// A canopy symmetric about its x-z plane only (drive slots, a gliding
// canopy; lib/docs/plane_symmetry.md): its y axis has its own inertia and
// apparent-mass coefficients, so I1 != I2 and M1 != M2. Off (the default):
// the paper's axisymmetric canopy.
template <typename Scalar>
struct PlaneSymmetry {
  bool enabled = false;
  Scalar inertia_y_kg_m2 = 0;  // own inertia about y through C (inertia_equatorial: about x)
  Scalar k2 = 0;               // apparent mass along y, as k1 is along x
  Scalar k2p = 0;              // apparent inertia about y, as k1' is about x
};

template <typename Scalar>
struct CanopyParameters {
  Scalar nominal_diameter_m = 0;              // D0: reference length, S0 = pi D0^2 / 4
  Scalar inflated_diameter_m = 0;             // Dp: major axis of the included-air spheroid
  Scalar apex_to_centroid_m = 0;              // d: apex to canopy centroid C along +z
  Scalar ellipsoid_axis_ratio = Scalar(0.5);  // beta = polar / equatorial semi-axis
  Scalar mass_kg = 0;                         // acts at C
  Scalar inertia_equatorial_kg_m2 = 0;        // own inertia about a transverse axis through C
  Scalar inertia_axial_kg_m2 = 0;             // own inertia about the z axis
  // When true, apparent_mass replaces Lamb's coefficients for beta.
  bool override_apparent_mass = false;
  ApparentMassCoefficients<Scalar> apparent_mass{};
  PlaneSymmetry<Scalar> plane_symmetry{};
  // C_mq, the damping of the swing (an unsteady term beyond the paper's
  // quasi-static aerodynamics, lib/docs/identification.md): a moment about
  // C of q_c S0 D0 C_mq (D0 / 2 V_c) (p, q, 0); negative damps. 0 (the
  // default) is the paper's model, with nothing of it computed.
  Scalar pitch_damping = 0;
};

template <typename Scalar>
struct PayloadParameters {
  Scalar mass_kg = 0;
  Scalar distance_m = 0;                // l: from C to the payload along +z
  Scalar drag_coefficient = 0;          // CDp, constant
  Scalar reference_area_m2 = 0;         // Sp
  Scalar inertia_equatorial_kg_m2 = 0;  // own, about its centroid
  Scalar inertia_axial_kg_m2 = 0;
};

template <typename Scalar>
struct EnvironmentParameters {
  Scalar air_density_kg_m3 = Scalar(1.225);  // the constant density (the paper's)
  Scalar gravity_m_s2 = Scalar(9.80665);
  // Density that varies with altitude (atmosphere.hpp, lib/docs/atmosphere.md):
  // with us1976 the density is the standard's at the geometric altitude
  // origin_altitude_msl_m - z (canopy and payload each at their own), and
  // air_density_kg_m3 is not used.
  AtmosphereModel atmosphere = AtmosphereModel::constant_density;
  Scalar origin_altitude_msl_m = 0;  // altitude above mean sea level of the Earth-axes origin
};

// Which equations of motion (lib/docs/kirchhoff.md). paper: the paper's
// eq. (1), every velocity product with the effective mass of its own axis,
// inertial velocities throughout (the default; the reference cases use it).
// kirchhoff: Kirchhoff's equations with the apparent-mass tensor: the
// included and apparent air carry the momentum of the air-relative
// velocity, which adds the Munk moment and makes a moving air mass
// accelerate them.
enum class EquationsOfMotion : unsigned char { paper = 0, kirchhoff = 1 };

template <typename Scalar>
struct Parameters {
  CanopyParameters<Scalar> canopy{};
  PayloadParameters<Scalar> payload{};
  EnvironmentParameters<Scalar> environment{};
  EquationsOfMotion equations_of_motion = EquationsOfMotion::paper;
  // Kirchhoff only: the table's moment coefficient was measured in steady
  // flow (a wind tunnel, a drop), so it already holds the steady Munk
  // moment v_r x (ma v_r); true leaves that term out of the equations
  // instead of counting it twice (lib/docs/kirchhoff.md).
  bool table_includes_munk_moment = false;

  // Checks every field, then the conditions that couple them (M1 I2 > A3^2,
  // I3 > 0, from the mass properties they give). Returns the first problem.
  // Defined in mass_properties.hpp, which computes those quantities.
  Status validate() const;

  // Only the checks of single fields.
  Status validate_fields() const;
};

template <>
struct EnumInfo<AtmosphereModel> {
  static constexpr std::size_t count = 2;
  static constexpr const char* names[count] = {"constant", "us1976"};
};
template <>
struct EnumInfo<EquationsOfMotion> {
  static constexpr std::size_t count = 2;
  static constexpr const char* names[count] = {"paper", "kirchhoff"};
};

template <typename Scalar>
Status Parameters<Scalar>::validate_fields() const {
  Status first = Status::ok;
  for_each_parameter(
      [&](const ParameterField& f, const auto& value) {
        if (first == Status::ok && !passes(f.check, value)) first = f.status;
      },
      *this);
  if (first != Status::ok) return first;
  // The conditions between fields.
  if (table_includes_munk_moment && equations_of_motion != EquationsOfMotion::kirchhoff)
    return Status::equations_of_motion_invalid;
  if (!detail::every(canopy.mass_kg + payload.mass_kg > Scalar(0)))
    return Status::total_mass_not_positive;
  return Status::ok;
}

}  // namespace chutedyn

// Parameters::validate() needs the mass properties; their header includes
// this one, so it comes last (either include order works).
#include "chutedyn/model/mass_properties.hpp"

#endif  // CHUTEDYN_MODEL_PARAMETERS_HPP
