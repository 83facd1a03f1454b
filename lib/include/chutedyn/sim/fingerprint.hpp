// The fingerprint of a simulator's configuration: what a snapshot must match
// to be restored (sim/snapshot.hpp). FNV-1a over the bytes of every value
// that configures a run: the types (scalar, attitude form, wind source), the
// parameters (every field, model/parameter_list.h), the aerodynamic data's
// values, the wind source's configuration (its configuration() hook, every
// part of a sum), the step and the start time.
//
// Fingerprint is also the archive that configuration() hooks walk: a(value)
// for arithmetic values, enumerations, fixed-size Eigen matrices and arrays.
#ifndef CHUTEDYN_SIM_FINGERPRINT_HPP
#define CHUTEDYN_SIM_FINGERPRINT_HPP

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include <Eigen/Core>

#include "chutedyn/model/parameter_fields.hpp"

namespace chutedyn {

class Fingerprint {
 public:
  template <typename T>
  std::enable_if_t<std::is_arithmetic_v<T> || std::is_enum_v<T>> operator()(const T& value) {
    add_bytes(&value, sizeof(T));
  }
  template <typename S, int R, int C, int O, int MR, int MC>
  void operator()(const Eigen::Matrix<S, R, C, O, MR, MC>& m) {
    for (Eigen::Index i = 0; i < m.size(); ++i)
      (*this)(m.data()[i]);
  }
  template <typename T, std::size_t N>
  void operator()(const T (&array)[N]) {
    for (const T& x : array)
      (*this)(x);
  }
  // Every field of a Parameters (any scalar).
  template <class P>
  void parameters(const P& p) {
    for_each_parameter([&](const ParameterField& /*field*/, const auto& value) { (*this)(value); },
                       p);
  }

  std::uint64_t value() const { return hash_; }

 private:
  void add_bytes(const void* p, std::size_t n) {
    unsigned char bytes[16];
    std::memcpy(bytes, p, n);
    for (std::size_t i = 0; i < n; ++i) {
      hash_ ^= bytes[i];
      hash_ *= 0x100000001B3ull;
    }
  }
  std::uint64_t hash_ = 0xCBF29CE484222325ull;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_SIM_FINGERPRINT_HPP
