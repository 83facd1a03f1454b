// The deterministic wind models: 1-cosine gust, altitude profile, sums.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename Scalar>
class WindModelsTest : public ::testing::Test {};
TYPED_TEST_SUITE(WindModelsTest, Scalars, );

TYPED_TEST(WindModelsTest, OneMinusCosineGustHasTheMilSpecShape) {
  using S = TypeParam;
  const double tol = is_float<S> ? 2e-5 : 1e-12;
  const auto ramp = OneMinusCosineGust<S>::make(S(10), S(2), S(5), Vector3<S>(0, 3, 4));
  ASSERT_EQ(ramp.validate(), Status::ok);
  EXPECT_NEAR(d(ramp.gust_speed_m_s(S(4.9))), 0.0, tol);
  EXPECT_NEAR(d(ramp.gust_speed_m_s(S(5))), 0.0, tol);
  EXPECT_NEAR(d(ramp.gust_speed_m_s(S(5.5))), 5 * (1 - std::cos(kPi<double> / 4)), 10 * tol);
  EXPECT_NEAR(d(ramp.gust_speed_m_s(S(6))), 5.0, 10 * tol);
  EXPECT_NEAR(d(ramp.gust_speed_m_s(S(7))), 10.0, 10 * tol);
  EXPECT_NEAR(d(ramp.gust_speed_m_s(S(100))), 10.0, tol);  // the ramp stays on
  const Vector3<S> v = ramp(S(7), Vector3<S>::Zero());
  EXPECT_NEAR(d(v.y()), 6.0, 10 * tol);  // along the normalised direction
  EXPECT_NEAR(d(v.z()), 8.0, 10 * tol);
  const auto pulse =
      OneMinusCosineGust<S>::make(S(10), S(2), S(5), Vector3<S>(1, 0, 0), GustShape::pulse);
  EXPECT_NEAR(d(pulse.gust_speed_m_s(S(7))), 10.0, 10 * tol);
  EXPECT_NEAR(d(pulse.gust_speed_m_s(S(8))), 5.0, 10 * tol);
  EXPECT_NEAR(d(pulse.gust_speed_m_s(S(9))), 0.0, 10 * tol);
  EXPECT_NEAR(d(pulse.gust_speed_m_s(S(9.5))), 0.0, tol);
  // Continuous everywhere: no jump larger than slope * dt.
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    const S t0 = S(4) + S(0.0003) * static_cast<S>(i), t1 = t0 + S(0.0003);
    worst = std::max(worst, std::abs(d(pulse.gust_speed_m_s(t1) - pulse.gust_speed_m_s(t0))));
  }
  EXPECT_LT(worst, 10 * kPi<double> / 4 * 0.0003 * 1.01 + 1e-5);  // max slope vm pi / (2 tr)
  EXPECT_EQ(OneMinusCosineGust<S>::make(S(1), S(0), S(0), Vector3<S>(1, 0, 0)).validate(),
            Status::wind_parameter_invalid);
  EXPECT_EQ(OneMinusCosineGust<S>::make(S(1), S(1), S(0), Vector3<S>::Zero()).validate(),
            Status::wind_parameter_invalid);
  // Each input of either gust not finite, on its own.
  const Vector3<S> x(1, 0, 0);
  for (const S bad : {std::numeric_limits<S>::infinity(), std::numeric_limits<S>::quiet_NaN()}) {
    EXPECT_EQ(OneMinusCosineGust<S>::make(bad, S(1), S(0), x).validate(),
              Status::wind_parameter_invalid);
    EXPECT_EQ(OneMinusCosineGust<S>::make(S(1), bad, S(0), x).validate(),
              Status::wind_parameter_invalid);
    EXPECT_EQ(OneMinusCosineGust<S>::make(S(1), S(1), bad, x).validate(),
              Status::wind_parameter_invalid);
    EXPECT_EQ(HalfSineGust<S>::make(bad, S(1), S(0), x).validate(), Status::wind_parameter_invalid);
    EXPECT_EQ(HalfSineGust<S>::make(S(1), bad, S(0), x).validate(), Status::wind_parameter_invalid);
    EXPECT_EQ(HalfSineGust<S>::make(S(1), S(1), bad, x).validate(), Status::wind_parameter_invalid);
    EXPECT_EQ(HalfSineGust<S>::make(S(1), S(1), S(0), x, Vector3<S>(0, bad, 0)).validate(),
              Status::wind_parameter_invalid);
  }
  EXPECT_EQ(HalfSineGust<S>::make(S(1), S(1), S(0), Vector3<S>::Zero()).validate(),
            Status::wind_parameter_invalid);
  EXPECT_EQ(HalfSineGust<S>::make(S(1), S(1), S(0), x, Vector3<S>(0, 2, 0)).validate(), Status::ok);
}

