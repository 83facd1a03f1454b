// Lanes (analysis/lanes.hpp): W drops flown as one value hold, lane by lane,
// the bits of each drop flown alone: every operation, and the steppers
// (integrate/abm4.hpp, integrate/rk4.hpp) stepping a system in lanes.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "chutedyn/analysis/lanes.hpp"
#include "chutedyn/integrate/abm4.hpp"
#include "chutedyn/integrate/rk4.hpp"

namespace {
using namespace chutedyn;

template <class T>
bool lane_same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

template <class L>
class LanesTest : public ::testing::Test {};
using LaneTypes =
    ::testing::Types<Lanes<double, 4>, Lanes<double, 8>, Lanes<float, 8>, Lanes<float, 1>>;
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
    EXPECT_TRUE(lane_same_bits(sum[i], T(x + y))) << i;
    EXPECT_TRUE(lane_same_bits(difference[i], T(x - y))) << i;
    EXPECT_TRUE(lane_same_bits(product[i], T(x * y))) << i;
    EXPECT_TRUE(lane_same_bits(quotient[i], T(x / y))) << i;
    EXPECT_TRUE(lane_same_bits(negated[i], T(-x))) << i;
    EXPECT_TRUE(lane_same_bits(fused[i], mul_add<T>(x, y, z))) << i;
    EXPECT_TRUE(lane_same_bits(root[i], T(std::sqrt(std::abs(x))))) << i;
    EXPECT_TRUE(lane_same_bits(sine[i], T(std::sin(x)))) << i;
    EXPECT_TRUE(lane_same_bits(cosine[i], T(std::cos(y)))) << i;
    EXPECT_TRUE(lane_same_bits(angle[i], T(std::atan2(x, y)))) << i;
    EXPECT_TRUE(lane_same_bits(signed_magnitude[i], T(std::copysign(x, y)))) << i;
    EXPECT_TRUE(lane_same_bits(accumulated[i], T((((x + y) * z) - x) / y))) << i;
    EXPECT_EQ(less.m[i], x < y) << i;
    EXPECT_EQ(greater_equal.m[i], x >= y) << i;
    EXPECT_EQ(equal.m[i], x == y) << i;
    EXPECT_TRUE(lane_same_bits(chosen[i], x < y ? x : y)) << i;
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
    EXPECT_EQ(finite.m[i], i != bad) << i;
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
        EXPECT_TRUE(lane_same_bits(lane_point.y(j)[lane], point[i].y(j))) << n << " " << i;
        EXPECT_TRUE(lane_same_bits(lane_point.compensation(j)[lane], point[i].compensation(j)))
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

}  // namespace
