// The winds of W drops flown in lanes (analysis/lanes.hpp): a wind source
// of Lanes<T, W> whose lane l is, bit for bit, what drop l's own WindMix<T>
// gives at lane l's time and position.
//
// The mix's sources are added in the mix's order (steady, profile, the
// half-sine gusts, the 1-cosine gusts), each as wind/mix.hpp adds it. The
// sources uniform in space (the steady wind and the gusts) are evaluated
// once for every lane when every drop's are configured alike and every
// lane's time is the same (a campaign's drops: one cosine a time, not W),
// else lane by lane. The profile is interpolated in lanes, each lane's
// segment found by the profile's own rule (the last point at or below the
// altitude); drops whose profiles differ in their values fly together,
// drops whose profiles differ in their number of points do not.
//
// A mix with turbulence (Dryden: a state advanced per step) is not flown in
// lanes: init() refuses it, and drops whose mixes differ in what they hold,
// with Status::lanes_configuration_differs. No heap, no exceptions.
#ifndef CHUTEDYN_ANALYSIS_LANE_WIND_HPP
#define CHUTEDYN_ANALYSIS_LANE_WIND_HPP

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>

#include "chutedyn/analysis/lanes.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/detail/configuration_archive.hpp"
#include "chutedyn/detail/lane_traits.hpp"
#include "chutedyn/detail/segment_search.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/wind/flags.hpp"
#include "chutedyn/wind/mix.hpp"

namespace chutedyn {

namespace detail {
// The bytes a source's configuration() walks, for comparing two sources
// exactly (a hash, the fingerprint's, could collide). Beyond its room it
// stops and says so (then nothing is equal).
class ConfigurationBytes : public ConfigurationArchive<ConfigurationBytes> {
 public:
  bool operator==(const ConfigurationBytes& o) const {
    return !full_ && !o.full_ && size_ == o.size_ && std::memcmp(bytes_, o.bytes_, size_) == 0;
  }

 private:
  friend class ConfigurationArchive<ConfigurationBytes>;
  void add_bytes(const void* p, std::size_t n) {
    if (size_ + n > sizeof bytes_) {
      full_ = true;
      return;
    }
    std::memcpy(bytes_ + size_, p, n);
    size_ += n;
  }

  unsigned char bytes_[1024] = {};
  std::size_t size_ = 0;
  bool full_ = false;
};
}  // namespace detail

template <typename T, int W>
class LaneWindMix {
 public:
  using L = Lanes<T, W>;
  static constexpr std::size_t kProfileCapacity = kWindProfileCapacity;

  // Drop l's wind is *drops[l], which must outlive this source, unchanged.
  // Each is validated as the simulator validates its wind (its own status);
  // lanes_configuration_differs for a null drop, a mix with turbulence, or
  // drops with different numbers of sources of a kind or of profile points.
  [[nodiscard]] Status init(const WindMix<T>* const (&drops)[W]) {
    for (int l = 0; l < W; ++l) {
      if (drops[l] == nullptr || drops[l]->has_dryden()) return Status::lanes_configuration_differs;
      const Status s = drops[l]->validate();
      if (s != Status::ok) return s;
      if (!same_counts(*drops[l], *drops[0])) return Status::lanes_configuration_differs;
    }
    bool shared = true;
    for (int l = 1; l < W; ++l)
      shared = shared && uniform_bytes(*drops[l]) == uniform_bytes(*drops[0]);
    const auto& profiles = drops[0]->template slot<1>();
    std::size_t count = 0;
    if (profiles.size() != 0) count = profiles[0].size();
    for (int l = 0; l < W; ++l) {
      drops_[l] = drops[l];
      if (count == 0) continue;
      const WindProfile<T>& p = drops[l]->template slot<1>()[0];
      origin_m_.set(l, p.origin_altitude_m());
      for (std::size_t i = 0; i < count; ++i) {
        altitude_m_[i].set(l, p.point_altitude_m(i));
        for (int c = 0; c < 3; ++c)
          velocity_m_s_[i](c).set(l, p.point_velocity_m_s(i)(c));
      }
    }
    profile_points_ = count;
    shared_uniform_ = shared;
    initialised_ = true;
    return Status::ok;
  }

  [[nodiscard]] Status validate() const {
    return initialised_ ? Status::ok : Status::lanes_configuration_differs;
  }

  // The wind at two points of each lane at each lane's time (wind/source.hpp).
  void at_two(const L& t_s, const Vector3<L>& a, const Vector3<L>& b, Vector3<L>& wind_a,
              Vector3<L>& wind_b, std::uint32_t& flags) const {
    const Vector3<L>* const at[2] = {&a, &b};
    Vector3<L>* const sums[2] = {&wind_a, &wind_b};
    mix_at(t_s, at, sums, flags);
  }
  // The wind at one point of each lane.
  Vector3<L> operator()(const L& t_s, const Vector3<L>& position, std::uint32_t& flags) const {
    Vector3<L> wind;
    const Vector3<L>* const at[1] = {&position};
    Vector3<L>* const sums[1] = {&wind};
    mix_at(t_s, at, sums, flags);
    return wind;
  }

  // True if the sources uniform in space are evaluated once for all lanes.
  bool shares_uniform_sources() const { return shared_uniform_; }

