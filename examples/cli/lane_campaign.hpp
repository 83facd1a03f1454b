// Campaign drops flown several at once in the SIMD lanes of one core
// (lib/include/chutedyn/analysis/lane_flight.hpp), each the bits of its own
// run (run_case.hpp). The lane flyers are built for wider registers than the
// baseline's in translation units of their own (lane_flyer.cpp, one object
// per instruction set, its symbols local but the flyer's) and chosen at run
// time by what the CPU has: a machine without them flies every drop alone.
#ifndef CHUTEDYN_EXAMPLES_LANE_CAMPAIGN_HPP
#define CHUTEDYN_EXAMPLES_LANE_CAMPAIGN_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "chutedyn/analysis.hpp"

namespace chutedyn::host {

// One drop as the flyers take it: what run_case gives its simulator.
struct LaneDrop {
  Parameters<double> params{};
  AeroTableData<double> table{};
  InitialState<double> initial{};
  WindMix<double> wind{};
};

// A row of a drop: the state and the diagnostics at it (Simulator::state()
// and diagnostics()).
struct LaneRow {
  StateVector<double> y = StateVector<double>::Zero();
  Diagnostics<double> diag{};
};

// Flies drops[0, width) from t = 0 for `steps` steps of step_s and writes
// the rows of steps 0, every, 2 every, ... to rows[l * per_drop + k]
// (per_drop = steps / every + 1). ok, or the status of the first check or
// step that failed (then the rows are partial: the caller flies the drops
// alone). drop_bytes and row_bytes are sizeof(LaneDrop) and sizeof(LaneRow)
// as the caller compiled them (lanes_configuration_differs if the flyer's
// differ).
using LaneFlyerFunction = Status(const LaneDrop* const* drops, double step_s, std::int64_t steps,
                                 std::int64_t every, LaneRow* rows, std::size_t drop_bytes,
                                 std::size_t row_bytes);
using LaneFlyer = LaneFlyerFunction*;

struct LaneVariant {
  const char* name = "none";  // "avx512", "avx2", or "none"
  int width = 0;              // drops a flight, 0: no lanes
  LaneFlyer fly = nullptr;
};

// The flyers this build has and this CPU runs, widest first.
std::vector<LaneVariant> lane_variants();
// The widest of them (width 0: none).
LaneVariant lane_variant();
// The one named (width 0: this build or this CPU has none of that name).
LaneVariant lane_variant(const std::string& name);

// Whether a campaign may fly the case's drops in lanes: the paper's model
// (flies_the_paper_model), the table, and a wind of steady, profile and
// gust sources (no turbulence, no input wind).
bool lanes_can_fly(const Case& c);

// The drop of case c as the flyers take it, as run_case would build it.
Status make_lane_drop(const Case& c, LaneDrop& out);

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_LANE_CAMPAIGN_HPP
