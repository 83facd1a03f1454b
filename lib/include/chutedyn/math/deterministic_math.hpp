// exp, log and the sine and cosine of a fraction of a turn from + - * / and
// sqrt only, with a fixed number of operations.
//
// Why: the turbulence generator must give the same numbers from the same
// seed on every platform and C library. The C library's exp and log differ
// in the last bit between implementations (glibc even picks FMA variants at
// run time), while IEEE 754 rounds + - * / and sqrt exactly everywhere.
// These agree with the C library to a few units in the last place (tested),
// which is all the random process needs; they are not meant as general
// replacements. The series coefficients are constant expressions in the
// scalar itself (1 / n computed by the compiler with IEEE rounding, which
// is the same everywhere), so no division is left at run time. The
// guarantee holds when the compiler does not contract a * b + c into a fused
// multiply-add: the chutedyn::chutedyn CMake target passes -ffp-contract=off
// (GCC contracts by default in C++ where the FPU has FMA, as on Cortex-M4F).
#ifndef CHUTEDYN_DETERMINISTIC_MATH_HPP
#define CHUTEDYN_DETERMINISTIC_MATH_HPP

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace chutedyn::det {

namespace detail {
template <typename Scalar>
constexpr bool is_float = std::is_same_v<Scalar, float>;

// Terms so that the first term left out is below the scalar's epsilon:
// log: |z| < 0.172, z^(2k) < 0.0295^k; exp: |r| <= ln2/2, r^n / n!;
// sin, cos: |x| <= pi/4, x^n / n!.
template <typename Scalar>
inline constexpr int kLogTerms = is_float<Scalar> ? 6 : 12;
template <typename Scalar>
inline constexpr int kExpTerms = is_float<Scalar> ? 8 : 14;
template <typename Scalar>
inline constexpr int kTrigTerms = is_float<Scalar> ? 6 : 10;

// The IEEE bit layout of the scalar, for exact scaling by powers of two
// without a library call (frexp and ldexp are calls into libm).
template <typename Scalar>
struct Bits;
template <>
struct Bits<float> {
  using Int = std::uint32_t;
  static constexpr int mantissa_bits = 23, bias = 127, max_exponent = 127;
};
template <>
struct Bits<double> {
  using Int = std::uint64_t;
  static constexpr int mantissa_bits = 52, bias = 1023, max_exponent = 1023;
};

// x = m 2^e with m in [0.5, 1), for positive normal x (all this file needs).
template <typename Scalar>
Scalar split_exponent(Scalar x, int& e) {
  using B = Bits<Scalar>;
  typename B::Int i;
  std::memcpy(&i, &x, sizeof i);
  const int biased = static_cast<int>(i >> B::mantissa_bits);  // sign bit is 0
  e = biased - (B::bias - 1);
  i = (i & ((typename B::Int(1) << B::mantissa_bits) - 1u)) |
      (static_cast<typename B::Int>(B::bias - 1) << B::mantissa_bits);
  Scalar m;
  std::memcpy(&m, &i, sizeof m);
  return m;
}

// 2^k for k in the normal range (-bias < k <= max_exponent).
template <typename Scalar>
Scalar power_of_two(int k) {
  using B = Bits<Scalar>;
  const typename B::Int i = static_cast<typename B::Int>(k + B::bias) << B::mantissa_bits;
  Scalar p;
  std::memcpy(&p, &i, sizeof p);
  return p;
}

template <typename Scalar, int N>
constexpr std::array<Scalar, N> odd_reciprocals() {  // 1 / (2k + 1)
  std::array<Scalar, N> a{};
  for (int k = 0; k < N; ++k)
    a[static_cast<std::size_t>(k)] = Scalar(1) / static_cast<Scalar>(2 * k + 1);
  return a;
}
template <typename Scalar, int N>
constexpr std::array<Scalar, N + 1> reciprocals() {  // 1 / n, n = 1..N (index n)
  std::array<Scalar, N + 1> a{};
  for (int n = 1; n <= N; ++n)
    a[static_cast<std::size_t>(n)] = Scalar(1) / static_cast<Scalar>(n);
  return a;
}
template <typename Scalar, int N>
constexpr std::array<Scalar, N + 1> reciprocal_pairs() {  // 1 / (n (n + 1)), n = 1..N
  std::array<Scalar, N + 1> a{};
  for (int n = 1; n <= N; ++n)
    a[static_cast<std::size_t>(n)] = Scalar(1) / static_cast<Scalar>(n * (n + 1));
  return a;
}
}  // namespace detail

template <typename Scalar>
inline constexpr Scalar kLn2 = Scalar(0.693147180559945309417232121458176568L);

// Natural logarithm of x > 0 (normal numbers). x = m 2^e with m in
// [sqrt(1/2), sqrt(2)), then ln m = 2 atanh(z), z = (m - 1) / (m + 1),
// |z| < 0.172, summed as an odd series.
template <typename Scalar>
Scalar log(Scalar x) {
  constexpr int n = detail::kLogTerms<Scalar>;
  constexpr auto c = detail::odd_reciprocals<Scalar, n>();
  int e = 0;
  Scalar m = detail::split_exponent(x, e);  // exact: m in [0.5, 1)
  if (m < Scalar(0.70710678118654752440L)) {
    m = m * Scalar(2);
    e -= 1;
  }
  const Scalar z = (m - Scalar(1)) / (m + Scalar(1));
  const Scalar z2 = z * z;
  Scalar sum = Scalar(0);
  for (int k = n - 1; k >= 0; --k)
    sum = sum * z2 + c[static_cast<std::size_t>(k)];
  return Scalar(2) * z * sum + static_cast<Scalar>(e) * kLn2<Scalar>;
}

// e^x for x whose result is a normal number (float: -87 < x < 88; double:
// -708 < x < 709): x = k ln2 + r, |r| <= ln2 / 2 (nearly), e^r by its
// Taylor series, then scaled by 2^k exactly.
template <typename Scalar>
Scalar exp(Scalar x) {
  constexpr int n = detail::kExpTerms<Scalar>;
  constexpr auto inv = detail::reciprocals<Scalar, n>();
  const Scalar scaled = x * (Scalar(1) / kLn2<Scalar>);
  // Round to nearest by truncating away from zero: no libm floor call.
  const int ki = static_cast<int>(scaled + (scaled < Scalar(0) ? Scalar(-0.5) : Scalar(0.5)));
  const Scalar k = static_cast<Scalar>(ki);
  // ln 2 split in a high part with few bits and the rest, so k * hi is exact.
  const Scalar hi = Scalar(0.693145751953125);  // 16 bits
  const Scalar lo = Scalar(1.42860682030941723212e-6L);
  const Scalar r = (x - k * hi) - k * lo;
  Scalar sum = Scalar(1);
  for (int j = n; j >= 1; --j)
    sum = Scalar(1) + sum * r * inv[static_cast<std::size_t>(j)];
  // sum is in [0.7, 1.5]: k - 1 keeps 2^k normal at the bottom of the range.
  return (sum * Scalar(2)) * detail::power_of_two<Scalar>(ki - 1);
}

// cos and sin of 2 pi u for u in [0, 1): the quadrant comes exactly from u,
// so the reduction loses nothing.
template <typename Scalar>
void sincos_turn(Scalar u, Scalar& sin_out, Scalar& cos_out) {
  constexpr int n = detail::kTrigTerms<Scalar>;
  constexpr auto pair = detail::reciprocal_pairs<Scalar, 2 * n + 1>();
  // Nearest quarter turn (u >= 0, so truncation is floor).
  const Scalar q = static_cast<Scalar>(static_cast<int>(u * Scalar(4) + Scalar(0.5)));
  const Scalar f = u - q * Scalar(0.25);                                // in [-1/8, 1/8]: exact
  const Scalar x = f * Scalar(6.28318530717958647692528676655900577L);  // |x| <= pi/4
  const Scalar x2 = x * x;
  Scalar s = Scalar(1), c = Scalar(1);
  // sin x = x (1 - x^2/(2 3) (1 - x^2/(4 5) (...))), cos x = 1 - x^2/(1 2) (1 - ...)
  for (int k = n - 1; k >= 1; --k) {
    s = Scalar(1) - s * x2 * pair[static_cast<std::size_t>(2 * k)];
    c = Scalar(1) - c * x2 * pair[static_cast<std::size_t>(2 * k - 1)];
  }
  s = x * s;
  const int quadrant = static_cast<int>(q) & 3;
  switch (quadrant) {
    case 0:
      sin_out = s;
      cos_out = c;
      break;
    case 1:
      sin_out = c;
      cos_out = -s;
      break;
    case 2:
      sin_out = -s;
      cos_out = -c;
      break;
    default:
      sin_out = -c;
      cos_out = s;
      break;
  }
}

}  // namespace chutedyn::det

#endif  // CHUTEDYN_DETERMINISTIC_MATH_HPP
