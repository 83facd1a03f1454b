// Every field of Parameters, walked by one visitor: the checks, the
// snapshot fingerprint, the conversion between scalars, the case-file
// reader and the C API are all driven by model/parameter_list.h through
// for_each_parameter(), so none of them lists the fields again.
//
//   for_each_parameter(visitor, p);          visitor(field, p.member)
//   for_each_parameter(visitor, a, b);       visitor(field, a.member, b.member)
//
// field is a ParameterField (the case-file key, the check and its status);
// the members are passed by reference with their own types (the scalar,
// bool, or an enumeration with EnumInfo).
#ifndef CHUTEDYN_MODEL_PARAMETER_FIELDS_HPP
#define CHUTEDYN_MODEL_PARAMETER_FIELDS_HPP

#include <cmath>
#include <cstddef>
#include <type_traits>

#include "chutedyn/core/status.hpp"
#include "chutedyn/detail/lane_traits.hpp"
#include "chutedyn/model/parameter_list.h"

namespace chutedyn {

enum class ParameterCheck : unsigned char {
  POSITIVE,       // finite and > 0
  NON_NEGATIVE,   // finite and >= 0
  UNIT_INTERVAL,  // in (0, 1]
  FINITE,
  ANY,         // a flag: either value
  ENUMERATOR,  // one of the enumeration's values (EnumInfo)
};

enum class ParameterPresence : unsigned char { REQUIRED, OPTIONAL };

struct ParameterField {
  const char* key;  // the case-file key
  ParameterCheck check;
  Status status;  // of a value that fails the check
  ParameterPresence presence;
};

// For each enumeration among the parameters: how many values it has
// (0 .. count - 1) and their case-file names.
template <class E>
struct EnumInfo;

// Whether one value passes its field's check.
template <typename T>
constexpr bool passes(ParameterCheck check, const T& value) {
  if constexpr (std::is_enum_v<T>) {
    using U = std::underlying_type_t<T>;
    return check != ParameterCheck::ENUMERATOR ||
           static_cast<std::size_t>(static_cast<U>(value)) < EnumInfo<T>::count;
  } else if constexpr (std::is_same_v<T, bool>) {
    (void)check;
    (void)value;
    return true;
  } else {
    switch (check) {
      // In lanes: in every lane.
      case ParameterCheck::POSITIVE:
        return detail::all_finite(value) && detail::every(value > T(0));
      case ParameterCheck::NON_NEGATIVE:
        return detail::all_finite(value) && detail::every(value >= T(0));
      case ParameterCheck::UNIT_INTERVAL:
        return detail::every(value > T(0)) && detail::every(value <= T(1));
      case ParameterCheck::FINITE:
        return detail::all_finite(value);
      case ParameterCheck::ANY:
      case ParameterCheck::ENUMERATOR:
        return true;
    }
    return false;
  }
}

template <class Visitor, class... P>
void for_each_parameter(Visitor&& visitor, P&... params) {
#define CHUTEDYN_DETAIL_VISIT_PARAMETER(path, c_type, c_name, key, check, status, presence)        \
  visitor(ParameterField{key, ParameterCheck::check, Status::status, ParameterPresence::presence}, \
          params.path...);
  CHUTEDYN_PARAMETER_LIST(CHUTEDYN_DETAIL_VISIT_PARAMETER)
#undef CHUTEDYN_DETAIL_VISIT_PARAMETER
}

// The number of fields.
// A term of the sum below, so not in parentheses.
#define CHUTEDYN_DETAIL_COUNT_PARAMETER(...) +1  // NOLINT(bugprone-macro-parentheses)
inline constexpr std::size_t kParameterCount =
    0 CHUTEDYN_PARAMETER_LIST(CHUTEDYN_DETAIL_COUNT_PARAMETER);
#undef CHUTEDYN_DETAIL_COUNT_PARAMETER

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_PARAMETER_FIELDS_HPP
