#include "lane_campaign.hpp"

#include "run_case.hpp"

// The flyers this build compiled (examples/CMakeLists.txt defines
// CHUTEDYN_HAVE_LANE_FLYER_AVX512 with its object).
#if defined(CHUTEDYN_HAVE_LANE_FLYER_AVX512)
extern "C" chutedyn::Status chutedyn_fly_lanes_avx512(const chutedyn::host::LaneDrop* const* drops,
                                                      double step_s, std::int64_t steps,
                                                      std::int64_t every,
                                                      chutedyn::host::LaneRow* rows,
                                                      std::size_t drop_bytes,
                                                      std::size_t row_bytes);
#endif

namespace chutedyn::host {

LaneVariant lane_variant() {
  LaneVariant v;
#if defined(CHUTEDYN_HAVE_LANE_FLYER_AVX512)
  // The flyer's object is built with -mavx512f: only where the CPU (and the
  // operating system, which saves the registers) has AVX-512F.
  if (__builtin_cpu_supports("avx512f")) {
    v.name = "avx512";
    v.width = 8;
    v.fly = &chutedyn_fly_lanes_avx512;
  }
#endif
  return v;
}

bool lanes_can_fly(const Case& c) {
  if (!flies_the_paper_model(c) || c.attitude == "quaternion") return false;
  for (const WindSourceSpec& w : c.wind.sources)
    if (w.type == WindType::dryden) return false;
  return true;
}

Status make_lane_drop(const Case& c, LaneDrop& out) {
  out.params = make_parameters<double>(c);
  out.initial = make_initial_state<double>(c);
  Status s = make_table(c, out.table);
  if (s == Status::ok) s = make_wind<double>(c, out.wind);
  return s;
}

}  // namespace chutedyn::host
