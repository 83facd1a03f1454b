#include "lane_campaign.hpp"

#include "run_case.hpp"

// The flyers this build compiled (examples/CMakeLists.txt defines
// CHUTEDYN_HAVE_LANE_FLYER_NAME with each object).
#if defined(CHUTEDYN_HAVE_LANE_FLYER_AVX512)
extern "C" chutedyn::host::LaneFlyerFunction chutedyn_fly_lanes_avx512;
#endif
#if defined(CHUTEDYN_HAVE_LANE_FLYER_AVX2)
extern "C" chutedyn::host::LaneFlyerFunction chutedyn_fly_lanes_avx2;
#endif

namespace chutedyn::host {

std::vector<LaneVariant> lane_variants() {
  std::vector<LaneVariant> v;
  // Each flyer's object is built for its instruction set (and FMA, which
  // Eigen asks for there, unused: the flyers do not fuse): only where the
  // CPU (and the operating system, which saves the registers) has them.
#if defined(CHUTEDYN_HAVE_LANE_FLYER_AVX512)
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma"))
    v.push_back({"avx512", 8, &chutedyn_fly_lanes_avx512});
#endif
#if defined(CHUTEDYN_HAVE_LANE_FLYER_AVX2)
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    v.push_back({"avx2", 4, &chutedyn_fly_lanes_avx2});
#endif
  return v;
}

LaneVariant lane_variant() {
  const std::vector<LaneVariant> v = lane_variants();
  return v.empty() ? LaneVariant{} : v.front();
}

LaneVariant lane_variant(const std::string& name) {
  for (const LaneVariant& v : lane_variants())
    if (name == v.name) return v;
  return LaneVariant{};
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
