// W drops as one model's worth of lanes (analysis/lanes.hpp): their
// parameters and tables packed lane by lane, and a state vector's lanes
// read and written. A model initialised from packed drops holds in lane l
// what drop l's own model holds, and its derivatives in lane l are drop
// l's (tests/lanes_test.cpp).
//
// Every lane shares the choices that select code rather than values: the
// enumerations and switches of the parameters and the table's length.
// Drops that differ in one are refused (Status::lanes_configuration_differs,
// nothing written): fly them in different lanes' groups.
#ifndef CHUTEDYN_ANALYSIS_LANE_DROPS_HPP
#define CHUTEDYN_ANALYSIS_LANE_DROPS_HPP

#include <cstddef>
#include <type_traits>

#include <Eigen/Core>

#include "chutedyn/aero/table.hpp"
#include "chutedyn/analysis/lanes.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/model/parameter_fields.hpp"
#include "chutedyn/model/parameters.hpp"

namespace chutedyn {

// Lane l of out is drops[l], for every parameter field. The parameters are
// not validated here (a model's init validates each lane).
template <typename T, int W>
[[nodiscard]] Status pack_lanes(const Parameters<T> (&drops)[W], Parameters<Lanes<T, W>>& out) {
  bool shared_agree = true;
  Parameters<Lanes<T, W>> packed;
  for (int l = 0; l < W; ++l) {
    for_each_parameter(
        [&](const ParameterField& /*field*/, auto& lanes, const auto& value) {
          using V = std::decay_t<decltype(value)>;
          if constexpr (std::is_same_v<V, T>) {
            lanes.set(l, value);
          } else {
            if (l == 0) lanes = value;
            shared_agree = shared_agree && lanes == value;
          }
        },
        packed, drops[l]);
  }
  if (!shared_agree) return Status::lanes_configuration_differs;
  out = packed;
  return Status::ok;
}

// Lane l of out is *drops[l]'s table, built point by point through
// add_point (so its derived coefficients are each drop's bits). The tables
// must have the same number of points; each is validated when a model
// takes the packed table.
template <typename T, int W>
[[nodiscard]] Status pack_lanes(const AeroTableData<T>* const (&drops)[W],
                                AeroTableData<Lanes<T, W>>& out) {
  for (int l = 0; l < W; ++l)
    if (drops[l] == nullptr || drops[l]->count != drops[0]->count ||
        drops[l]->count > kTableCapacity)
      return Status::lanes_configuration_differs;
  AeroTableData<Lanes<T, W>> packed;
  for (std::size_t i = 0; i < drops[0]->count; ++i) {
    Lanes<T, W> alpha(T(0)), cl(T(0)), cd(T(0)), cm(T(0));
    for (int l = 0; l < W; ++l) {
      alpha.set(l, drops[l]->alpha_rad[i]);
      cl.set(l, drops[l]->cl[i]);
      cd.set(l, drops[l]->cd[i]);
      cm.set(l, drops[l]->cm_apex[i]);
    }
    const Status s = packed.add_point(alpha, cl, cd, cm);
    if (s != Status::ok) return s;
  }
  out = packed;
  return Status::ok;
}

// Lane l of a vector of lanes, and the same written.
template <typename T, int W, int N>
Eigen::Matrix<T, N, 1> lane_of(const Eigen::Matrix<Lanes<T, W>, N, 1>& v, int lane) {
  Eigen::Matrix<T, N, 1> r;
  for (int i = 0; i < N; ++i)
    r(i) = v(i)[lane];
  return r;
}
template <typename T, int W, int N>
void set_lane(Eigen::Matrix<Lanes<T, W>, N, 1>& v, int lane, const Eigen::Matrix<T, N, 1>& x) {
  for (int i = 0; i < N; ++i)
    v(i).set(lane, x(i));
}

}  // namespace chutedyn

#endif  // CHUTEDYN_ANALYSIS_LANE_DROPS_HPP
