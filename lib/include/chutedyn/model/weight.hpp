// The weight stage (MODEL.md section 4): gravity acts on canopy and payload
// at their mass centre (the included and apparent air have no weight),
//   g_b = g C_eb^T (0, 0, 1) = g (-st, sf ct, cf ct)   (C_eb's last row),
//   F_g = (m_c + m_p) g_b,   moment about C: A3 (-g_b,y, g_b,x, 0).
#ifndef CHUTEDYN_MODEL_WEIGHT_HPP
#define CHUTEDYN_MODEL_WEIGHT_HPP

#include "chutedyn/math/types.hpp"
#include "chutedyn/model/kinematics.hpp"
#include "chutedyn/model/mass_properties.hpp"
#include "chutedyn/model/parameters.hpp"

namespace chutedyn {

template <typename Scalar>
struct WeightLoad {
  Scalar mass_kg;                // m_c + m_p, the mass that has weight
  Vector3<Scalar> gravity_m_s2;  // g_b, gravity in body axes
  Vector3<Scalar> moment_n_m;    // about C
};

template <typename Scalar>
class Weight {
 public:
  Status init(const Parameters<Scalar>& p, const MassProperties<Scalar>& mass) {
    g_ = p.environment.gravity_m_s2;
    m_ = mass.body_mass_kg;
    a3_ = mass.A3;
    return Status::ok;
  }
  WeightLoad<Scalar> load(const BodyFrame<Scalar>& f) const {
    const Vector3<Scalar> g_b(g_ * f.c20, g_ * f.c21, g_ * f.c22);
    return {m_, g_b, Vector3<Scalar>(-a3_ * g_b.y(), a3_ * g_b.x(), Scalar(0))};
  }

 private:
  Scalar g_ = 0, m_ = 0, a3_ = 0;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_WEIGHT_HPP