template <typename S>
WindProfile<S> sounding() {
  // A dropsonde-like profile: calm at the ground, veering and rising.
  WindProfile<S> p;
  p.set_origin_altitude_m(S(1000));
  EXPECT_EQ(p.add_point(S(0), Vector3<S>(0, 0, 0)), Status::ok);
  EXPECT_EQ(p.add_point(S(100), Vector3<S>(2, 1, 0)), Status::ok);
  EXPECT_EQ(p.add_point(S(350), Vector3<S>(5, 4, S(0.5))), Status::ok);
  EXPECT_EQ(p.add_point(S(1200), Vector3<S>(9, 3, 0)), Status::ok);
  return p;
}

TYPED_TEST(WindModelsTest, ProfileInterpolatesLinearlyInAltitude) {
  using S = TypeParam;
  const WindProfile<S> p = sounding<S>();
  ASSERT_EQ(p.validate(), Status::ok);
  std::uint32_t flags = 0;
  const double tol = is_float<S> ? 1e-5 : 1e-13;
  // z1 = 1000 - h: the Earth origin is 1000 m up.
  Vector3<S> v = p(S(0), Vector3<S>(0, 0, S(900)), flags);  // h = 100
  EXPECT_NEAR(d(v.x()), 2.0, tol);
  EXPECT_NEAR(d(v.y()), 1.0, tol);
  v = p(S(0), Vector3<S>(0, 0, S(775)), flags);  // h = 225: halfway 100..350
  EXPECT_NEAR(d(v.x()), 3.5, tol);
  EXPECT_NEAR(d(v.y()), 2.5, tol);
  EXPECT_NEAR(d(v.z()), 0.25, tol);
  v = p(S(0), Vector3<S>(0, 0, S(-50)), flags);  // h = 1050
  EXPECT_NEAR(d(v.x()), 5 + 4 * 700.0 / 850.0, 10 * tol);
  EXPECT_EQ(flags, 0u);
  // Below the ground and above the top: the end value, flagged.
  v = p(S(0), Vector3<S>(0, 0, S(1010)), flags);
  EXPECT_EQ(flags, wind_flag::profile_range_left);
  EXPECT_NEAR(d(v.norm()), 0.0, tol);
  flags = 0;
  v = p(S(0), Vector3<S>(0, 0, S(-500)), flags);
  EXPECT_EQ(flags, wind_flag::profile_range_left);
  EXPECT_NEAR(d(v.x()), 9.0, tol);
}

TYPED_TEST(WindModelsTest, ProfileLookupFindsEveryIntervalOfAFullTable) {
  using S = TypeParam;
  WindProfile<S> p;
  // Uneven spacing, full capacity.
  for (std::size_t i = 0; i < kWindProfileCapacity; ++i) {
    const S h = static_cast<S>(i * i) + static_cast<S>(i);
    ASSERT_EQ(p.add_point(h, Vector3<S>(h, 0, 0)), Status::ok);
  }
  ASSERT_EQ(p.validate(), Status::ok);
  EXPECT_EQ(p.add_point(S(1e6), Vector3<S>::Zero()), Status::wind_profile_too_long);
  std::uint32_t flags = 0;
  const double top = d(static_cast<S>((kWindProfileCapacity - 1) * kWindProfileCapacity));
  for (int k = 0; k <= 4000; ++k) {
    const double h = top * k / 4000.0;
    const Vector3<S> v = p.at_altitude(static_cast<S>(h), flags);
    ASSERT_NEAR(d(v.x()), d(static_cast<S>(h)), is_float<S> ? 2e-3 : 1e-9) << h;
  }
  EXPECT_EQ(flags, 0u);
}

