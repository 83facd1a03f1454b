// The trigonometry of the right-hand side, without the C library and
// without branches on the data: the incidence angle atan2(y, x) for y >= 0,
// and sin and cos of one angle together.
//
// Why: every evaluation of the model needs the canopy's incidence from the
// lateral and axial airspeed. The C library's atan2 branches on its
// arguments (special cases, several reduction intervals) and rounds
// differently from one library to the next; this one uses only + - * / and
// selects, so it rounds alike everywhere and costs the same for every
// argument (its cost against the C library's: bench/TARGETS.md).
//
// a = min(y, |x|) / max(y, |x|) in [0, 1], reduced to |t| <= tan(pi/8) by
// atan a = pi/4 + atan((a-1)/(a+1)) above tan(pi/8), then the rational
// approximation 5077 of Hart et al., "Computer Approximations" (Wiley 1968;
// 19.6 digits on that interval), and the octant by selects. Within 3 ulp of
// the exact value (tests/trig_test.cpp; the reductions and pi - a,
// pi/2 - a each round once).
#ifndef CHUTEDYN_TRIG_HPP
#define CHUTEDYN_TRIG_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "chutedyn/detail/fused.hpp"
#include "chutedyn/detail/lane_traits.hpp"
#include "chutedyn/detail/sincos_table.hpp"

