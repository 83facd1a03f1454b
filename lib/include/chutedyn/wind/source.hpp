// Wind sources: the air's velocity in Earth axes as a function of time and
// Earth position (the paper's WIND, MODEL.md section 6), the contract every
// source follows, and the calls that use a source's optional hooks.
//
// A wind source is any type W with
//   Vector3<S> operator()(S t_s, const Vector3<S>& position_earth_m) const;
// or, for a source that reports per-evaluation flags (a profile left its
// altitude range, say),
//   Vector3<S> operator()(S t_s, const Vector3<S>& position_earth_m,
//                         std::uint32_t& flags) const;
// and optionally
//   Status validate() const;           checked by the simulator's init()
//   void reset();                      called by init() and reset()
//   std::uint32_t begin_step(S t_s, S step_s, const WindStepContext<S>& c);
//                                      called once before each step
//   void end_step(bool step_succeeded);
//                                      called once after it; required of
//                                      every source with begin_step
//   template <class A> void serialize_state(A& a);
//                                      its dynamic state, for snapshots
//   template <class A> void configuration(A& a) const;
//                                      what configures it, for the snapshot
//                                      fingerprint (sim/fingerprint.hpp)
//   using wind_uniform_in_space = W;   (W names itself) the same air
//                                      velocity at every position at a given
//                                      time: the model evaluates it once for
//                                      the canopy and the payload
//                                      (wind_at_two)
//   void at_two(S t_s, const Vector3<S>& a, const Vector3<S>& b,
//               Vector3<S>& wind_a, Vector3<S>& wind_b,
//               std::uint32_t& flags) const;
//                                      both points at once, as two calls of
//                                      operator() would give them, bit for
//                                      bit (a sum evaluates its uniform
//                                      parts once)
// These two count only for the class that defines the source's one
// operator(): a type derived from a source that defines its own operator()
// (a wrapper that spoils or records the wind) is called once per point
// unless it declares them itself.
// begin_step lets a source advance a random process or sample a sensor once
// per step and hold (or interpolate) the value through the step's
// evaluations; the step_flag bits it returns are reported in the step's
// flags, and step_flag::wind_discontinuity restarts the integration history
// before the step (so a jump in the wind does not enter the Adams
// polynomials). A step is a transaction: begin_step starts from the state
// the last successful step (or reset) left and proposes the step's wind;
// end_step(true) keeps it, end_step(false) goes back to that state. A
// failed step therefore changes no source (its wind, its next step, its
// snapshot bytes), and a step tried again gets the same wind from the same
// inputs. Sources are held by value and
// called statically: no virtual dispatch in the step. A source that holds
// other sources (a sum, a sensor's fallback) forwards every hook to each of
// them with the calls below, which do nothing for a hook a source lacks.
#ifndef CHUTEDYN_WIND_SOURCE_HPP
#define CHUTEDYN_WIND_SOURCE_HPP

#include <cstdint>
#include <type_traits>
#include <utility>

#include "chutedyn/core/state.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/math/types.hpp"

