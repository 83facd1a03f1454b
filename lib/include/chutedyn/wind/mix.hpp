// Sums of wind sources chosen at run time (a case file's "sum"), in fixed
// slots and without the heap.
//
// WindSlots<Source, N> holds up to N sources of one type; WindMixOf<Scalar,
// Slots...> sums every source in its slots, in order, and forwards every
// hook of the contract (wind/source.hpp) to every source in them, so a new
// stateful source type in a mix has its reset, begin_step, end_step, snapshots and
// fingerprint taken care of. WindMix<Scalar> is the library's mix: one
// steady wind, one profile, up to kMaxGusts gusts of each kind and one
// Dryden field.
#ifndef CHUTEDYN_WIND_MIX_HPP
#define CHUTEDYN_WIND_MIX_HPP

#include <cstddef>
#include <cstdint>
#include <tuple>

#include "chutedyn/core/status.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/wind/dryden.hpp"
#include "chutedyn/wind/gusts.hpp"
#include "chutedyn/wind/profile.hpp"
#include "chutedyn/wind/source.hpp"
#include "chutedyn/wind/steady.hpp"
#include "chutedyn/wind/sum.hpp"

namespace chutedyn {

template <class Source, std::size_t N>
class WindSlots {
  static_assert(N >= 1, "a slot holds at least one source");

 public:
  using source_type = Source;
  static constexpr std::size_t capacity = N;

  // Appends a source; wind_sum_full when every slot is taken.
  [[nodiscard]] Status add(const Source& s) {
    if (count_ == N) return Status::wind_sum_full;
    sources_[count_++] = s;
    return Status::ok;
  }
  std::size_t size() const { return count_; }
  Source& operator[](std::size_t i) { return sources_[i]; }
  const Source& operator[](std::size_t i) const { return sources_[i]; }

  template <typename Scalar>
  void add_to(Vector3<Scalar>& sum, Scalar t_s, const Vector3<Scalar>& position,
              std::uint32_t& flags) const {
    for (std::size_t i = 0; i < count_; ++i)
      sum += wind_at(sources_[i], t_s, position, flags);
  }
  template <typename Scalar>
  void add_to_two(Vector3<Scalar>& sum_a, Vector3<Scalar>& sum_b, Scalar t_s,
                  const Vector3<Scalar>& a, const Vector3<Scalar>& b, std::uint32_t& flags) const {
    for (std::size_t i = 0; i < count_; ++i)
      detail::add_at_two(sources_[i], t_s, a, b, sum_a, sum_b, flags);
  }
  [[nodiscard]] Status validate() const {
    for (std::size_t i = 0; i < count_; ++i) {
      const Status s = wind_validate(sources_[i]);
      if (s != Status::ok) return s;
    }
    return Status::ok;
  }
  void reset() {
    for (std::size_t i = 0; i < count_; ++i)
      wind_reset(sources_[i]);
  }
  template <typename Scalar>
  std::uint32_t begin_step(Scalar t_s, Scalar step_s, const WindStepContext<Scalar>& context) {
    std::uint32_t flags = 0;
    for (std::size_t i = 0; i < count_; ++i)
      flags |= wind_begin_step(sources_[i], t_s, step_s, context);
    return flags;
  }
  void end_step(bool step_succeeded) {
    for (std::size_t i = 0; i < count_; ++i)
      wind_end_step(sources_[i], step_succeeded);
  }
  // Every slot, used or not, so that a snapshot's size does not depend on
  // how the mix is filled (the configuration tells which are used).
  template <class Archive>
  void serialize_state(Archive& a) {
    for (Source& s : sources_)
      wind_serialize_state(s, a);
  }
  template <class Archive>
  void configuration(Archive& a) const {
    a(static_cast<std::uint64_t>(count_));
    for (std::size_t i = 0; i < count_; ++i)
      wind_configuration(sources_[i], a);
  }