TYPED_TEST(WindModelsTest, ProfileErrorsAreNamed) {
  using S = TypeParam;
  WindProfile<S> p;
  EXPECT_EQ(p.validate(), Status::wind_profile_too_short);
  EXPECT_EQ(p.add_point(S(0), Vector3<S>::Zero()), Status::ok);
  EXPECT_EQ(p.add_point(S(0), Vector3<S>::Zero()), Status::ok);
  EXPECT_EQ(p.validate(), Status::wind_profile_not_monotonic);
  p.clear();
  EXPECT_EQ(p.add_point(S(0), Vector3<S>::Zero()), Status::ok);
  EXPECT_EQ(p.add_point(S(10), Vector3<S>(std::numeric_limits<S>::quiet_NaN(), 0, 0)), Status::ok);
  EXPECT_EQ(p.validate(), Status::wind_profile_value_not_finite);
  WindProfile<S, 2> small;
  EXPECT_EQ(small.add_point(S(0), Vector3<S>::Zero()), Status::ok);
  EXPECT_EQ(small.add_point(S(1), Vector3<S>::Zero()), Status::ok);
  EXPECT_EQ(small.add_point(S(2), Vector3<S>::Zero()), Status::wind_profile_too_long);
}

// A profile that is the same at every altitude is a steady wind: the run is
// identical to the bit.
TYPED_TEST(WindModelsTest, UniformProfileRunsExactlyLikeSteadyWind) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  const Vector3<S> wind(S(3), S(-2), S(0.5));
  WindProfile<S> p;
  EXPECT_EQ(p.add_point(S(-5000), wind), Status::ok);
  EXPECT_EQ(p.add_point(S(5000), wind), Status::ok);
  Simulator<S, WindProfile<S>> a;
  Simulator<S, SteadyWind<S>> b;
  ASSERT_EQ(a.init(ref.params, ref.table, ref.initial, S(0.01), p), Status::ok);
  ASSERT_EQ(b.init(ref.params, ref.table, ref.initial, S(0.01), SteadyWind<S>{wind}), Status::ok);
  for (int i = 0; i < 2000; ++i) {
    ASSERT_EQ(a.step().flags, b.step().flags);
  }
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(d(a.state()(i)), d(b.state()(i)));
}

template <typename S>
Vector3<S> east_three(S /*t*/, const Vector3<S>& /*x*/) {
  return Vector3<S>(0, 3, 0);
}

// Plain C++ callables are wind sources: a function pointer (a captureless
// lambda converts to one) and a functor. (A capturing lambda is not default
// constructible in C++17; wrap its state in a struct.)
TYPED_TEST(WindModelsTest, PlainCallablesAreWindSources) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  using Fn = Vector3<S> (*)(S, const Vector3<S>&);
  struct Functor {
    Vector3<S> operator()(S /*t*/, const Vector3<S>& /*x*/) const { return Vector3<S>(0, 3, 0); }
  };
  Simulator<S, Fn> a;
  Simulator<S, Functor> b;
  Simulator<S, SteadyWind<S>> c;
  const Fn lambda = [](S, const Vector3<S>&) { return Vector3<S>(0, 3, 0); };
  ASSERT_EQ(a.init(ref.params, ref.table, ref.initial, S(0.01), lambda), Status::ok);
  ASSERT_EQ(b.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  ASSERT_EQ(c.init(ref.params, ref.table, ref.initial, S(0.01), SteadyWind<S>{Vector3<S>(0, 3, 0)}),
            Status::ok);
  for (int i = 0; i < 500; ++i) {
    ASSERT_TRUE(a.step().ok());
    ASSERT_TRUE(b.step().ok());
    ASSERT_TRUE(c.step().ok());
  }
  EXPECT_EQ(d(a.state()(state::y1)), d(c.state()(state::y1)));
  EXPECT_EQ(d(b.state()(state::y1)), d(c.state()(state::y1)));
  EXPECT_GT(d(c.state()(state::y1)), 1.0);  // 5 s in a 3 m/s wind, starting at rest
  Simulator<S, Fn> f;
  ASSERT_EQ(f.init(ref.params, ref.table, ref.initial, S(0.01), &east_three<S>), Status::ok);
}