namespace chutedyn {

// What a source learns at the start of a step, for models that depend on the
// vehicle (turbulence scale lengths depend on altitude, time constants on
// airspeed).
template <typename Scalar>
struct WindStepContext {
  const StateVector<Scalar>* state = nullptr;  // state at the start of the step
  Scalar airspeed_m_s = 0;  // canopy airspeed at the start of the step (last evaluation)
};

namespace detail {
template <class W, class Scalar, class = void>
struct has_begin_step : std::false_type {};
template <class W, class Scalar>
struct has_begin_step<W, Scalar,
                      std::void_t<decltype(std::declval<W&>().begin_step(
                          Scalar(), Scalar(), std::declval<const WindStepContext<Scalar>&>()))>>
    : std::true_type {};

template <class W, class = void>
struct has_end_step : std::false_type {};
template <class W>
struct has_end_step<W, std::void_t<decltype(std::declval<W&>().end_step(bool()))>>
    : std::true_type {};

template <class W, class = void>
struct has_validate : std::false_type {};
template <class W>
struct has_validate<W, std::void_t<decltype(std::declval<const W&>().validate())>>
    : std::true_type {};

template <class W, class = void>
struct has_reset : std::false_type {};
template <class W>
struct has_reset<W, std::void_t<decltype(std::declval<W&>().reset())>> : std::true_type {};

template <class W, class Scalar, class = void>
struct has_flagged_call : std::false_type {};
template <class W, class Scalar>
struct has_flagged_call<
    W, Scalar,
    std::void_t<decltype(std::declval<const W&>()(Scalar(), std::declval<const Vector3<Scalar>&>(),
                                                  std::declval<std::uint32_t&>()))>>
    : std::true_type {};

// The class that declares a member function (from a pointer to it).
template <class M>
struct member_owner {
  using type = void;
};
template <class R, class C, class... A>
struct member_owner<R (C::*)(A...) const> {
  using type = C;
};
template <class R, class C, class... A>
struct member_owner<R (C::*)(A...)> {
  using type = C;
};
// The class that declares W's one operator() (void: none, or overloads).
template <class W, class = void>
struct call_owner {
  using type = void;
};
template <class W>
struct call_owner<W, std::void_t<decltype(&W::operator())>> {
  using type = typename member_owner<decltype(&W::operator())>::type;
};

// The class that declares W's one at_two (void: none, or overloads, or a
// template, which then count as absent: one call per point).
template <class W, class = void>
struct at_two_owner {
  using type = void;
};
template <class W>
struct at_two_owner<W, std::void_t<decltype(&W::at_two)>> {
  using type = typename member_owner<decltype(&W::at_two)>::type;
};

// W's at_two counts only if the class that declares it also declares W's
// one operator(): a wrapper derived from a sum that defines its own call
// is called per point, not through the sum's inherited at_two.
template <class W, class Scalar, class = void>
struct has_at_two : std::false_type {};
template <class W, class Scalar>
struct has_at_two<W, Scalar,
                  std::void_t<decltype(std::declval<const W&>().at_two(
                      Scalar(), std::declval<const Vector3<Scalar>&>(),
                      std::declval<const Vector3<Scalar>&>(), std::declval<Vector3<Scalar>&>(),
                      std::declval<Vector3<Scalar>&>(), std::declval<std::uint32_t&>()))>>
    : std::bool_constant<
          !std::is_void_v<typename at_two_owner<W>::type> &&
          std::is_same_v<typename at_two_owner<W>::type, typename call_owner<W>::type>> {};

template <class W, class = void>
struct is_uniform_in_space : std::false_type {};
template <class W>
struct is_uniform_in_space<W, std::void_t<typename W::wind_uniform_in_space>>
    : std::is_same<typename W::wind_uniform_in_space, typename call_owner<W>::type> {};

template <class W, class Archive, class = void>
struct has_serialize_state : std::false_type {};
template <class W, class Archive>
struct has_serialize_state<
    W, Archive, std::void_t<decltype(std::declval<W&>().serialize_state(std::declval<Archive&>()))>>
    : std::true_type {};

template <class W, class Archive, class = void>
struct has_configuration : std::false_type {};
template <class W, class Archive>
struct has_configuration<
    W, Archive,
    std::void_t<decltype(std::declval<const W&>().configuration(std::declval<Archive&>()))>>
    : std::true_type {};
}  // namespace detail

// The air velocity from any source; its flags, if it has any, are OR-ed in.
template <class Wind, typename Scalar>
Vector3<Scalar> wind_at(const Wind& wind, Scalar t_s, const Vector3<Scalar>& position,
                        std::uint32_t& flags) {
  if constexpr (detail::has_flagged_call<Wind, Scalar>::value) {
    return wind(t_s, position, flags);
  } else {
    (void)flags;
    return wind(t_s, position);
  }
}

// The air velocity at two points at one time (the canopy's and the
// payload's), each as wind_at gives it: by the source's at_two, once for a
// source uniform in space, else one call per point.
template <class Wind, typename Scalar>
void wind_at_two(const Wind& wind, Scalar t_s, const Vector3<Scalar>& a, const Vector3<Scalar>& b,
                 Vector3<Scalar>& wind_a, Vector3<Scalar>& wind_b, std::uint32_t& flags) {
  if constexpr (detail::has_at_two<Wind, Scalar>::value) {
    wind.at_two(t_s, a, b, wind_a, wind_b, flags);
  } else if constexpr (detail::is_uniform_in_space<Wind>::value) {
    (void)b;
    wind_a = wind_at(wind, t_s, a, flags);
    wind_b = wind_a;
  } else {
    wind_a = wind_at(wind, t_s, a, flags);
    wind_b = wind_at(wind, t_s, b, flags);
  }
}

namespace detail {
// Adds one source's wind at two points to two sums (of a sum of sources).
template <class Wind, typename Scalar>
void add_at_two(const Wind& wind, Scalar t_s, const Vector3<Scalar>& a, const Vector3<Scalar>& b,
                Vector3<Scalar>& sum_a, Vector3<Scalar>& sum_b, std::uint32_t& flags) {
  Vector3<Scalar> wind_a, wind_b;
  wind_at_two(wind, t_s, a, b, wind_a, wind_b, flags);
  sum_a += wind_a;
  sum_b += wind_b;
}
}  // namespace detail

// Calls the optional hooks when the source has them.
template <class Wind, typename Scalar>
std::uint32_t wind_begin_step(Wind& wind, Scalar t_s, Scalar step_s,
                              const WindStepContext<Scalar>& context) {
  if constexpr (detail::has_begin_step<Wind, Scalar>::value) {
    static_assert(detail::has_end_step<Wind>::value,
                  "a wind source with begin_step() needs end_step(bool): a failed step must be "
                  "able to undo what begin_step changed (wind/source.hpp)");
    return static_cast<std::uint32_t>(wind.begin_step(t_s, step_s, context));
  } else {
    (void)wind;
    (void)t_s;
    (void)step_s;
    (void)context;
    return 0u;
  }
}

// After the step begun by wind_begin_step: true keeps what it proposed,
// false goes back to the state before it.
template <class Wind>
void wind_end_step(Wind& wind, bool step_succeeded) {
  if constexpr (detail::has_end_step<Wind>::value) {
    wind.end_step(step_succeeded);
  } else {
    (void)wind;
    (void)step_succeeded;
  }
}

template <class Wind>
Status wind_validate(const Wind& wind) {
  if constexpr (detail::has_validate<Wind>::value) {
    return wind.validate();
  } else {
    (void)wind;
    return Status::ok;
  }
}

template <class Wind>
void wind_reset(Wind& wind) {
  if constexpr (detail::has_reset<Wind>::value) {
    wind.reset();
  } else {
    (void)wind;
  }
}

// Walks a source's dynamic state if it has any; a source without
// serialize_state() is a pure function of time, position and configuration.
template <class Wind, class Archive>
void wind_serialize_state(Wind& wind, Archive& a) {
  if constexpr (detail::has_serialize_state<Wind, Archive>::value) {
    wind.serialize_state(a);
  } else {
    (void)wind;
    (void)a;
  }
}

// Walks a source's configuration if it has any (StillAir has none).
template <class Wind, class Archive>
void wind_configuration(const Wind& wind, Archive& a) {
  if constexpr (detail::has_configuration<Wind, Archive>::value) {
    wind.configuration(a);
  } else {
    (void)wind;
    (void)a;
  }
}

}  // namespace chutedyn

#endif  // CHUTEDYN_WIND_SOURCE_HPP
