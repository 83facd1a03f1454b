// The payload-loads stage (MODEL.md section 4): drag with a constant
// coefficient at (0, 0, l), no lift,
//   F_p = -(rho / 2) |v_p| v_p CDp Sp,   moment about C: l (-F_p,y, F_p,x, 0).
#ifndef CHUTEDYN_MODEL_PAYLOAD_LOADS_HPP
#define CHUTEDYN_MODEL_PAYLOAD_LOADS_HPP

#include <cmath>

#include "chutedyn/detail/fused.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/model/loads.hpp"
#include "chutedyn/model/parameters.hpp"

namespace chutedyn {

template <typename Scalar>
class PayloadLoads {
 public:
  Status init(const Parameters<Scalar>& p) {
    l_ = p.payload.distance_m;
    return Status::ok;
  }
  // rel_p: the payload relative to the air (AirData); half_rho_cdp_sp:
  // rho CDp Sp / 2 at its altitude (DensityFactors).
  Loads<Scalar> loads(const Vector3<Scalar>& rel_p, Scalar half_rho_cdp_sp) const {
    using std::sqrt;
    const Scalar speed_p =
        sqrt(mul_add(rel_p.z(), rel_p.z(), mul_add(rel_p.y(), rel_p.y(), rel_p.x() * rel_p.x())));
    const Vector3<Scalar> f = (-half_rho_cdp_sp * speed_p) * rel_p;
    return {f, Vector3<Scalar>(-l_ * f.y(), l_ * f.x(), Scalar(0))};
  }

 private:
  Scalar l_ = 0;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_PAYLOAD_LOADS_HPP
