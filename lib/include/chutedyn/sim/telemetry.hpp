// The telemetry frame: everything a flight computer logs or a trainer draws
// after a step, in one standard-layout, trivially copyable struct of fixed
// size (plain arrays, no Eigen types), so it can be memcpy'd into a log, a
// queue or a message. Its fields are sim/telemetry_list.h's, which the C
// API's chutedyn_telemetry has too: the two have the same layout.
#ifndef CHUTEDYN_SIM_TELEMETRY_HPP
#define CHUTEDYN_SIM_TELEMETRY_HPP

#include <cstdint>
#include <type_traits>

#include "chutedyn/sim/telemetry_list.h"

namespace chutedyn {

namespace detail {
template <typename Scalar>
struct TelemetryTypes {
  using U64 = std::uint64_t;
  using F64 = double;
  using REAL = Scalar;
  using U32 = std::uint32_t;
};
}  // namespace detail

template <typename Scalar>
struct Telemetry {
#define CHUTEDYN_DETAIL_TELEMETRY_FIELD(type, name, extent) \
  typename detail::TelemetryTypes<Scalar>::type name extent;
  CHUTEDYN_TELEMETRY_LIST(CHUTEDYN_DETAIL_TELEMETRY_FIELD)
#undef CHUTEDYN_DETAIL_TELEMETRY_FIELD
};

static_assert(std::is_standard_layout<Telemetry<float>>::value, "telemetry is plain data");
static_assert(std::is_trivially_copyable<Telemetry<float>>::value, "telemetry is plain data");
static_assert(std::is_standard_layout<Telemetry<double>>::value, "telemetry is plain data");
static_assert(std::is_trivially_copyable<Telemetry<double>>::value, "telemetry is plain data");
// Count and time (16 bytes), 24 scalars, two 32-bit words: no padding for
// either scalar.
static_assert(sizeof(Telemetry<float>) == 16 + 24 * 4 + 8, "telemetry<float> is 120 bytes");
static_assert(sizeof(Telemetry<double>) == 16 + 24 * 8 + 8, "telemetry<double> is 216 bytes");

}  // namespace chutedyn

#endif  // CHUTEDYN_SIM_TELEMETRY_HPP
