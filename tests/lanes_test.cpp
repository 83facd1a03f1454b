// Lanes (analysis/lanes.hpp): W drops flown as one value hold, lane by lane,
// the bits of each drop flown alone: every operation, and the steppers
// (integrate/abm4.hpp, integrate/rk4.hpp) stepping a system in lanes.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "chutedyn/analysis/lane_drops.hpp"
#include "chutedyn/analysis/lanes.hpp"
#include "chutedyn/integrate/abm4.hpp"
#include "chutedyn/integrate/rk4.hpp"
#include "chutedyn/model/model.hpp"
#include "test_support.hpp"

namespace {
using namespace chutedyn;

using test::same_bits;

template <class L>
class LanesTest : public ::testing::Test {};
#if CHUTEDYN_FUSED_MULTIPLY_ADD == 1
// The fused suite: fusing changes each lane's element operation, not what
// the width does, so one width of each element (the widths are the main
// suite's).
using LaneTypes = ::testing::Types<Lanes<double, 4>, Lanes<float, 8>>;
#else
// The campaign flyers' two widths of double (AVX2, AVX-512), a float width
// and a single lane.
using LaneTypes =
    ::testing::Types<Lanes<double, 4>, Lanes<double, 8>, Lanes<float, 8>, Lanes<float, 1>>;
#endif
TYPED_TEST_SUITE(LanesTest, LaneTypes, );

// Lane i of a value from a list that has signs, zeros, tiny, large and
// ordinary values (wrapping round for wide lanes, shifted per use).
template <class L>
L lane_values(int shift) {
  using T = typename L::Element;
  const T list[] = {T(0.75),   T(-2.5),  T(0),      -T(0),   T(1e-30),
                    T(3.25e7), T(-1e-3), T(1.0625), T(-7.5), T(123.456)};
  L r;
  for (int i = 0; i < L::kWidth; ++i) {
    // Read through a volatile: a value the compiler knows could be folded
    // at compile time by another implementation of the function (clang's
    // atan2f) than the one the lanes call at run time.
    const volatile T opaque = list[(i + shift) % 10];
    r.set(i, opaque);
  }
  return r;
}

TYPED_TEST(LanesTest, EveryOperationIsTheElementsOperationLaneByLane) {
  using L = TypeParam;
  using T = typename L::Element;
  const L a = lane_values<L>(0), b = lane_values<L>(3), c = lane_values<L>(7);
  const L sum = a + b, difference = a - b, product = a * b, quotient = a / b, negated = -a;
  const L fused = mul_add(a, b, c), root = sqrt(abs(a)), sine = sin(a), cosine = cos(b);
  const L angle = atan2(a, b), signed_magnitude = copysign(a, b);
  L accumulated = a;
  accumulated += b;
  accumulated *= c;
  accumulated -= a;
  accumulated /= b;
  const auto less = a < b, greater_equal = a >= b, equal = a == b;
  const L chosen = select(less, a, b);
  for (int i = 0; i < L::kWidth; ++i) {
    const T x = a[i], y = b[i], z = c[i];
    EXPECT_TRUE(same_bits(sum[i], T(x + y))) << i;
    EXPECT_TRUE(same_bits(difference[i], T(x - y))) << i;
    EXPECT_TRUE(same_bits(product[i], T(x * y))) << i;
    EXPECT_TRUE(same_bits(quotient[i], T(x / y))) << i;
    EXPECT_TRUE(same_bits(negated[i], T(-x))) << i;
    EXPECT_TRUE(same_bits(fused[i], mul_add<T>(x, y, z))) << i;
    EXPECT_TRUE(same_bits(root[i], T(std::sqrt(std::abs(x))))) << i;
    EXPECT_TRUE(same_bits(sine[i], T(std::sin(x)))) << i;
    EXPECT_TRUE(same_bits(cosine[i], T(std::cos(y)))) << i;
    EXPECT_TRUE(same_bits(angle[i], T(std::atan2(x, y)))) << i;
    EXPECT_TRUE(same_bits(signed_magnitude[i], T(std::copysign(x, y)))) << i;
    EXPECT_TRUE(same_bits(accumulated[i], T((((x + y) * z) - x) / y))) << i;
    EXPECT_EQ(less[i], x < y) << i;
    EXPECT_EQ(greater_equal[i], x >= y) << i;
    EXPECT_EQ(equal[i], x == y) << i;
    EXPECT_TRUE(same_bits(chosen[i], x < y ? x : y)) << i;
  }
  // Constants are every lane's.
  const L two(2), half = T(0.5);
  for (int i = 0; i < L::kWidth; ++i) {
    EXPECT_EQ(two[i], T(2));
    EXPECT_EQ(half[i], T(0.5));
  }
}

TYPED_TEST(LanesTest, MasksSayAnyAndAllAndFinitenessIsEveryLanes) {
  using L = TypeParam;
  using T = typename L::Element;
  L x = lane_values<L>(1);
  EXPECT_TRUE(all_lanes(isfinite(x)));
  EXPECT_TRUE(detail::all_finite(x));
  EXPECT_TRUE(detail::all_finite(x.v[0]));
  const auto none = x != x;
  EXPECT_FALSE(any_lane(none));
  EXPECT_TRUE(all_lanes(!none));
  // One lane not finite: that lane's mask, and the whole is not finite.
  const int bad = L::kWidth - 1;
  x.set(bad, std::numeric_limits<T>::quiet_NaN());
  const auto finite = isfinite(x);
  for (int i = 0; i < L::kWidth; ++i)
    EXPECT_EQ(finite[i], i != bad) << i;
  EXPECT_FALSE(detail::all_finite(x));
  EXPECT_FALSE(detail::all_finite(x[bad]));
  EXPECT_TRUE(any_lane(!finite));
  EXPECT_EQ(all_lanes(finite | !finite), true);
  EXPECT_FALSE(any_lane(finite & !finite));
  x.set(bad, std::numeric_limits<T>::infinity());
  EXPECT_FALSE(detail::all_finite(x));
}

// A pendulum with quadratic damping, per drop its own stiffness k and
// damping c: y0' = y1, y1' = -k sin(y0) - c y1 |y1|. A negative c makes
// its drop diverge in finite time (the step that makes it infinite fails).
template <class S>
struct LanePendulum {
  S k, c;
  std::uint32_t operator()(S /*t*/, const Eigen::Matrix<S, 2, 1>& y,
                           Eigen::Matrix<S, 2, 1>& dydt) const {
    dydt(0) = y(1);
    dydt(1) = -(k * sin(y(0))) - c * y(1) * abs(y(1));
    return 0;
  }
};
// The scalar system: the same expression, on float or double.
template <class T>
struct LaneScalarPendulum {
  T k, c;
  std::uint32_t operator()(T /*t*/, const Eigen::Matrix<T, 2, 1>& y,
                           Eigen::Matrix<T, 2, 1>& dydt) const {
    dydt(0) = y(1);
    dydt(1) = -(k * std::sin(y(0))) - c * y(1) * std::abs(y(1));
    return 0;
  }
};

// Steps W scalar drops and the same drops in lanes side by side; returns
// the number of steps the lanes took before a step failed (or steps).
// Every lane of every point is the bits of its scalar drop's point, and a
// lane step fails exactly when one of its drops' steps fails.
template <class Method, class L>
int lane_fly_and_compare(const std::array<typename L::Element, L::kWidth>& k,
                         const std::array<typename L::Element, L::kWidth>& c, int steps) {
  using T = typename L::Element;
  constexpr int W = L::kWidth;
  const T h = T(0.01);
  LanePendulum<L> lane_sys;
  typename Method::template type<L, 2> lane_stepper;
  StepPoint<L, 2> lane_point, lane_next;
  std::array<LaneScalarPendulum<T>, W> sys;
  std::array<typename Method::template type<T, 2>, W> stepper;
  std::array<StepPoint<T, 2>, W> point, next;
  std::array<bool, W> failed{};
  for (int i = 0; i < W; ++i) {
    sys[static_cast<std::size_t>(i)] = {k[static_cast<std::size_t>(i)],
                                        c[static_cast<std::size_t>(i)]};
    lane_sys.k.set(i, k[static_cast<std::size_t>(i)]);
    lane_sys.c.set(i, c[static_cast<std::size_t>(i)]);
    point[static_cast<std::size_t>(i)].y << T(0.2) + T(0.05) * T(i), T(1) - T(0.125) * T(i);
    lane_point.y(0).set(i, point[static_cast<std::size_t>(i)].y(0));
    lane_point.y(1).set(i, point[static_cast<std::size_t>(i)].y(1));
  }
  EXPECT_EQ(lane_stepper.start(lane_sys, L(T(0)), lane_point.y), 0u);
  for (std::size_t i = 0; i < W; ++i)
    EXPECT_EQ(stepper[i].start(sys[i], T(0), point[i].y), 0u);
  for (int n = 0; n < steps; ++n) {
    const T t = T(n) * h;
    bool any_failed = false;
    for (std::size_t i = 0; i < W; ++i) {
      const std::uint32_t f = stepper[i].step(sys[i], t, h, point[i], next[i]);
      failed[i] = (f & step_flag::error_mask) != 0u;
      any_failed = any_failed || failed[i];
    }
    const std::uint32_t lane_flags = lane_stepper.step(lane_sys, L(t), L(h), lane_point, lane_next);
    EXPECT_EQ((lane_flags & step_flag::error_mask) != 0u, any_failed) << n;
    if (any_failed) {
      EXPECT_NE(lane_flags & step_flag::state_not_finite, 0u);
      return n;
    }
    lane_point = lane_next;
    for (std::size_t i = 0; i < W; ++i) {
      point[i] = next[i];
      for (int j = 0; j < 2; ++j) {
        const int lane = static_cast<int>(i);
        EXPECT_TRUE(same_bits(lane_point.y(j)[lane], point[i].y(j))) << n << " " << i;
        EXPECT_TRUE(same_bits(lane_point.compensation(j)[lane], point[i].compensation(j)))
            << n << " " << i;
      }
    }
    EXPECT_EQ(lane_stepper.in_startup(), stepper[0].in_startup());
  }
  return steps;
}

template <class L>
std::array<typename L::Element, L::kWidth> lane_parameters(typename L::Element first,
                                                           typename L::Element spacing) {
  using T = typename L::Element;
  std::array<T, L::kWidth> r{};
  for (std::size_t i = 0; i < r.size(); ++i)
    r[i] = first + spacing * T(i);
  return r;
}

TYPED_TEST(LanesTest, Abm4StepsEachLaneAsItsOwnDrop) {
  using L = TypeParam;
  using T = typename L::Element;
  // 600 steps: the Runge-Kutta start-up, then Adams-Bashforth-Moulton.
  const auto k = lane_parameters<L>(T(9.81), T(1.5));
  const auto c = lane_parameters<L>(T(0.05), T(0.1));
  EXPECT_EQ((lane_fly_and_compare<Abm4, L>(k, c, 600)), 600);
}

TYPED_TEST(LanesTest, Rk4StepsEachLaneAsItsOwnDrop) {
  using L = TypeParam;
  using T = typename L::Element;
  const auto k = lane_parameters<L>(T(4), T(2.5));
  const auto c = lane_parameters<L>(T(0.5), T(0.02));
  EXPECT_EQ((lane_fly_and_compare<Rk4, L>(k, c, 300)), 300);
}

TYPED_TEST(LanesTest, ALaneStepFailsWhereItsFirstDivergingDropFails) {
  using L = TypeParam;
  using T = typename L::Element;
  // The last drop's damping is negative: it diverges, and the lane step
  // fails at the step its scalar drop fails, after every lane until then
  // matched its drop.
  const auto k = lane_parameters<L>(T(9.81), T(0.5));
  auto c = lane_parameters<L>(T(0.1), T(0.01));
  c[L::kWidth - 1] = T(-10);
  const int steps = lane_fly_and_compare<Abm4, L>(k, c, 2000);
  EXPECT_GT(steps, 4);  // past the start-up
  EXPECT_LT(steps, 2000);
}

// --- The paper's model in lanes -------------------------------------------

// A drop's model bound to its wind, as a stepper's system.
template <class S, class Wind>
struct LaneModelSystem {
  const Model<S, PaperModel>* model;
  Wind wind;
  std::uint32_t operator()(S t, const StateVector<S>& y, StateVector<S>& dydt) const {
    Diagnostics<S> diag;
    return model->derivatives(t, y, wind, dydt, diag);
  }
};

// W dispersed drops of a reference case: lane l's masses, lengths, payload
// drag and table columns scaled by a few per cent per lane.
template <class L>
struct LaneDrops {
  using T = typename L::Element;
  static constexpr int W = L::kWidth;
  Parameters<T> params[W];
  AeroTableData<T> tables[W];
  Model<T, PaperModel> models[W];
  Parameters<L> lane_params;
  AeroTableData<L> lane_table;
  Model<L, PaperModel> lane_model;

