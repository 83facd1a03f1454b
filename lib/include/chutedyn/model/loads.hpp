// A force and its moment about the canopy centroid C, in body axes: what
// each load stage of the right-hand side gives.
#ifndef CHUTEDYN_MODEL_LOADS_HPP
#define CHUTEDYN_MODEL_LOADS_HPP

#include "chutedyn/math/types.hpp"

namespace chutedyn {

template <typename Scalar>
struct Loads {
  Vector3<Scalar> force_n;     // (X, Y, Z)
  Vector3<Scalar> moment_n_m;  // (L, M, N) about C
};

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_LOADS_HPP
