// W values of float or double flown as one: several drops in the SIMD lanes
// of one core. Every operation is the element type's operation lane by lane
// (the functions call the element's std:: function per lane), so each lane
// holds the bits its drop has flown alone, on the same target and with the
// same contraction setting. The lanes are a GCC and Clang vector
// (vector_size): arithmetic is the target's vector instructions where it
// has them (2 doubles with SSE2, 8 with AVX-512), the element's one lane
// at a time where it has not.
//
// A comparison gives a LaneMask, which does not convert to bool: code that
// branches on a value does not compile for lanes until it says what a mask
// means there (select, any_lane, all_lanes). No heap, no exceptions.
#ifndef CHUTEDYN_ANALYSIS_LANES_HPP
#define CHUTEDYN_ANALYSIS_LANES_HPP

#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "chutedyn/detail/fused.hpp"
#include "chutedyn/detail/lane_traits.hpp"

namespace chutedyn {

// One bool per lane.
template <int W>
struct LaneMask {
  bool m[W];

  friend LaneMask operator!(const LaneMask& a) {
    LaneMask r;
    for (int i = 0; i < W; ++i)
      r.m[i] = !a.m[i];
    return r;
  }
  friend LaneMask operator&(const LaneMask& a, const LaneMask& b) {
    LaneMask r;
    for (int i = 0; i < W; ++i)
      r.m[i] = a.m[i] && b.m[i];
    return r;
  }
  friend LaneMask operator|(const LaneMask& a, const LaneMask& b) {
    LaneMask r;
    for (int i = 0; i < W; ++i)
      r.m[i] = a.m[i] || b.m[i];
    return r;
  }
};

template <int W>
inline bool any_lane(const LaneMask<W>& a) {
  bool r = false;
  for (int i = 0; i < W; ++i)
    r = r || a.m[i];
  return r;
}
template <int W>
inline bool all_lanes(const LaneMask<W>& a) {
  bool r = true;
  for (int i = 0; i < W; ++i)
    r = r && a.m[i];
  return r;
}

template <typename T, int W>
struct Lanes {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "lanes of float or double");
  static_assert(W >= 1 && (W & (W - 1)) == 0, "a power of two of lanes (a vector's size)");
  using Element = T;
  static constexpr int kWidth = W;
  using Mask = LaneMask<W>;

  // Aligned as T, not as the vector: Eigen's fixed-size storage asks for
  // no more than 16 bytes, and the loads do not need it.
  using Vec [[gnu::vector_size(sizeof(T) * W), gnu::aligned(alignof(T))]] = T;
  Vec v;

  // Uninitialised, like a double.
  Lanes() = default;
  // Every lane x: constants and literals read as they do for T.
  Lanes(T x) {  // implicit: a scalar is every lane's value
    for (int i = 0; i < W; ++i)
      v[i] = x;
  }
  // An integer constant (Scalar(2), Scalar(24)): as T(n).
  template <typename I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
  explicit Lanes(I n) : Lanes(static_cast<T>(n)) {}

  T operator[](int i) const { return v[i]; }
  void set(int i, T x) { v[i] = x; }

  // Lane by lane f(a[i], ...).
  template <class F>
  static Lanes map(F f, const Lanes& a) {
    Lanes r;
    for (int i = 0; i < W; ++i)
      r.v[i] = f(a.v[i]);
    return r;
  }
  template <class F>
  static Lanes map(F f, const Lanes& a, const Lanes& b) {
    Lanes r;
    for (int i = 0; i < W; ++i)
      r.v[i] = f(a.v[i], b.v[i]);
    return r;
  }
  template <class F>
  static Mask test(F f, const Lanes& a, const Lanes& b) {
    Mask r;
    for (int i = 0; i < W; ++i)
      r.m[i] = f(a.v[i], b.v[i]);
    return r;
  }

  friend Lanes operator+(const Lanes& a, const Lanes& b) {
    Lanes r;
    r.v = a.v + b.v;
    return r;
  }
  friend Lanes operator-(const Lanes& a, const Lanes& b) {
    Lanes r;
    r.v = a.v - b.v;
    return r;
  }
  friend Lanes operator*(const Lanes& a, const Lanes& b) {
    Lanes r;
    r.v = a.v * b.v;
    return r;
  }
  friend Lanes operator/(const Lanes& a, const Lanes& b) {
    Lanes r;
    r.v = a.v / b.v;
    return r;
  }
  friend Lanes operator-(const Lanes& a) {
    Lanes r;
    r.v = -a.v;
    return r;
  }
  friend Lanes operator+(const Lanes& a) { return a; }
  Lanes& operator+=(const Lanes& b) { return *this = *this + b; }
  Lanes& operator-=(const Lanes& b) { return *this = *this - b; }
  Lanes& operator*=(const Lanes& b) { return *this = *this * b; }
  Lanes& operator/=(const Lanes& b) { return *this = *this / b; }