  // uneven: odd lanes' tables have one angle moved by half a degree (not
  // uniform: searched, not indexed), even lanes' stay uniform.
  explicit LaneDrops(const char* file, bool uneven = false) {
    const auto& ref = test::lasting_reference<T>(file);
    const AeroTableData<T>* table_views[W];
    for (int l = 0; l < W; ++l) {
      const T f = T(1) + T(0.02) * T(l);
      Parameters<T>& p = params[l];
      p = ref.params;
      p.payload.mass_kg *= f;
      p.canopy.mass_kg *= T(2) - f;
      p.payload.distance_m *= f;
      p.payload.drag_coefficient *= T(2) - f;
      p.canopy.inertia_equatorial_kg_m2 *= f;
      AeroTableData<T>& t = tables[l];
      for (std::size_t i = 0; i < ref.table.count; ++i)
        EXPECT_EQ(t.add_point(ref.table.alpha_rad[i] +
                                  (uneven && l % 2 == 1 && i == 3 ? deg_to_rad(T(0.5)) : T(0)),
                              ref.table.cl[i] * f, ref.table.cd[i] * (T(2) - f),
                              ref.table.cm_apex[i] * f),
                  Status::ok);
      EXPECT_EQ(models[l].init(p, t), Status::ok);
      table_views[l] = &tables[l];
    }
    EXPECT_EQ(pack_lanes(params, lane_params), Status::ok);
    EXPECT_EQ(pack_lanes(table_views, lane_table), Status::ok);
    EXPECT_EQ(lane_model.init(lane_params, lane_table), Status::ok);
    for (int l = 0; l < W; ++l)
      EXPECT_EQ(lane_model.canopy().table().uniform()[l], models[l].canopy().table().uniform());
  }
};

// A state per lane from a small deterministic generator: ordinary flight,
// and (every few) a lane near theta = 90 deg, one rising through the air
// (alpha past the table) and one in purely axial flow (s_c = 0).
template <class T>
StateVector<T> lane_state(std::uint32_t& seed, int kind) {
  const auto next = [&seed](double lo, double hi) {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<T>(lo + (hi - lo) * double(seed >> 8) / double(1u << 24));
  };
  StateVector<T> y;
  y << next(-3, 3), next(-3, 3), next(5, 30), next(-1, 1), next(-1, 1), next(-0.5, 0.5),
      next(-0.8, 0.8), next(-0.8, 0.8), next(-3, 3), next(-50, 50), next(-50, 50), next(-2000, 0);
  if (kind == 1) y(state::theta) = kPi<T> / T(2) - T(1e-7);  // singular in float and double
  if (kind == 2) y(state::w) = -next(5, 30);                 // alpha past the last angle
  if (kind == 3) y(state::u) = y(state::v) = T(0);           // axial flow
  return y;
}

template <class L, class Wind, class LaneWind>
void lane_expect_derivatives_match(const LaneDrops<L>& d, const Wind (&winds)[L::kWidth],
                                   const LaneWind& lane_wind) {
  using T = typename L::Element;
  std::uint32_t seed = 12345u;
  std::uint32_t seen = 0;
  for (int n = 0; n < 200; ++n) {
    StateVector<L> y;
    StateVector<T> ys[L::kWidth];
    for (int l = 0; l < L::kWidth; ++l) {
      ys[l] = lane_state<T>(seed, (n + l) % 7 < 4 ? (n + l) % 7 : 0);
      set_lane(y, l, ys[l]);
    }
    const T t = T(0.01) * T(n);
    StateVector<L> dydt;
    Diagnostics<L> diag;
    const std::uint32_t flags = d.lane_model.derivatives(L(t), y, lane_wind, dydt, diag);
    std::uint32_t any_flags = 0;
    for (int l = 0; l < L::kWidth; ++l) {
      StateVector<T> expected;
      Diagnostics<T> expected_diag;
      any_flags |= d.models[l].derivatives(t, ys[l], winds[l], expected, expected_diag);
      const StateVector<T> got = lane_of(dydt, l);
      for (int i = 0; i < kStateSize; ++i)
        EXPECT_TRUE(same_bits(got(i), expected(i))) << n << " lane " << l << " i " << i;
      EXPECT_TRUE(same_bits(diag.alpha_c_rad[l], expected_diag.alpha_c_rad)) << n;
      EXPECT_TRUE(same_bits(diag.force_body_n(2)[l], expected_diag.force_body_n(2))) << n;
    }
    EXPECT_EQ(flags, any_flags) << n;
    seen |= flags;
  }
  // The states reached the singularity and the mirrored table.
  EXPECT_NE(seen & step_flag::euler_singularity, 0u);
  EXPECT_NE(seen & step_flag::table_range_left, 0u);
}

TYPED_TEST(LanesTest, PaperModelDerivativesAreEachDropsOwn) {
  using L = TypeParam;
  using T = typename L::Element;
  for (const char* file : {"aeroconical-still-air.json", "flat-circular-still-air.json"}) {
    for (const bool uneven : {false, true}) {
      const LaneDrops<L> d(file, uneven);
      EXPECT_EQ(d.lane_model.canopy().table().uniform()[0], true);
      if (uneven && L::kWidth > 1) {
        EXPECT_EQ(d.lane_model.canopy().table().uniform()[1], false);
      }
      StillAir<T> still[L::kWidth];
      lane_expect_derivatives_match(d, still, StillAir<L>());
      SteadyWind<T> steady[L::kWidth];
      SteadyWind<L> lane_steady;
      for (int l = 0; l < L::kWidth; ++l) {
        steady[l].velocity_earth_m_s = Vector3<T>(T(3) + T(l), T(-2) * T(l), T(0.5));
        for (int i = 0; i < 3; ++i)
          lane_steady.velocity_earth_m_s(i).set(l, steady[l].velocity_earth_m_s(i));
      }
      lane_expect_derivatives_match(d, steady, lane_steady);
    }
  }
}

TYPED_TEST(LanesTest, SinesAndCosinesInLanesAreTheScalarOnesAlsoBeyondTheDirectRange) {
  using L = TypeParam;
  using T = typename L::Element;
  // Every lane in the direct range, then the last lane beyond it (the C
  // library's there, and every other lane still its own direct value).
  for (const T far : {T(0.3), T(2) * trig::sincos_direct_limit<T>}) {
    L x0 = lane_values<L>(2), x1 = lane_values<L>(5), x2 = lane_values<L>(8);
    x2.set(L::kWidth - 1, far);
    L s0, c0, s1, c1, s2, c2;
    trig::sincos3(x0, x1, x2, s0, c0, s1, c1, s2, c2);
    L s, c;
    trig::sincos(x2, s, c);
    for (int l = 0; l < L::kWidth; ++l) {
      T es[3], ec[3];
      trig::sincos3(x0[l], x1[l], x2[l], es[0], ec[0], es[1], ec[1], es[2], ec[2]);
      EXPECT_TRUE(same_bits(s0[l], es[0]) && same_bits(c0[l], ec[0])) << l;
      EXPECT_TRUE(same_bits(s1[l], es[1]) && same_bits(c1[l], ec[1])) << l;
      EXPECT_TRUE(same_bits(s2[l], es[2]) && same_bits(c2[l], ec[2])) << l;
      T one_s, one_c;
      trig::sincos(x2[l], one_s, one_c);
      EXPECT_TRUE(same_bits(s[l], one_s) && same_bits(c[l], one_c)) << l;
    }
  }
  // The incidence, across its octants.
  const L y = abs(lane_values<L>(1)), x = lane_values<L>(4);
  const L a = trig::incidence(y, x);
  for (int l = 0; l < L::kWidth; ++l)
    EXPECT_TRUE(same_bits(a[l], trig::incidence(y[l], x[l]))) << l;
}

TYPED_TEST(LanesTest, PaperModelDropsFlownInLanesAreEachDropFlownAlone) {
  using L = TypeParam;
  using T = typename L::Element;
  constexpr int W = L::kWidth;
  const LaneDrops<L> d("aeroconical-still-air.json");
  const auto& ref = test::lasting_reference<T>("aeroconical-still-air.json");
  LaneModelSystem<L, StillAir<L>> lane_sys{&d.lane_model, {}};
  Abm4Stepper<L, kStateSize> lane_stepper;
  StepPoint<L, kStateSize> lane_point, lane_next;
  LaneModelSystem<T, StillAir<T>> sys[W] = {};
  Abm4Stepper<T, kStateSize> stepper[W];
  StepPoint<T, kStateSize> point[W], next[W];
  for (int l = 0; l < W; ++l) {
    sys[l] = {&d.models[l], {}};
    point[l].y = ref.initial.to_vector();
    point[l].y(state::theta) += T(0.01) * T(l);  // each drop released a little differently
    set_lane(lane_point.y, l, point[l].y);
    EXPECT_EQ(stepper[l].start(sys[l], T(0), point[l].y), 0u);
  }
  EXPECT_EQ(lane_stepper.start(lane_sys, L(T(0)), lane_point.y), 0u);
  const T h = T(0.01);
  for (int n = 0; n < 2000; ++n) {  // 20 s of descent
    const T t = T(n) * h;
    std::uint32_t any_flags = 0;
    for (int l = 0; l < W; ++l) {
      any_flags |= stepper[l].step(sys[l], t, h, point[l], next[l]);
      point[l] = next[l];
    }
    const std::uint32_t flags = lane_stepper.step(lane_sys, L(t), L(h), lane_point, lane_next);
    ASSERT_EQ(flags, any_flags) << n;
    ASSERT_EQ(flags & step_flag::error_mask, 0u) << n;
    lane_point = lane_next;
    for (int l = 0; l < W; ++l) {
      const StateVector<T> y = lane_of(lane_point.y, l);
      for (int i = 0; i < kStateSize; ++i)
        ASSERT_TRUE(same_bits(y(i), point[l].y(i))) << "step " << n << " lane " << l;
    }
  }
  // They fell, and (released differently) apart.
  EXPECT_GT(point[0].y(state::z1) - ref.initial.to_vector()(state::z1), T(50));
  if (W > 1) {
    EXPECT_NE(point[0].y(state::theta), point[W - 1].y(state::theta));
  }
}

TYPED_TEST(LanesTest, DropsThatDifferInWhatLanesShareAreRefusedByName) {
  using L = TypeParam;
  using T = typename L::Element;
  constexpr int W = L::kWidth;
  const auto& ref = test::lasting_reference<T>("aeroconical-still-air.json");
  Parameters<T> params[W];
  for (auto& p : params)
    p = ref.params;
  Parameters<L> packed;
  ASSERT_EQ(pack_lanes(params, packed), Status::ok);
  // A drop in the lanes that is not valid on its own: the packed model
  // refuses it with the field's own status, as that drop's model does.
  params[W - 1].payload.mass_kg = T(-1);
  Model<T, PaperModel> alone;
  const Status own = alone.init(params[W - 1], ref.table);
  EXPECT_NE(own, Status::ok);
  ASSERT_EQ(pack_lanes(params, packed), Status::ok);
  const AeroTableData<T>* views[W];
  for (auto& v : views)
    v = &ref.table;
  AeroTableData<L> table;
  ASSERT_EQ(pack_lanes(views, table), Status::ok);
  Model<L, PaperModel> model;
  EXPECT_EQ(model.init(packed, table), own);
  params[W - 1] = ref.params;
  if (W > 1) {
    // An enumeration that differs between lanes, and tables of two lengths.
    params[W - 1].environment.atmosphere = AtmosphereModel::us1976;
    const Parameters<L> before = packed;
    EXPECT_EQ(pack_lanes(params, packed), Status::lanes_configuration_differs);
    EXPECT_TRUE(same_bits(before.payload.mass_kg[0], packed.payload.mass_kg[0]));
    AeroTableData<T> shorter;
    ASSERT_EQ(shorter.add_point(T(0), T(0), T(0.8), T(0)), Status::ok);
    ASSERT_EQ(shorter.add_point(kPi<T> / T(2), T(0), T(0.3), T(0)), Status::ok);
    views[W - 1] = &shorter;
    EXPECT_EQ(pack_lanes(views, table), Status::lanes_configuration_differs);
  }
}

}  // namespace
