// chutedyn: six-degree-of-freedom model of a fully deployed parachute
// (canopy plus rigidly attached payload), after "Computer Model of a Fully
// Deployed Parachute" (University of Leicester). Header-only, no heap, no
// exceptions, no RTTI; every class is a template on float or double.
//
// The flight umbrella: everything a flight computer, a trainer or a tool
// steps (the model, its aerodynamic data, the wind sources, the steppers,
// the simulator, snapshots and telemetry). The offline analysis (linear
// stability, the variable-step mode) is chutedyn/analysis.hpp; the C API is
// chutedyn/c_api.h. The layers, bottom up (lib/docs/architecture.md):
//   core/       statuses, step flags, the state's layout
//   math/       fixed-size types, units, trigonometry, rotations, random numbers
//   aero/       the canopy's aerodynamic data (single-angle table, two-angle grid)
//   wind/       wind sources, their contract and their sums
//   model/      parameters, mass properties, atmosphere, the right-hand side's stages
//   integrate/  the steppers (ABM4, RK4)
//   sim/        the fixed-step simulator, snapshots, telemetry
//   detail/     internals of the above
#ifndef CHUTEDYN_CHUTEDYN_HPP
#define CHUTEDYN_CHUTEDYN_HPP

#include "chutedyn/profile.hpp"
#include "chutedyn/version.hpp"

#include "chutedyn/core/state.hpp"
#include "chutedyn/core/state_limits.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"

#include "chutedyn/math/deterministic_math.hpp"
#include "chutedyn/math/quaternion.hpp"
#include "chutedyn/math/random.hpp"
#include "chutedyn/math/rotation.hpp"
#include "chutedyn/math/trig.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/math/units.hpp"

#include "chutedyn/model/apparent_mass.hpp"
#include "chutedyn/model/atmosphere.hpp"
#include "chutedyn/model/mass_properties.hpp"
#include "chutedyn/model/model.hpp"
#include "chutedyn/model/parameters.hpp"

#include "chutedyn/aero/grid.hpp"
#include "chutedyn/aero/table.hpp"
#include "chutedyn/aero/table_lookup.hpp"

#include "chutedyn/control/actuators.hpp"
#include "chutedyn/control/channels.hpp"

#include "chutedyn/wind/dryden.hpp"
#include "chutedyn/wind/flags.hpp"
#include "chutedyn/wind/gusts.hpp"
#include "chutedyn/wind/input.hpp"
#include "chutedyn/wind/mix.hpp"
#include "chutedyn/wind/profile.hpp"
#include "chutedyn/wind/source.hpp"
#include "chutedyn/wind/steady.hpp"
#include "chutedyn/wind/sum.hpp"

#include "chutedyn/integrate/abm4.hpp"
#include "chutedyn/integrate/history.hpp"
#include "chutedyn/integrate/rk4.hpp"
#include "chutedyn/integrate/stepper.hpp"

#include "chutedyn/sim/fingerprint.hpp"
#include "chutedyn/sim/model_system.hpp"
#include "chutedyn/sim/outputs.hpp"
#include "chutedyn/sim/simulator.hpp"
#include "chutedyn/sim/snapshot.hpp"
#include "chutedyn/sim/step_result.hpp"
#include "chutedyn/sim/telemetry.hpp"

#include "chutedyn/guidance/landing_predictor.hpp"

#endif  // CHUTEDYN_CHUTEDYN_HPP
