// chutedyn: six-degree-of-freedom model of a fully deployed parachute
// (canopy plus rigidly attached payload), after "Computer Model of a Fully
// Deployed Parachute" (University of Leicester). Header-only, no heap, no
// exceptions, no RTTI; every class is a template on float or double.
#ifndef CHUTEDYN_CHUTEDYN_HPP
#define CHUTEDYN_CHUTEDYN_HPP

#include "chutedyn/abm4.hpp"
#include "chutedyn/aero_coefficients.hpp"
#include "chutedyn/aero_grid.hpp"
#include "chutedyn/aero_table.hpp"
#include "chutedyn/apparent_mass.hpp"
#include "chutedyn/atmosphere.hpp"
#include "chutedyn/attitude.hpp"
#include "chutedyn/compensated_sum.hpp"
#include "chutedyn/deterministic_math.hpp"
#include "chutedyn/dryden.hpp"
#include "chutedyn/dynamics.hpp"
#include "chutedyn/eigen_small.hpp"
#include "chutedyn/fused.hpp"
#include "chutedyn/gusts.hpp"
#include "chutedyn/input_wind.hpp"
#include "chutedyn/mass_properties.hpp"
#include "chutedyn/numerics.hpp"
#include "chutedyn/parameters.hpp"
#include "chutedyn/profile.hpp"
#include "chutedyn/quaternion.hpp"
#include "chutedyn/random.hpp"
#include "chutedyn/rk4.hpp"
#include "chutedyn/segment_search.hpp"
#include "chutedyn/simulator.hpp"
#include "chutedyn/sincos_table.hpp"
#include "chutedyn/snapshot.hpp"
#include "chutedyn/stability.hpp"
#include "chutedyn/status.hpp"
#include "chutedyn/telemetry.hpp"
#include "chutedyn/trig.hpp"
#include "chutedyn/types.hpp"
#include "chutedyn/units.hpp"
#include "chutedyn/variable_step.hpp"
#include "chutedyn/version.hpp"
#include "chutedyn/wind.hpp"
#include "chutedyn/wind_profile.hpp"
#include "chutedyn/wind_sum.hpp"

#endif  // CHUTEDYN_CHUTEDYN_HPP