namespace chutedyn::trig {

// atan2(y, x) for y >= 0 (not NaN), in [0, pi]; 0 when both are zero. In
// lanes (analysis/lanes.hpp), lane by lane the same operations.
template <typename Scalar>
inline Scalar incidence(Scalar y, Scalar x) {
  using E = typename chutedyn::detail::LaneTraits<Scalar>::Element;
  static_assert(std::is_same_v<E, float> || std::is_same_v<E, double>, "float or double");
  const Scalar pi(static_cast<E>(3.14159265358979323846264338327950288));
  const Scalar quarter_pi(static_cast<E>(0.785398163397448309615660845819875721));
  const Scalar half_pi(static_cast<E>(1.57079632679489661923132169163975144));
  const Scalar tan_eighth_pi(static_cast<E>(0.414213562373095048801688724209698079));
  // Hart et al. 5077: atan t = t P(t^2) / Q(t^2) on |t| <= tan(pi/8).
  const Scalar p4(E(16.1536412982230228262)), p3(E(268.42548195503973794141)),
      p2(E(1153.0293515404850115428136)), p1(E(1780.40631643319697105464587)),
      p0(E(896.78597403663861959987488));
  const Scalar q4(E(58.95697050844462222791)), q3(E(536.265374031215315104235)),
      q2(E(1666.7838148816337184521798)), q1(E(2079.33497444540981287275926)),
      q0(E(896.78597403663861962481162));
  using std::abs;
  const Scalar ax = abs(x);
  const MaskOf<Scalar> steep = y > ax;  // beyond pi/4 from the axis: atan = pi/2 - atan(1/a)
  const Scalar num = choose(steep, ax, y);
  const Scalar den = choose(steep, y, ax);
  const Scalar a = choose_lazy(
      den > Scalar(0), [&] { return num / den; }, [] { return Scalar(0); });  // [0, 1]
  const MaskOf<Scalar> upper = a > tan_eighth_pi;
  const Scalar t = choose_lazy(
      upper, [&] { return (a - Scalar(1)) / (a + Scalar(1)); }, [&] { return a; });
  const Scalar t2 = t * t;
  const Scalar p = mul_add(mul_add(mul_add(mul_add(p4, t2, p3), t2, p2), t2, p1), t2, p0);
  const Scalar q = mul_add(mul_add(mul_add(mul_add(t2 + q4, t2, q3), t2, q2), t2, q1), t2, q0);
  const Scalar atan_a = choose(upper, quarter_pi, Scalar(0)) + t * p / q;
  const Scalar first = choose(steep, half_pi - atan_a, atan_a);  // atan(y / |x|), [0, pi/2]
  return choose(x < Scalar(0), pi - first, first);
}

// Largest |x| that sincos() reduces itself: below it k (the multiple of
// pi/32) has at most 16 (float) or 24 (double) bits, so k times each of the
// two leading parts of pi/32 is exact. Beyond it (1024 turns in float)
// sincos() hands over to the C library: the only branch, and never taken in
// a descent.
template <typename Scalar>
inline constexpr Scalar sincos_direct_limit = std::is_same_v<Scalar, float> ? Scalar(6400)
                                                                            : Scalar(1.6e6);

namespace detail {
// Beyond the direct range (and NaN): the C library's, out of line so that
// sincos() itself stays small enough to be inlined into the model.
// The pair comes back by value (in registers), so that the caller's
// variables need no address and can stay out of memory.
template <typename Scalar>
struct SinCos {
  Scalar sin_x, cos_x;
};
template <typename Scalar>
[[gnu::noinline, gnu::cold]] SinCos<Scalar> sincos_library(Scalar x) {
  return {std::sin(x), std::cos(x)};
}
}  // namespace detail

// sin x and cos x of one angle, sharing the reduction.
//
// Why: each evaluation needs the sines and cosines of the three Euler
// angles. picolibc computes sinf and cosf in separate calls, each with its
// own reduction, and glibc picks FMA variants at run time; this uses + - *
// (mul_add, detail/fused.hpp), one conversion and two
// table loads, so a run gives the same bits on every target that fuses
// alike (lib/CMakeLists.txt).
//
// x = k pi/32 + r, with k the nearest integer of x 32/pi (by adding and
// subtracting 1.5 2^mantissa_bits, which rounds to nearest) and r computed
// Cody-Waite style with pi/32 in three parts, the first two short enough
// that k times them is exact (float: 8 and 8 bits; double: 29 and 29), so
// |r| <= pi/64 (0.0491). Then, with sin and cos of j pi/32, j = k mod 64,
// from the table (detail/sincos_table.hpp):
//   sin x = S + (S (cos r - 1) + C sin r),  cos x = C + (C (cos r - 1) - S sin r),
// the table's value plus a small correction. sin r and cos r - 1 by short
// polynomials in r^2, Horner form (below: float sin r to r^3, cos r - 1 to
// r^4; double to r^7 and r^8), each within a quarter ulp on |r| <= pi/64.
// Why the table: the polynomials over pi/64 are half as long as over pi/4
// (a reduction by pi/2), and a table entry replaces the quadrant's
// selects; it costs 512 bytes (float) or 1 KiB (double) of read-only data. Within 2.2 ulp of
// the exact value for |x| <= pi/4 and within one epsilon absolute beyond,
// over the direct range (tests/trig_test.cpp).
namespace detail {
// sincos() within the direct range, |x| <= sincos_direct_limit (in lanes:
// every lane's |x|; the table entries are then gathered lane by lane).
template <typename Scalar>
inline void sincos_direct(Scalar x, Scalar& sin_x, Scalar& cos_x) {
  using E = typename chutedyn::detail::LaneTraits<Scalar>::Element;
  static_assert(std::is_same_v<E, float> || std::is_same_v<E, double>, "float or double");
  constexpr bool is_float = std::is_same_v<E, float>;
  const Scalar thirty_two_over_pi(static_cast<E>(10.18591635788130148920856));
  const Scalar round_magic(is_float ? E(12582912.0) : E(6755399441055744.0));
  const Scalar part1(is_float ? E(0.09814453125) : E(0.09817477036267518997192383));
  const Scalar part2(is_float ? E(3.02791595458984375e-5) : E(6.200584880614035121482175e-11));
  const Scalar part3(is_float ? E(-3.998486519662947102915496e-8)
                              : E(-7.610657361233728630531471e-20));
  const Scalar k = mul_add(x, thirty_two_over_pi, round_magic) - round_magic;
  // k part1 and k part2 are exact, and so are the first two differences.
  const Scalar r = mul_add(-k, part3, (x - k * part1) - k * part2);
  const Scalar r2 = r * r;
  Scalar sp, cm;  // sin r = r + r^3 sp(r^2); cm = cos r - 1
  if constexpr (is_float) {
    // sp: one coefficient, fitted for the least largest relative error of
    // sin r on |r| <= 0.04912 (8.3e-9, 0.14 ulp); cos r - 1: Taylor's
    // -r^2/2 + r^4/24 (remainder 2e-11).
    sp = Scalar(E(-0.16665001213550568));
    cm = r2 * mul_add(r2, Scalar(E(1.0 / 24)), Scalar(E(-0.5)));
  } else {
    // sp: a Chebyshev fit in r^2 on |r| <= 0.04912 (mpmath chebyfit), sin r
    // within 2.9e-18 relative (0.03 ulp), a term shorter than Taylor's;
    // cos r - 1: Taylor's to r^8 (remainder 2.7e-20; the fit a term
    // shorter, 2.6e-17, made sincos 2.26 ulp off near zero).
    sp = mul_add(r2,
                 mul_add(r2, Scalar(E(-0.0001984027252196466967344571)),
                         Scalar(E(0.00833333332430974722980623))),
                 Scalar(E(-0.166666666666665457119388)));
    cm = r2 * mul_add(r2,
                      mul_add(r2, mul_add(r2, Scalar(E(1.0 / 40320)), Scalar(E(-1.0 / 720))),
                              Scalar(E(1.0 / 24))),
                      Scalar(E(-0.5)));
  }
  const Scalar sin_r = mul_add(r * r2, sp, r);
  // k fits the conversion (|k| < 2^17); its two's complement modulo 64 is
  // j's index also for negative k.
  Scalar table_sin, table_cos;
  if constexpr (chutedyn::detail::LaneTraits<Scalar>::kLanes) {
    using L = chutedyn::detail::LaneTraits<Scalar>;
    table_sin = table_cos = k;
    for (int l = 0; l < L::kWidth; ++l) {
      const auto j = static_cast<std::uint32_t>(static_cast<std::int32_t>(L::get(k, l))) & 63u;
      L::set(table_sin, l, detail::SincosTable<E>::value[j][0]);
      L::set(table_cos, l, detail::SincosTable<E>::value[j][1]);
    }
  } else {
    const auto j = static_cast<std::uint32_t>(static_cast<std::int32_t>(k)) & 63u;
    const Scalar* entry = detail::SincosTable<Scalar>::value[j];
    table_sin = entry[0];
    table_cos = entry[1];
  }
  sin_x = table_sin + mul_add(table_sin, cm, table_cos * sin_r);
  cos_x = table_cos + mul_add(table_cos, cm, -(table_sin * sin_r));
}

// In lanes: every lane's.
template <typename Scalar>
bool in_sincos_direct_range(Scalar x) {
  using E = typename chutedyn::detail::LaneTraits<Scalar>::Element;
  using std::abs;
  return chutedyn::detail::every(abs(x) <= Scalar(sincos_direct_limit<E>));  // false for NaN
}
}  // namespace detail

template <typename Scalar>
inline void sincos(Scalar x, Scalar& sin_x, Scalar& cos_x) {
  if (detail::in_sincos_direct_range(x)) {
    detail::sincos_direct(x, sin_x, cos_x);
  } else if constexpr (chutedyn::detail::LaneTraits<Scalar>::kLanes) {
    // A lane beyond the direct range: each lane as it would be alone.
    using L = chutedyn::detail::LaneTraits<Scalar>;
    for (int l = 0; l < L::kWidth; ++l) {
      typename L::Element s_l, c_l;
      sincos(L::get(x, l), s_l, c_l);
      L::set(sin_x, l, s_l);
      L::set(cos_x, l, c_l);
    }
  } else {
    const detail::SinCos<Scalar> r = detail::sincos_library(x);
    sin_x = r.sin_x;
    cos_x = r.cos_x;
  }
}

// Three angles at once, each result bit for bit sincos()'s: one test of the
// range for the three, without a branch between the tests (the model's
// Euler angles, which are almost always all in the direct range).
template <typename Scalar>
inline void sincos3(Scalar x0, Scalar x1, Scalar x2, Scalar& s0, Scalar& c0, Scalar& s1, Scalar& c1,
                    Scalar& s2, Scalar& c2) {
  // As integers, so that all three are tested (no branch after each).
  const unsigned direct = static_cast<unsigned>(detail::in_sincos_direct_range(x0)) &
                          static_cast<unsigned>(detail::in_sincos_direct_range(x1)) &
                          static_cast<unsigned>(detail::in_sincos_direct_range(x2));
  if (direct != 0u) {
    detail::sincos_direct(x0, s0, c0);
    detail::sincos_direct(x1, s1, c1);
    detail::sincos_direct(x2, s2, c2);
  } else {
    sincos(x0, s0, c0);
    sincos(x1, s1, c1);
    sincos(x2, s2, c2);
  }
}

}  // namespace chutedyn::trig

#endif  // CHUTEDYN_TRIG_HPP