// The profile's range flag reaches the step's flags, and the step still
// succeeds (the end value is used).
TYPED_TEST(WindModelsTest, LeavingTheProfileIsVisibleInTheStepFlags) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  WindProfile<S> p;
  p.set_origin_altitude_m(S(30));  // the ground is 30 m below the start
  EXPECT_EQ(p.add_point(S(0), Vector3<S>(1, 0, 0)), Status::ok);
  EXPECT_EQ(p.add_point(S(100), Vector3<S>(4, 0, 0)), Status::ok);
  Simulator<S, WindProfile<S>> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), p), Status::ok);
  int first_flagged = -1;
  for (int i = 0; i < 1000 && first_flagged < 0; ++i) {
    const StepResult<S> r = sim.step();
    ASSERT_TRUE(r.ok());
    if ((r.flags & wind_flag::profile_range_left) != 0u) first_flagged = i;
  }
  ASSERT_GT(first_flagged, 0);
  // The payload (4.5 m from C along the axis) reaches h = 0 first; within one
  // step of travel (about 0.3 m at 30 m/s) of the step that saw it.
  const StateVector<S> y = sim.state();
  const double payload_z1 =
      d(y(state::z1)) + 4.5 * std::cos(d(y(state::theta))) * std::cos(d(y(state::phi)));
  EXPECT_NEAR(payload_z1, 30.0, 0.35);
  EXPECT_LT(d(y(state::z1)), 30.0 - 3.0);
}

TYPED_TEST(WindModelsTest, SumsAddTheirPartsAndPassTheHooks) {
  using S = TypeParam;
  const auto gust = HalfSineGust<S>::make(S(12), S(4), S(1), Vector3<S>(0, 1, 0));
  const auto omc = OneMinusCosineGust<S>::make(S(5), S(1), S(0), Vector3<S>(1, 0, 0));
  DrydenConfig<S> dc;
  dc.w20_m_s = S(8);
  dc.origin_altitude_m = S(200);
  using Sum = WindSum<S, SteadyWind<S>, HalfSineGust<S>, OneMinusCosineGust<S>, WindProfile<S>,
                      DrydenTurbulence<S>>;
  Sum sum(SteadyWind<S>{Vector3<S>(1, 2, 3)}, gust, omc, sounding<S>(), DrydenTurbulence<S>(dc));
  WindMix<S> mix;
  mix.add_steady(Vector3<S>(1, 2, 3));
  ASSERT_EQ(mix.add_half_sine_gust(gust), Status::ok);
  ASSERT_EQ(mix.add_one_minus_cosine_gust(omc), Status::ok);
  ASSERT_EQ(mix.set_profile(sounding<S>()), Status::ok);
  ASSERT_EQ(mix.set_dryden(DrydenTurbulence<S>(dc)), Status::ok);
  EXPECT_EQ(mix.set_dryden(DrydenTurbulence<S>(dc)), Status::wind_sum_full);
  EXPECT_EQ(sum.validate(), Status::ok);
  EXPECT_EQ(mix.validate(), Status::ok);
  StateVector<S> y = StateVector<S>::Zero();
  y(state::z1) = S(-100);  // 300 m up
  const WindStepContext<S> ctx{&y, S(10)};
  for (int k = 0; k < 300; ++k) {
    const S t = static_cast<S>(k) * S(0.01);
    EXPECT_EQ(sum.begin_step(t, S(0.01), ctx), mix.begin_step(t, S(0.01), ctx));
    sum.end_step(true);
    mix.end_step(true);
    const Vector3<S> x(0, 0, S(-100));
    std::uint32_t f1 = 0, f2 = 0;
    const Vector3<S> a = sum(t + S(0.005), x, f1), b = mix(t + S(0.005), x, f2);
    std::uint32_t none = 0;
    const Vector3<S> parts = Vector3<S>(1, 2, 3) + gust(t + S(0.005), x) + omc(t + S(0.005), x) +
                             sounding<S>()(t + S(0.005), x, none) +
                             sum.template part<4>()(t + S(0.005), x);
    const double tol = is_float<S> ? 1e-5 : 1e-12;
    EXPECT_NEAR(d((a - parts).norm()), 0.0, tol);
    EXPECT_NEAR(d((a - b).norm()), 0.0, tol);
    EXPECT_EQ(f1, f2);
  }
  // A bad part is reported by the sum.
  WindMix<S> bad;
  ASSERT_EQ(bad.add_half_sine_gust(HalfSineGust<S>::make(S(1), S(0), S(0), Vector3<S>(1, 0, 0))),
            Status::ok);
  EXPECT_EQ(bad.validate(), Status::wind_parameter_invalid);
  for (std::size_t i = 1; i < WindMix<S>::kMaxGusts; ++i)
    ASSERT_EQ(bad.add_half_sine_gust(gust), Status::ok);
  EXPECT_EQ(bad.add_half_sine_gust(gust), Status::wind_sum_full);
}

