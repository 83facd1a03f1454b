// The model's compile-time choices: which canopy loads, equations of motion,
// air density and unsteady damping a simulator compiles in. A choice fixed for a simulator's
// life costs nothing per evaluation when it is made here; a Selectable
// policy leaves it to the parameters and data given to init, at the price
// of a branch per evaluation (for tools and the C API, which take any case).
//
//   struct MyModel {
//     template <class S> using Canopy = GridCanopy<S>;
//     template <class S> using Equations = KirchhoffEquations<S>;
//     template <class S> using Density = ConstantDensity<S>;
//     template <class S> using Damping = PitchDamping<S>;  // optional
//   };
//   Simulator<float, StillAir<float>, AttitudeForm::euler, Abm4, MyModel> sim;
//
// A simulator refuses at init what its model does not compile in: the
// equations or the atmosphere the parameters ask for
// (Status::equations_of_motion_not_in_model, atmosphere_not_in_model), a
// pitch damping (canopy.pitch_damping) other than 0 without it
// (pitch_damping_not_in_model; options without a Damping have none), and
// at compile time aerodynamic data of the other kind.
#ifndef CHUTEDYN_MODEL_OPTIONS_HPP
#define CHUTEDYN_MODEL_OPTIONS_HPP

#include <type_traits>

#include "chutedyn/model/canopy_loads.hpp"
#include "chutedyn/model/density.hpp"
#include "chutedyn/model/equations_of_motion.hpp"
#include "chutedyn/model/pitch_damping.hpp"

namespace chutedyn {

// The paper's model: the single-angle table, the paper's equations, the
// constant density, no unsteady damping. The default of every simulator.
struct PaperModel {
  template <class S>
  using Canopy = TableCanopy<S>;
  template <class S>
  using Equations = PaperEquations<S>;
  template <class S>
  using Density = ConstantDensity<S>;
};

// Every option, chosen at init by the parameters and the aerodynamic data.
struct SelectableModel {
  template <class S>
  using Canopy = SelectableCanopy<S>;
  template <class S>
  using Equations = SelectableEquations<S>;
  template <class S>
  using Density = SelectableDensity<S>;
  template <class S>
  using Damping = SelectablePitchDamping<S>;
};

// Any combination: ModelOf<GridCanopy, KirchhoffEquations, StandardAtmosphere>
// (and PitchDamping fourth for the unsteady term).
template <template <class> class CanopyPolicy, template <class> class EquationsPolicy,
          template <class> class DensityPolicy,
          template <class> class DampingPolicy = NoPitchDamping>
struct ModelOf {
  template <class S>
  using Canopy = CanopyPolicy<S>;
  template <class S>
  using Equations = EquationsPolicy<S>;
  template <class S>
  using Density = DensityPolicy<S>;
  template <class S>
  using Damping = DampingPolicy<S>;
};

// The damping policy of a model's options: NoPitchDamping unless they name one.
template <class Options, class S, class = void>
struct damping_of {
  using type = NoPitchDamping<S>;
};
template <class Options, class S>
struct damping_of<Options, S, std::void_t<typename Options::template Damping<S>>> {
  using type = typename Options::template Damping<S>;
};

// A model with control channels (MODEL.md section 8): Base's choices and
// room for Channels channels, configured at init (control/channels.hpp).
//   Simulator<float, StillAir<float>, AttitudeForm::euler, Abm4,
//             Steerable<PaperModel, 4>> sim;
// A model without it compiles none of the controls in.
template <class Base, int Channels>
struct Steerable : Base {
  static_assert(Channels >= 1, "a steerable model has at least one channel");
  static constexpr int kControlChannels = Channels;
};

// The number of control channels a model's options have room for.
template <class Options, class = void>
struct control_capacity : std::integral_constant<int, 0> {};
template <class Options>
struct control_capacity<Options, std::void_t<decltype(Options::kControlChannels)>>
    : std::integral_constant<int, Options::kControlChannels> {};
template <class Options>
inline constexpr int control_capacity_v = control_capacity<Options>::value;

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_OPTIONS_HPP