  friend Mask operator<(const Lanes& a, const Lanes& b) {
    return test([](T x, T y) { return x < y; }, a, b);
  }
  friend Mask operator<=(const Lanes& a, const Lanes& b) {
    return test([](T x, T y) { return x <= y; }, a, b);
  }
  friend Mask operator>(const Lanes& a, const Lanes& b) {
    return test([](T x, T y) { return x > y; }, a, b);
  }
  friend Mask operator>=(const Lanes& a, const Lanes& b) {
    return test([](T x, T y) { return x >= y; }, a, b);
  }
  friend Mask operator==(const Lanes& a, const Lanes& b) {
    return test([](T x, T y) { return x == y; }, a, b);
  }
  friend Mask operator!=(const Lanes& a, const Lanes& b) {
    return test([](T x, T y) { return x != y; }, a, b);
  }
};

// Lane by lane: m[i] ? a[i] : b[i].
template <typename T, int W>
inline Lanes<T, W> select(const LaneMask<W>& m, const Lanes<T, W>& a, const Lanes<T, W>& b) {
  Lanes<T, W> r;
  for (int i = 0; i < W; ++i)
    r.v[i] = m.m[i] ? a.v[i] : b.v[i];
  return r;
}

// The functions the model calls, found by argument-dependent lookup: each
// the element's std:: function per lane.
template <typename T, int W>
inline Lanes<T, W> sqrt(const Lanes<T, W>& a) {
  return Lanes<T, W>::map([](T x) { return std::sqrt(x); }, a);
}
template <typename T, int W>
inline Lanes<T, W> abs(const Lanes<T, W>& a) {
  return Lanes<T, W>::map([](T x) { return std::abs(x); }, a);
}
template <typename T, int W>
inline Lanes<T, W> sin(const Lanes<T, W>& a) {
  return Lanes<T, W>::map([](T x) { return std::sin(x); }, a);
}
template <typename T, int W>
inline Lanes<T, W> cos(const Lanes<T, W>& a) {
  return Lanes<T, W>::map([](T x) { return std::cos(x); }, a);
}
template <typename T, int W>
inline Lanes<T, W> atan2(const Lanes<T, W>& y, const Lanes<T, W>& x) {
  return Lanes<T, W>::map([](T a, T b) { return std::atan2(a, b); }, y, x);
}
template <typename T, int W>
inline Lanes<T, W> copysign(const Lanes<T, W>& magnitude, const Lanes<T, W>& sign) {
  return Lanes<T, W>::map([](T a, T b) { return std::copysign(a, b); }, magnitude, sign);
}
template <typename T, int W>
inline LaneMask<W> isfinite(const Lanes<T, W>& a) {
  LaneMask<W> r;
  for (int i = 0; i < W; ++i)
    r.m[i] = std::isfinite(a.v[i]);
  return r;
}
// As the element's mul_add (detail/fused.hpp): fused where that fuses.
template <typename T, int W>
inline Lanes<T, W> mul_add(const Lanes<T, W>& a, const Lanes<T, W>& b, const Lanes<T, W>& c) {
  Lanes<T, W> r;
  for (int i = 0; i < W; ++i)
    r.v[i] = mul_add<T>(a.v[i], b.v[i], c.v[i]);
  return r;
}

template <typename T, int W>
inline constexpr bool kFusedMultiplyAdd<Lanes<T, W>> = kFusedMultiplyAdd<T>;

namespace detail {
template <typename T, int W>
struct LaneTraits<Lanes<T, W>> {
  static constexpr bool kLanes = true;
  static constexpr int kWidth = W;
  using Element = T;
  static bool all_finite(const Lanes<T, W>& x) { return all_lanes(isfinite(x)); }
};
}  // namespace detail

}  // namespace chutedyn

namespace Eigen {
// Lanes as an Eigen scalar: a real type that Eigen does not vectorise
// itself (the lane loops are the vectors), W operations per operation.
template <typename T, int W>
struct NumTraits<chutedyn::Lanes<T, W>> : GenericNumTraits<T> {
  using Real = chutedyn::Lanes<T, W>;
  using NonInteger = chutedyn::Lanes<T, W>;
  using Nested = chutedyn::Lanes<T, W>;
  using Literal = chutedyn::Lanes<T, W>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = W,
    AddCost = W,
    MulCost = W
  };
  static Real epsilon() { return Real(NumTraits<T>::epsilon()); }
  static Real dummy_precision() { return Real(NumTraits<T>::dummy_precision()); }
  static Real highest() { return Real(NumTraits<T>::highest()); }
  static Real lowest() { return Real(NumTraits<T>::lowest()); }
  static int digits10() { return NumTraits<T>::digits10(); }
};
}  // namespace Eigen

#endif  // CHUTEDYN_ANALYSIS_LANES_HPP