// The model asks for the wind at the canopy and the payload at once
// (wind_at_two): each point's value is the one a call for that point gives,
// bit for bit, and a source uniform in space is evaluated once for both,
// in a sum, a mix and alone.
template <typename S>
struct CountedUniform {
  using wind_uniform_in_space = CountedUniform;
  int* calls = nullptr;
  Vector3<S> operator()(S t, const Vector3<S>& /*x*/) const {
    ++*calls;
    return Vector3<S>(std::cos(t), S(2) * t, S(0.5));
  }
};
template <typename S>
struct CountedPositional {
  int* calls = nullptr;
  Vector3<S> operator()(S t, const Vector3<S>& x) const {
    ++*calls;
    return Vector3<S>(t * x.y(), x.x() / S(3), -x.z());
  }
};

// A source with a single at_two, which is taken (the control), and
// sources whose at_two is overloaded or a template: such an at_two counts
// as absent. Each declares its own call (the base's, displaced), so that
// the overload or the template is the only reason its at_two is not
// taken, and what each point gets is shown to come from that call.
template <typename S>
struct SingleAtTwo : CountedPositional<S> {
  Vector3<S> operator()(S t, const Vector3<S>& x) const {
    return CountedPositional<S>::operator()(t, x) + Vector3<S>::Constant(S(0.25));
  }
  void at_two(S, const Vector3<S>&, const Vector3<S>&, Vector3<S>& p, Vector3<S>& q,
              std::uint32_t&) const {
    p = q = Vector3<S>::Constant(S(99));
  }
};
// The control with a second at_two beside its first.
template <typename S>
struct OverloadedAtTwo : SingleAtTwo<S> {
  using SingleAtTwo<S>::at_two;
  void at_two(int) const {}
};
template <typename S>
struct TemplateAtTwo : CountedPositional<S> {
  Vector3<S> operator()(S t, const Vector3<S>& x) const {
    return CountedPositional<S>::operator()(t, x) - Vector3<S>::Constant(S(0.5));
  }
  template <class T>
  void at_two(T, const Vector3<S>&, const Vector3<S>&, Vector3<S>& p, Vector3<S>& q,
              std::uint32_t&) const {
    p = q = Vector3<S>::Constant(S(-99));
  }
};

