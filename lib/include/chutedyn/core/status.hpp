// Status codes: the outcome of every operation of the core that can fail.
//
// The core never throws: an operation that can fail returns a Status that
// names the problem (the field, with its case-file key, or the cause), and
// status_name() gives that as text. The values, names and texts come from
// one list, core/status_list.h, which the C API (c_api.h) shares.
#ifndef CHUTEDYN_CORE_STATUS_HPP
#define CHUTEDYN_CORE_STATUS_HPP

#include <cstdint>

#include "chutedyn/core/status_list.h"

namespace chutedyn {

// [[nodiscard]]: a function returning a Status warns when its result is
// ignored.
enum class [[nodiscard]] Status : std::uint8_t{
#define CHUTEDYN_DETAIL_STATUS_ENUMERATOR(c_name, name, value, text) name = (value),
    CHUTEDYN_STATUS_LIST(CHUTEDYN_DETAIL_STATUS_ENUMERATOR)
#undef CHUTEDYN_DETAIL_STATUS_ENUMERATOR
};

namespace detail {
#define CHUTEDYN_DETAIL_STATUS_VALUE(c_name, name, value, text) value,
inline constexpr unsigned kStatusValues[] = {CHUTEDYN_STATUS_LIST(CHUTEDYN_DETAIL_STATUS_VALUE)};
#undef CHUTEDYN_DETAIL_STATUS_VALUE
constexpr bool status_values_are_consecutive() {
  unsigned expected = 0;
  for (unsigned v : kStatusValues)
    if (v != expected++) return false;
  return true;
}
}  // namespace detail
static_assert(detail::status_values_are_consecutive(),
              "core/status_list.h: values must be 0, 1, 2, ... in order");

// One past the last Status value (for tables and the C API's checks).
inline constexpr unsigned kStatusCount = sizeof(detail::kStatusValues) / sizeof(unsigned);

// The status's text; never null ("unknown status" for a value outside the list).
constexpr const char* status_name(Status s) {
  switch (s) {
#define CHUTEDYN_DETAIL_STATUS_TEXT(c_name, name, value, text) \
  case Status::name:                                           \
    return text;
    CHUTEDYN_STATUS_LIST(CHUTEDYN_DETAIL_STATUS_TEXT)
#undef CHUTEDYN_DETAIL_STATUS_TEXT
  }
  return "unknown status";
}

}  // namespace chutedyn

#endif  // CHUTEDYN_CORE_STATUS_HPP
