// The archive that configuration() hooks walk (a wind source's, the
// aerodynamic data's): a(value) for arithmetic values, enumerations,
// fixed-size Eigen matrices and arrays, each reduced to its bytes in order.
// What becomes of the bytes is the derived class's add_bytes(p, n) (n at
// most 16): the fingerprint hashes them (sim/fingerprint.hpp), the lanes
// compare them exactly (analysis/lane_wind.hpp). No heap, no exceptions.
#ifndef CHUTEDYN_DETAIL_CONFIGURATION_ARCHIVE_HPP
#define CHUTEDYN_DETAIL_CONFIGURATION_ARCHIVE_HPP

#include <cstddef>
#include <type_traits>

#include <Eigen/Core>

namespace chutedyn::detail {

template <class Derived>
class ConfigurationArchive {
 public:
  template <typename T>
  std::enable_if_t<std::is_arithmetic_v<T> || std::is_enum_v<T>> operator()(const T& value) {
    static_assert(sizeof(T) <= 16, "add_bytes takes at most 16 bytes");
    static_cast<Derived&>(*this).add_bytes(&value, sizeof(T));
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
};

}  // namespace chutedyn::detail

#endif  // CHUTEDYN_DETAIL_CONFIGURATION_ARCHIVE_HPP