TYPED_TEST(WindModelsTest, TwoPointsAtOnceGiveEachPointsWindAndUniformPartsOnce) {
  using S = TypeParam;
  int uniform_calls = 0, positional_calls = 0;
  const Vector3<S> a(S(1.5), S(-2), S(-300)), b(S(2.5), S(-1), S(-295.5));
  const S t = S(1.7);
  std::uint32_t flags = 0;
  Vector3<S> wa, wb;
  // Alone: one call of a uniform source, two of one that is not.
  wind_at_two(CountedUniform<S>{&uniform_calls}, t, a, b, wa, wb, flags);
  EXPECT_EQ(uniform_calls, 1);
  EXPECT_TRUE(wa == wb);
  wind_at_two(CountedPositional<S>{&positional_calls}, t, a, b, wa, wb, flags);
  EXPECT_EQ(positional_calls, 2);
  EXPECT_TRUE(wa == CountedPositional<S>{&positional_calls}(t, a));
  EXPECT_TRUE(wb == CountedPositional<S>{&positional_calls}(t, b));
  // A type derived from a uniform source that defines its own call (here
  // one that depends on the position) is not taken for uniform: it is
  // called per point, and its own call is what each point gets.
  struct Displaced : CountedUniform<S> {
    Vector3<S> operator()(S tt, const Vector3<S>& x) const {
      return CountedUniform<S>::operator()(tt, x) + x;
    }
  };
  static_assert(detail::is_uniform_in_space<CountedUniform<S>>::value, "");
  static_assert(!detail::is_uniform_in_space<Displaced>::value, "");
  uniform_calls = 0;
  Displaced displaced;
  displaced.calls = &uniform_calls;
  wind_at_two(displaced, t, a, b, wa, wb, flags);
  EXPECT_EQ(uniform_calls, 2);
  EXPECT_TRUE(wa == displaced(t, a));
  EXPECT_TRUE(wb == displaced(t, b));
  EXPECT_FALSE(wa == wb);
  // A source whose at_two is overloaded (or a template) is not taken for
  // one with an at_two: it compiles and is called per point.
  static_assert(detail::has_at_two<SingleAtTwo<S>, S>::value, "");
  static_assert(!detail::has_at_two<OverloadedAtTwo<S>, S>::value, "");
  static_assert(!detail::has_at_two<TemplateAtTwo<S>, S>::value, "");
  const auto expect_called_per_point = [&](const auto& source) {
    positional_calls = 0;
    wind_at_two(source, t, a, b, wa, wb, flags);
    EXPECT_EQ(positional_calls, 2);
    EXPECT_TRUE(wa == source(t, a));
    EXPECT_TRUE(wb == source(t, b));
    EXPECT_FALSE(wa == wb);
  };
  OverloadedAtTwo<S> overloaded;
  overloaded.calls = &positional_calls;
  expect_called_per_point(overloaded);
  TemplateAtTwo<S> templated;
  templated.calls = &positional_calls;
  expect_called_per_point(templated);
  SingleAtTwo<S> single;
  single.calls = &positional_calls;
  positional_calls = 0;
  wind_at_two(single, t, a, b, wa, wb, flags);
  EXPECT_EQ(positional_calls, 0);
  EXPECT_TRUE(wa == Vector3<S>::Constant(S(99)));
  EXPECT_TRUE(wb == Vector3<S>::Constant(S(99)));
  // In a sum: the uniform part once, the other per point, each point's sum
  // the bits of the sum's own call for it.
  uniform_calls = positional_calls = 0;
  const WindSum<S, CountedUniform<S>, CountedPositional<S>, SteadyWind<S>> sum(
      CountedUniform<S>{&uniform_calls}, CountedPositional<S>{&positional_calls},
      SteadyWind<S>{Vector3<S>(S(0.1), S(0.2), S(0.3))});
  wind_at_two(sum, t, a, b, wa, wb, flags);
  EXPECT_EQ(uniform_calls, 1);
  EXPECT_EQ(positional_calls, 2);
  EXPECT_TRUE(wa == sum(t, a, flags));
  EXPECT_TRUE(wb == sum(t, b, flags));
  // The library's mix: every kind of source, at times before, inside and
  // after the gusts, and points inside and outside the profile.
  DrydenConfig<S> dc;
  dc.w20_m_s = S(8);
  dc.origin_altitude_m = S(200);
  WindMix<S> mix;
  mix.add_steady(Vector3<S>(1, 2, 3));
  ASSERT_EQ(mix.add_half_sine_gust(HalfSineGust<S>::make(S(12), S(4), S(1), Vector3<S>(0, 1, 0))),
            Status::ok);
  ASSERT_EQ(mix.add_one_minus_cosine_gust(
                OneMinusCosineGust<S>::make(S(5), S(1), S(0.5), Vector3<S>(1, 0, 1))),
            Status::ok);
  ASSERT_EQ(mix.set_profile(sounding<S>()), Status::ok);
  ASSERT_EQ(mix.set_dryden(DrydenTurbulence<S>(dc)), Status::ok);
  mix.reset();
  StateVector<S> y = StateVector<S>::Zero();
  y(state::z1) = S(-100);
  const WindStepContext<S> ctx{&y, S(10)};
  for (int k = 0; k < 700; ++k) {
    const S tk = static_cast<S>(k) * S(0.01);
    (void)mix.begin_step(tk, S(0.01), ctx);
    mix.end_step(true);
    for (const S z : {S(-100), S(50), S(-5000)}) {
      const Vector3<S> pa(S(3), S(1), z), pb(S(3.2), S(0.8), z + S(4.5));
      std::uint32_t f_two = 0, f_one = 0;
      wind_at_two(mix, tk + S(0.005), pa, pb, wa, wb, f_two);
      const Vector3<S> one_a = mix(tk + S(0.005), pa, f_one);
      const Vector3<S> one_b = mix(tk + S(0.005), pb, f_one);
      ASSERT_TRUE(wa == one_a) << "k " << k << " z " << d(z);
      ASSERT_TRUE(wb == one_b) << "k " << k << " z " << d(z);
      ASSERT_EQ(f_two, f_one);
    }
  }
}

}  // namespace
}  // namespace chutedyn::test
