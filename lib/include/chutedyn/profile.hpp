// Compile-time configuration of the core (ETL-style profile).
//
// Every setting can be overridden by defining the macro before the first
// chutedyn include, or on the command line (the CMake option CHUTEDYN_SCALAR
// sets CHUTEDYN_DEFAULT_SCALAR on the chutedyn::chutedyn target).
#ifndef CHUTEDYN_PROFILE_HPP
#define CHUTEDYN_PROFILE_HPP

#include <cstddef>

// Scalar used by chutedyn::Real. Every class is a template on its scalar, so
// float and double can also be used side by side; this only picks the default.
#ifndef CHUTEDYN_DEFAULT_SCALAR
#define CHUTEDYN_DEFAULT_SCALAR double
#endif

// Maximum number of points of an aerodynamic table (the paper uses 19).
// Storage is fixed: a table costs 7 * CHUTEDYN_TABLE_CAPACITY scalars.
#ifndef CHUTEDYN_TABLE_CAPACITY
#define CHUTEDYN_TABLE_CAPACITY 32
#endif

// Maximum number of altitude points of a wind profile (a dropsonde sounding
// thinned to the levels that matter). A profile costs 4 * this scalars.
#ifndef CHUTEDYN_WIND_PROFILE_CAPACITY
#define CHUTEDYN_WIND_PROFILE_CAPACITY 64
#endif

namespace chutedyn {

using Real = CHUTEDYN_DEFAULT_SCALAR;

inline constexpr std::size_t kTableCapacity = CHUTEDYN_TABLE_CAPACITY;
static_assert(kTableCapacity >= 19, "the paper's 19-point tables must fit");
static_assert(kTableCapacity <= 1024, "table capacity is searched in at most 10 halvings");
inline constexpr std::size_t kWindProfileCapacity = CHUTEDYN_WIND_PROFILE_CAPACITY;
static_assert(kWindProfileCapacity >= 2 && kWindProfileCapacity <= 1024,
              "a wind profile holds 2 to 1024 points");

}  // namespace chutedyn

#endif  // CHUTEDYN_PROFILE_HPP
