// WindSum<Scalar, A, B, ...>: the compile-time sum of wind sources. Each
// part is held by value and called statically; every hook of the contract
// (wind/source.hpp) is forwarded to every part that has it.
#ifndef CHUTEDYN_WIND_SUM_HPP
#define CHUTEDYN_WIND_SUM_HPP

#include <cstddef>
#include <cstdint>
#include <tuple>

#include "chutedyn/core/status.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/wind/source.hpp"

namespace chutedyn {

namespace detail {
// The first failing part's status, in order; ok when none fails.
template <class... Parts>
Status validate_parts(const Parts&... parts) {
  Status result = Status::ok;
  ((result = result == Status::ok ? wind_validate(parts) : result), ...);
  return result;
}
}  // namespace detail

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
  // Each point's sum in the same order as operator()'s; a part uniform in
  // space evaluated once for both.
  void at_two(Scalar t_s, const Vector3<Scalar>& a, const Vector3<Scalar>& b,
              Vector3<Scalar>& wind_a, Vector3<Scalar>& wind_b, std::uint32_t& flags) const {
    wind_a.setZero();
    wind_b.setZero();
    std::apply(
        [&](const auto&... p) { ((detail::add_at_two(p, t_s, a, b, wind_a, wind_b, flags)), ...); },
        parts_);
  }
  [[nodiscard]] Status validate() const {
    return std::apply([](const auto&... p) { return detail::validate_parts(p...); }, parts_);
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
  void end_step(bool step_succeeded) {
    std::apply([&](auto&... p) { (wind_end_step(p, step_succeeded), ...); }, parts_);
  }
  template <class Archive>
  void serialize_state(Archive& a) {
    std::apply([&](auto&... p) { (wind_serialize_state(p, a), ...); }, parts_);
  }
  template <class Archive>
  void configuration(Archive& a) const {
    std::apply([&](const auto&... p) { (wind_configuration(p, a), ...); }, parts_);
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

}  // namespace chutedyn

#endif  // CHUTEDYN_WIND_SUM_HPP
