// The incidence angle atan2(y, x) for y >= 0, without the C library and
// without branches on the data.
//
// Why: every evaluation of the model needs the canopy's incidence from the
// lateral and axial airspeed. The C library's atan2 branches on its
// arguments (special cases, several reduction intervals) and rounds
// differently from one library to the next; this one uses only + - * / and
// selects, and measured cheaper per step than picolibc's atan2f on the
// Cortex-M4F and glibc's on the host (bench/RESULTS.md).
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
#include <type_traits>

namespace chutedyn::trig {

// atan2(y, x) for y >= 0 (not NaN), in [0, pi]; 0 when both are zero.
template <typename Scalar>
inline Scalar incidence(Scalar y, Scalar x) {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>, "float or double");
  constexpr Scalar pi = static_cast<Scalar>(3.14159265358979323846264338327950288);
  constexpr Scalar quarter_pi = static_cast<Scalar>(0.785398163397448309615660845819875721);
  constexpr Scalar half_pi = static_cast<Scalar>(1.57079632679489661923132169163975144);
  constexpr Scalar tan_eighth_pi = static_cast<Scalar>(0.414213562373095048801688724209698079);
  // Hart et al. 5077: atan t = t P(t^2) / Q(t^2) on |t| <= tan(pi/8).
  constexpr Scalar p4 = Scalar(16.1536412982230228262), p3 = Scalar(268.42548195503973794141),
                   p2 = Scalar(1153.0293515404850115428136),
                   p1 = Scalar(1780.40631643319697105464587),
                   p0 = Scalar(896.78597403663861959987488);
  constexpr Scalar q4 = Scalar(58.95697050844462222791), q3 = Scalar(536.265374031215315104235),
                   q2 = Scalar(1666.7838148816337184521798),
                   q1 = Scalar(2079.33497444540981287275926),
                   q0 = Scalar(896.78597403663861962481162);
  const Scalar ax = std::abs(x);
  const bool steep = y > ax;  // beyond pi/4 from the axis: atan = pi/2 - atan(1/a)
  const Scalar num = steep ? ax : y;
  const Scalar den = steep ? y : ax;
  const Scalar a = den > Scalar(0) ? num / den : Scalar(0);  // [0, 1]
  const bool upper = a > tan_eighth_pi;
  const Scalar t = upper ? (a - Scalar(1)) / (a + Scalar(1)) : a;
  const Scalar t2 = t * t;
  const Scalar p = (((p4 * t2 + p3) * t2 + p2) * t2 + p1) * t2 + p0;
  const Scalar q = ((((t2 + q4) * t2 + q3) * t2 + q2) * t2 + q1) * t2 + q0;
  const Scalar atan_a = (upper ? quarter_pi : Scalar(0)) + t * p / q;
  const Scalar first = steep ? half_pi - atan_a : atan_a;  // atan(y / |x|), [0, pi/2]
  return x < Scalar(0) ? pi - first : first;
}

}  // namespace chutedyn::trig

#endif  // CHUTEDYN_TRIG_HPP
