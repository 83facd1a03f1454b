// Wind that varies with altitude: a table of (altitude, air velocity) points
// interpolated linearly, the shape a dropsonde sounding gives.
//
// Altitude is h = origin_altitude_m - z1 (Earth z1 points down, so the
// origin of the Earth axes sits origin_altitude_m above the profile's datum,
// usually the ground). Outside the table the end value is held and the
// evaluation reports wind_flag::profile_range_left, so leaving the data is
// visible in the step's flags rather than a silent clamp.
#ifndef CHUTEDYN_WIND_PROFILE_HPP
#define CHUTEDYN_WIND_PROFILE_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "chutedyn/core/status.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/profile.hpp"
#include "chutedyn/wind/flags.hpp"
#include "chutedyn/wind/source.hpp"

namespace chutedyn {

template <typename Scalar, std::size_t Capacity = kWindProfileCapacity>
class WindProfile {
  static_assert(Capacity >= 2 && Capacity <= 1024, "a profile holds 2 to 1024 points");

 public:
  // Appends a point; points must come in strictly increasing altitude.
  Status add_point(Scalar altitude_m, const Vector3<Scalar>& velocity_earth_m_s) {
    if (count_ >= Capacity) return Status::wind_profile_too_long;
    altitude_m_[count_] = altitude_m;
    velocity_[count_] = velocity_earth_m_s;
    ++count_;
    return Status::ok;
  }
  void clear() { count_ = 0; }
  void set_origin_altitude_m(Scalar h0_m) { origin_altitude_m_ = h0_m; }
  Scalar origin_altitude_m() const { return origin_altitude_m_; }
  std::size_t size() const { return count_; }
  // Point i in [0, size()): its altitude (m) and velocity (m/s, Earth axes).
  Scalar point_altitude_m(std::size_t i) const { return altitude_m_[i]; }
  const Vector3<Scalar>& point_velocity_m_s(std::size_t i) const { return velocity_[i]; }

  Status validate() const {
    if (count_ < 2) return Status::wind_profile_too_short;
    if (!std::isfinite(origin_altitude_m_)) return Status::wind_profile_value_not_finite;
    for (std::size_t i = 0; i < count_; ++i) {
      if (!(std::isfinite(altitude_m_[i]) && std::isfinite(velocity_[i].sum())))
        return Status::wind_profile_value_not_finite;
      if (i > 0 && !(altitude_m_[i] > altitude_m_[i - 1]))
        return Status::wind_profile_not_monotonic;
    }
    return Status::ok;
  }

  // Interpolated air velocity at altitude h; flags profile_range_left outside.
  Vector3<Scalar> at_altitude(Scalar h_m, std::uint32_t& flags) const {
    const Scalar lo_h = altitude_m_[0], hi_h = altitude_m_[count_ - 1];
    const bool outside = !(h_m >= lo_h && h_m <= hi_h);
    flags |= outside ? wind_flag::profile_range_left : 0u;
    const Scalar h = h_m < lo_h ? lo_h : (h_m > hi_h ? hi_h : h_m);
    // Fixed number of halvings whatever the data or the point count, so a
    // lookup costs the same every step.
    std::size_t i = 0;
    for (std::size_t stride = kTopStride; stride > 0; stride >>= 1) {
      const std::size_t probe = i + stride;
      i = (probe + 1 < count_ && altitude_m_[probe] <= h) ? probe : i;
    }
    const Scalar span = altitude_m_[i + 1] - altitude_m_[i];
    const Scalar f = (h - altitude_m_[i]) / span;
    return velocity_[i] + f * (velocity_[i + 1] - velocity_[i]);
  }

  Vector3<Scalar> operator()(Scalar /*t_s*/, const Vector3<Scalar>& position_earth_m,
                             std::uint32_t& flags) const {
    return at_altitude(origin_altitude_m_ - position_earth_m.z(), flags);
  }

  template <class Archive>
  void configuration(Archive& a) const {
    a(static_cast<std::uint64_t>(count_));
    a(origin_altitude_m_);
    for (std::size_t i = 0; i < count_; ++i) {
      a(altitude_m_[i]);
      a(velocity_[i]);
    }
  }

 private:
  static constexpr std::size_t top_stride() {
    std::size_t s = 1;
    while (s * 2 < Capacity)
      s *= 2;
    return s;
  }
  static constexpr std::size_t kTopStride = top_stride();

  Scalar altitude_m_[Capacity] = {};
  Vector3<Scalar> velocity_[Capacity] = {};
  Scalar origin_altitude_m_ = 0;
  std::size_t count_ = 0;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_WIND_PROFILE_HPP
