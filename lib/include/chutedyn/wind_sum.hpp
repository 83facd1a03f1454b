// Sums of wind sources.
//
// WindSum<A, B, ...> is the compile-time sum: each part is held by value and
// called statically; begin_step, reset, validate and flags are passed to the
// parts that have them. WindMix is the sum chosen at run time (the case
// file's "sum"), with fixed slots and no heap: one steady wind, one profile,
// up to kMaxGusts gusts of each kind and one Dryden field.
#ifndef CHUTEDYN_WIND_SUM_HPP
#define CHUTEDYN_WIND_SUM_HPP

#include <cstddef>
#include <cstdint>
#include <tuple>
#include <utility>

#include "chutedyn/dryden.hpp"
#include "chutedyn/gusts.hpp"
#include "chutedyn/snapshot.hpp"
#include "chutedyn/status.hpp"
#include "chutedyn/types.hpp"
#include "chutedyn/wind.hpp"
#include "chutedyn/wind_profile.hpp"

namespace chutedyn {

template <typename Scalar, class... Parts>
class WindSum {
 public:
  WindSum() = default;
  explicit WindSum(const Parts&... parts) : parts_(parts...) {}

  Vector3<Scalar> operator()(Scalar t_s, const Vector3<Scalar>& position,
                             std::uint32_t& flags) const {
    Vector3<Scalar> sum = Vector3<Scalar>::Zero();
    std::apply([&](const auto&... p) { ((sum += wind_at(p, t_s, position, flags)), ...); }, parts_);
    return sum;
  }
  Status validate() const {
    Status result = Status::ok;
    std::apply(
        [&](const auto&... p) {
          ((result = result == Status::ok ? wind_validate(p) : result), ...);
        },
        parts_);
    return result;
  }
  void reset() {
    std::apply([](auto&... p) { (wind_reset(p), ...); }, parts_);
  }
  std::uint32_t begin_step(Scalar t_s, Scalar step_s, const WindStepContext<Scalar>& context) {
    std::uint32_t flags = 0;
    std::apply([&](auto&... p) { ((flags |= wind_begin_step(p, t_s, step_s, context)), ...); },
               parts_);
    return flags;
  }

  template <class Archive>
  void serialize_state(Archive& a) {
    std::apply([&](auto&... p) { (wind_serialize_state(p, a), ...); }, parts_);
  }

  template <std::size_t I>
  auto& part() {
    return std::get<I>(parts_);
  }
  template <std::size_t I>
  const auto& part() const {
    return std::get<I>(parts_);
  }

 private:
  std::tuple<Parts...> parts_{};
};

template <typename Scalar>
class WindMix {
 public:
  static constexpr std::size_t kMaxGusts = 4;

  // A steady wind adds to the one already there.
  void add_steady(const Vector3<Scalar>& velocity_earth_m_s) { steady_ += velocity_earth_m_s; }
  Status set_profile(const WindProfile<Scalar>& profile) {
    if (has_profile_) return Status::wind_sum_full;
    profile_ = profile;
    has_profile_ = true;
    return Status::ok;
  }
  Status add_half_sine_gust(const HalfSineGust<Scalar>& g) {
    if (half_sine_count_ == kMaxGusts) return Status::wind_sum_full;
    half_sine_[half_sine_count_++] = g;
    return Status::ok;
  }
  Status add_one_minus_cosine_gust(const OneMinusCosineGust<Scalar>& g) {
    if (one_minus_cosine_count_ == kMaxGusts) return Status::wind_sum_full;
    one_minus_cosine_[one_minus_cosine_count_++] = g;
    return Status::ok;
  }
  Status set_dryden(const DrydenTurbulence<Scalar>& d) {
    if (has_dryden_) return Status::wind_sum_full;
    dryden_ = d;
    has_dryden_ = true;
    return Status::ok;
  }

  Vector3<Scalar> operator()(Scalar t_s, const Vector3<Scalar>& position,
                             std::uint32_t& flags) const {
    Vector3<Scalar> sum = steady_;
    if (has_profile_) sum += profile_(t_s, position, flags);
    for (std::size_t i = 0; i < half_sine_count_; ++i)
      sum += half_sine_[i](t_s, position);
    for (std::size_t i = 0; i < one_minus_cosine_count_; ++i)
      sum += one_minus_cosine_[i](t_s, position);
    if (has_dryden_) sum += dryden_(t_s, position);
    return sum;
  }

  Status validate() const {
    if (!std::isfinite(steady_.sum())) return Status::wind_parameter_invalid;
    if (has_profile_) {
      const Status s = profile_.validate();
      if (s != Status::ok) return s;
    }
    for (std::size_t i = 0; i < half_sine_count_; ++i) {
      const Status s = half_sine_[i].validate();
      if (s != Status::ok) return s;
    }
    for (std::size_t i = 0; i < one_minus_cosine_count_; ++i) {
      const Status s = one_minus_cosine_[i].validate();
      if (s != Status::ok) return s;
    }
    return has_dryden_ ? dryden_.validate() : Status::ok;
  }
  void reset() {
    if (has_dryden_) dryden_.reset();
  }
  std::uint32_t begin_step(Scalar t_s, Scalar step_s, const WindStepContext<Scalar>& context) {
    return has_dryden_ ? dryden_.begin_step(t_s, step_s, context) : 0u;
  }

  // Only the turbulence has state; walked whether present or not, so the
  // snapshot's size does not depend on the configuration.
  template <class Archive>
  void serialize_state(Archive& a) {
    dryden_.serialize_state(a);
  }

  bool has_dryden() const { return has_dryden_; }
  const DrydenTurbulence<Scalar>& dryden() const { return dryden_; }

 private:
  Vector3<Scalar> steady_ = Vector3<Scalar>::Zero();
  bool has_profile_ = false;
  WindProfile<Scalar> profile_{};
  HalfSineGust<Scalar> half_sine_[kMaxGusts] = {};
  std::size_t half_sine_count_ = 0;
  OneMinusCosineGust<Scalar> one_minus_cosine_[kMaxGusts] = {};
  std::size_t one_minus_cosine_count_ = 0;
  bool has_dryden_ = false;
  DrydenTurbulence<Scalar> dryden_{};
};

}  // namespace chutedyn

#endif  // CHUTEDYN_WIND_SUM_HPP
