// A lane flyer (lane_campaign.hpp), compiled once per instruction set with
// CHUTEDYN_LANE_WIDTH drops a flight and the flyer's C name
// CHUTEDYN_LANE_FLYER (examples/CMakeLists.txt). Everything else this unit
// defines (the core's templates for its lanes, Eigen's, the standard
// library's) is made local to its object after compiling, so that no other
// unit of the program links to code built for registers its CPU may lack.
#include <cstddef>
#include <cstdint>
#include <memory>

#include "lane_campaign.hpp"

#if !defined(CHUTEDYN_LANE_WIDTH) || !defined(CHUTEDYN_LANE_FLYER)
#error "lane_flyer.cpp is built with CHUTEDYN_LANE_WIDTH and CHUTEDYN_LANE_FLYER"
#endif

namespace {

using chutedyn::Status;
constexpr int kWidth = CHUTEDYN_LANE_WIDTH;
using Flight = chutedyn::LaneFlight<double, kWidth, chutedyn::LaneWindMix<double, kWidth>>;

// The flight and its wind: a few hundred kilobytes, on the heap (host code).
struct FlightAndWind {
  chutedyn::LaneWindMix<double, kWidth> wind;
  Flight flight;
};

void write_rows(const Flight& f, std::int64_t k, std::int64_t per_drop,
                chutedyn::host::LaneRow* rows) {
  for (int l = 0; l < kWidth; ++l) {
    chutedyn::host::LaneRow& r = rows[static_cast<std::ptrdiff_t>(l) * per_drop + k];
    r.y = f.state(l);
    r.diag = f.diagnostics(l);
  }
}

}  // namespace

extern "C" Status CHUTEDYN_LANE_FLYER(const chutedyn::host::LaneDrop* const* drops, double step_s,
                                      std::int64_t steps, std::int64_t every,
                                      chutedyn::host::LaneRow* rows, std::size_t drop_bytes,
                                      std::size_t row_bytes) {
  if (drop_bytes != sizeof(chutedyn::host::LaneDrop) ||
      row_bytes != sizeof(chutedyn::host::LaneRow) || drops == nullptr || rows == nullptr ||
      steps < 0 || every < 1)
    return Status::lanes_configuration_differs;
  chutedyn::Parameters<double> params[kWidth];
  const chutedyn::AeroTableData<double>* tables[kWidth];
  chutedyn::InitialState<double> initial[kWidth];
  const chutedyn::WindMix<double>* winds[kWidth];
  for (int l = 0; l < kWidth; ++l) {
    if (drops[l] == nullptr) return Status::lanes_configuration_differs;
    params[l] = drops[l]->params;
    tables[l] = &drops[l]->table;
    initial[l] = drops[l]->initial;
    winds[l] = &drops[l]->wind;
  }
  const auto lanes = std::make_unique<FlightAndWind>();
  Status s = lanes->wind.init(winds);
  if (s == Status::ok) s = lanes->flight.init(params, tables, initial, step_s, lanes->wind);
  if (s != Status::ok) return s;
  const std::int64_t per_drop = steps / every + 1;
  for (std::int64_t n = 0;; ++n) {
    if (n % every == 0) write_rows(lanes->flight, n / every, per_drop, rows);
    if (n == steps) break;
    const chutedyn::StepResult<double> r = lanes->flight.step();
    if (!r.ok()) return r.status;
  }
  return Status::ok;
}
