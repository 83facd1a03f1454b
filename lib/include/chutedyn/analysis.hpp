// chutedyn's offline analysis, beside the flight umbrella (chutedyn.hpp,
// which it includes): the linear stability of steady descents, the
// paper's variable-step mode and several drops flown in the lanes of one
// value (analysis/lanes.hpp). Still no heap and no exceptions, but more
// stack and time than a flight loop gives (lib/docs/stability.md).
#ifndef CHUTEDYN_ANALYSIS_HPP
#define CHUTEDYN_ANALYSIS_HPP

#include "chutedyn/chutedyn.hpp"

#include "chutedyn/analysis/eigen_small.hpp"
#include "chutedyn/analysis/lane_drops.hpp"
#include "chutedyn/analysis/lane_flight.hpp"
#include "chutedyn/analysis/lane_wind.hpp"
#include "chutedyn/analysis/lanes.hpp"
#include "chutedyn/analysis/stability.hpp"
#include "chutedyn/analysis/variable_step.hpp"

#endif  // CHUTEDYN_ANALYSIS_HPP