 private:
  static bool same_counts(const WindMix<T>& x, const WindMix<T>& y) {
    const auto& px = x.template slot<1>();
    const auto& py = y.template slot<1>();
    return x.template slot<0>().size() == y.template slot<0>().size() && px.size() == py.size() &&
           (px.size() == 0 || px[0].size() == py[0].size()) &&
           x.template slot<2>().size() == y.template slot<2>().size() &&
           x.template slot<3>().size() == y.template slot<3>().size();
  }
  static detail::ConfigurationBytes uniform_bytes(const WindMix<T>& m) {
    detail::ConfigurationBytes bytes;
    m.template slot<0>().configuration(bytes);
    m.template slot<2>().configuration(bytes);
    m.template slot<3>().configuration(bytes);
    return bytes;
  }

  // The mix's sums at N points of each lane (N is 1 or 2: at_two's two),
  // sums[i] at at[i], in the mix's order (steady, profile, half-sine gusts,
  // 1-cosine gusts).
  template <std::size_t N>
  void mix_at(const L& t_s, const Vector3<L>* const (&at)[N], Vector3<L>* const (&sums)[N],
              std::uint32_t& flags) const {
    for (std::size_t i = 0; i < N; ++i)
      sums[i]->setZero();
    const bool shared = shared_uniform_ && all_lanes(t_s == L(t_s[0]));
    add_uniform<0>(sums, t_s, shared, flags);
    if (profile_points_ != 0) add_profile(at, sums, flags, std::make_index_sequence<N>{});
    add_uniform<2>(sums, t_s, shared, flags);
    add_uniform<3>(sums, t_s, shared, flags);
  }

  // The profile's wind added at each point, one statement a point (a pack
  // expansion, not a loop: the points' walks are then interleaved by the
  // compiler, which bench/RESULTS.md's "A campaign's drops in lanes"
  // measured as the faster form).
  template <std::size_t N, std::size_t... I>
  void add_profile(const Vector3<L>* const (&at)[N], Vector3<L>* const (&sums)[N],
                   std::uint32_t& flags, std::index_sequence<I...>) const {
    ((*sums[I] += profile_at(origin_m_ - at[I]->z(), flags)), ...);
  }

  // Slot I's sources (uniform in space), each added to every sum as the
  // mix adds it: at lane 0's time for every lane when shared.
  template <std::size_t I, std::size_t N>
  void add_uniform(Vector3<L>* const (&sums)[N], const L& t_s, bool shared,
                   std::uint32_t& flags) const {
    const auto& slot0 = drops_[0]->template slot<I>();
    const Vector3<T> nowhere = Vector3<T>::Zero();
    for (std::size_t k = 0; k < slot0.size(); ++k) {
      Vector3<L> v = Vector3<L>::Zero();
      if (shared) {
        const Vector3<T> x = wind_at(slot0[k], t_s[0], nowhere, flags);
        for (int c = 0; c < 3; ++c)
          v(c) = L(x(c));
      } else {
        for (int l = 0; l < W; ++l) {
          const Vector3<T> x = wind_at(drops_[l]->template slot<I>()[k], t_s[l], nowhere, flags);
          for (int c = 0; c < 3; ++c)
            v(c).set(l, x(c));
        }
      }
      for (std::size_t i = 0; i < N; ++i)
        *sums[i] += v;
    }
  }

  // WindProfile::at_altitude in lanes. Its segment in each lane is the
  // last point at or below h short of the top one (the profile's search
  // finds the same: its altitudes rise strictly, validated). A short profile
  // walks its points in lanes, each one taken where it is at or below h; a
  // long one searches and gathers lane by lane. Either way the segment's
  // values are read, not computed: the interpolation is the profile's.
  Vector3<L> profile_at(const L& h_m, std::uint32_t& flags) const {
    const std::size_t n = profile_points_;
    const L lo = altitude_m_[0], hi = altitude_m_[n - 1];
    flags |= detail::flag_if(!((h_m >= lo) & (h_m <= hi)), wind_flag::profile_range_left);
    const L h = choose(h_m < lo, lo, choose(h_m > hi, hi, h_m));
    L below = altitude_m_[0], above = altitude_m_[1];
    Vector3<L> v_below = velocity_m_s_[0], v_above = velocity_m_s_[1];
    if (n <= kWalkedPoints) {
      for (std::size_t k = 1; k + 1 < n; ++k) {
        const auto at_or_below = altitude_m_[k] <= h;
        below = choose(at_or_below, altitude_m_[k], below);
        above = choose(at_or_below, altitude_m_[k + 1], above);
        for (int c = 0; c < 3; ++c) {
          v_below(c) = choose(at_or_below, velocity_m_s_[k](c), v_below(c));
          v_above(c) = choose(at_or_below, velocity_m_s_[k + 1](c), v_above(c));
        }
      }
    } else {
      for (int l = 0; l < W; ++l) {
        const std::size_t i = detail::segment_index_of_lane(altitude_m_, n, h[l], l);
        below.set(l, altitude_m_[i][l]);
        above.set(l, altitude_m_[i + 1][l]);
        for (int c = 0; c < 3; ++c) {
          v_below(c).set(l, velocity_m_s_[i](c)[l]);
          v_above(c).set(l, velocity_m_s_[i + 1](c)[l]);
        }
      }
    }
    const L span = above - below;
    const L f = (h - below) / span;
    return v_below + f * (v_above - v_below);
  }

  // Profiles of up to this many points are walked in lanes (above).
  static constexpr std::size_t kWalkedPoints = 16;

  const WindMix<T>* drops_[W] = {};
  L altitude_m_[kProfileCapacity] = {};
  Vector3<L> velocity_m_s_[kProfileCapacity] = {};
  L origin_m_ = L(T(0));
  std::size_t profile_points_ = 0;
  bool shared_uniform_ = false;
  bool initialised_ = false;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_ANALYSIS_LANE_WIND_HPP