 private:
  Source sources_[N];
  std::size_t count_ = 0;
};

template <typename Scalar, class... Slots>
class WindMixOf {
 public:
  Vector3<Scalar> operator()(Scalar t_s, const Vector3<Scalar>& position,
                             std::uint32_t& flags) const {
    Vector3<Scalar> sum = Vector3<Scalar>::Zero();
    std::apply([&](const auto&... s) { (s.add_to(sum, t_s, position, flags), ...); }, slots_);
    return sum;
  }
  // Each point's sum in the same order as operator()'s; a source uniform
  // in space evaluated once for both.
  void at_two(Scalar t_s, const Vector3<Scalar>& a, const Vector3<Scalar>& b,
              Vector3<Scalar>& wind_a, Vector3<Scalar>& wind_b, std::uint32_t& flags) const {
    wind_a.setZero();
    wind_b.setZero();
    std::apply([&](const auto&... s) { (s.add_to_two(wind_a, wind_b, t_s, a, b, flags), ...); },
               slots_);
  }
  [[nodiscard]] Status validate() const {
    Status result = Status::ok;
    std::apply(
        [&](const auto&... s) { ((result = result == Status::ok ? s.validate() : result), ...); },
        slots_);
    return result;
  }
  void reset() {
    std::apply([](auto&... s) { (s.reset(), ...); }, slots_);
  }
  std::uint32_t begin_step(Scalar t_s, Scalar step_s, const WindStepContext<Scalar>& context) {
    std::uint32_t flags = 0;
    std::apply([&](auto&... s) { ((flags |= s.begin_step(t_s, step_s, context)), ...); }, slots_);
    return flags;
  }
  void end_step(bool step_succeeded) {
    std::apply([&](auto&... s) { (s.end_step(step_succeeded), ...); }, slots_);
  }
  template <class Archive>
  void serialize_state(Archive& a) {
    std::apply([&](auto&... s) { (s.serialize_state(a), ...); }, slots_);
  }
  template <class Archive>
  void configuration(Archive& a) const {
    std::apply([&](const auto&... s) { (s.configuration(a), ...); }, slots_);
  }

  // The I-th slot.
  template <std::size_t I>
  auto& slot() {
    return std::get<I>(slots_);
  }
  template <std::size_t I>
  const auto& slot() const {
    return std::get<I>(slots_);
  }

 private:
  std::tuple<Slots...> slots_;
};

// The most gusts of each kind in a WindMix.
inline constexpr std::size_t kWindMixMaxGusts = 4;

template <typename Scalar>
class WindMix
    : public WindMixOf<Scalar, WindSlots<SteadyWind<Scalar>, 1>, WindSlots<WindProfile<Scalar>, 1>,
                       WindSlots<HalfSineGust<Scalar>, kWindMixMaxGusts>,
                       WindSlots<OneMinusCosineGust<Scalar>, kWindMixMaxGusts>,
                       WindSlots<DrydenTurbulence<Scalar>, 1>> {
 public:
  static constexpr std::size_t kMaxGusts = kWindMixMaxGusts;  // of each kind

  // A steady wind adds to the one already there.
  void add_steady(const Vector3<Scalar>& velocity_earth_m_s) {
    auto& steady = this->template slot<0>();
    if (steady.size() == 0) (void)steady.add(SteadyWind<Scalar>{});
    steady[0].velocity_earth_m_s += velocity_earth_m_s;
  }
  [[nodiscard]] Status set_profile(const WindProfile<Scalar>& profile) {
    return this->template slot<1>().add(profile);
  }
  [[nodiscard]] Status add_half_sine_gust(const HalfSineGust<Scalar>& g) {
    return this->template slot<2>().add(g);
  }
  [[nodiscard]] Status add_one_minus_cosine_gust(const OneMinusCosineGust<Scalar>& g) {
    return this->template slot<3>().add(g);
  }
  [[nodiscard]] Status set_dryden(const DrydenTurbulence<Scalar>& d) {
    return this->template slot<4>().add(d);
  }

  bool has_dryden() const { return this->template slot<4>().size() != 0; }
  const DrydenTurbulence<Scalar>& dryden() const { return this->template slot<4>()[0]; }
};

}  // namespace chutedyn

#endif  // CHUTEDYN_WIND_MIX_HPP
