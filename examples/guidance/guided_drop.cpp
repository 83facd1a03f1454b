// Guidance in the loop, as a host program and as Cortex-M firmware (the same
// source): the shipped guided case (examples/cases/aeroconical-guided.json,
// its numbers compiled in: drop_case.hpp is generated from the case file at
// build time) flown with the slip guidance through the actuator port
// (guided_loop.hpp), the CSV of the guided flight printed as the CLI's
// `chutedyn run` prints it (16 columns and the channels' positions), then
// the guided and the unguided landing points and their miss from the
// target. Exit status 0 if both flights reached the ground.
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "case_structs.hpp"
#include "chutedyn/chutedyn.hpp"
#include "csv_row.hpp"
#include "guided_loop.hpp"

namespace {

using S = chutedyn::Real;
constexpr int kRoom = 4;
using Plant = chutedyn::Simulator<S, chutedyn::SteadyWind<S>, chutedyn::AttitudeForm::euler,
                                  chutedyn::Abm4, chutedyn::Steerable<chutedyn::PaperModel, kRoom>>;
using Scratch = Plant;  // the guidance's own copy of the model, at the prediction step
using Loop = chutedyn::guidance::GuidedLoop<S, Plant, Scratch>;

static_assert(drop_case::guidance_enabled, "generated from a case with a guidance block");

constexpr S c(double x) {
  return static_cast<S>(x);
}

// Static storage: the simulators are the largest objects.
Plant g_plant;
Scratch g_scratch;
Loop g_loop;
chutedyn::AeroTableData<S> g_table;

chutedyn::guidance::GuidedLoopConfig<S> config(bool guided) {
  chutedyn::guidance::GuidedLoopConfig<S> k;
  k.law.target_x1_m = c(drop_case::guidance_target[0]);
  k.law.target_y1_m = c(drop_case::guidance_target[1]);
  k.law.ground_z1_m = c(drop_case::origin_altitude);
  k.law.channel_x = drop_case::guidance_slip_channels[0];
  k.law.channel_y = drop_case::guidance_slip_channels[1];
  k.law.authority_x_m_s = c(drop_case::guidance_authority[0]);
  k.law.authority_y_m_s = c(drop_case::guidance_authority[1]);
  k.law.gain = c(drop_case::guidance_gain);
  k.law.wind_time_constant_s = c(drop_case::guidance_wind_time_constant_s);
  k.law.min_time_to_go_s = c(drop_case::guidance_min_time_to_go_s);
  // As the CLI's: room for 10 minutes of descent at the scratch step.
  k.law.max_prediction_steps =
      static_cast<std::uint32_t>(600.0 / drop_case::guidance_scratch_step_s + 0.5);
  k.gnss_interval_s = c(drop_case::guidance_gnss_interval_s);
  k.gnss_sigma_position_m = c(drop_case::guidance_gnss_sigma_position_m);
  k.gnss_sigma_velocity_m_s = c(drop_case::guidance_gnss_sigma_velocity_m_s);
  k.gnss_seed = drop_case::guidance_gnss_seed;
  k.predict_interval_s = c(drop_case::guidance_predict_interval_s);
  k.guided = guided;
  return k;
}

void print_row(double t) {
  drop_case::print_csv_row(t, g_plant);
}

struct Landing {
  bool landed = false;
  double x1 = 0, y1 = 0, t = 0, miss = 0;
};

// Flies the case for its duration (printing the CSV if asked); the
// landing where C crosses the ground, linear between the two steps.
int fly(bool guided, bool print, Landing& out) {
  using namespace chutedyn;
  const S h = c(drop_case::step_s);
  SteadyWind<S> wind;
  wind.velocity_earth_m_s << c(drop_case::wind_velocity[0]), c(drop_case::wind_velocity[1]),
      c(drop_case::wind_velocity[2]);
  const ControlSetup<S, kRoom> controls = drop_case::controls<S, kRoom>();
  if (g_plant.init(drop_case::parameters<S>(), g_table, drop_case::initial_state<S>(), h, controls,
                   wind) != Status::ok ||
      g_scratch.init(drop_case::parameters<S>(), g_table, drop_case::initial_state<S>(),
                     c(drop_case::guidance_scratch_step_s), controls,
                     SteadyWind<S>{}) != Status::ok)
    return 2;
  const Status s = g_loop.init(config(guided), g_plant, g_scratch);
  if (s != Status::ok) {
    std::printf("# guided loop refused: %s\n", status_name(s));
    return 2;
  }
  const long steps = static_cast<long>(drop_case::duration_s / drop_case::step_s + 0.5);
  const long every = static_cast<long>(drop_case::output_interval_s / drop_case::step_s + 0.5);
  const S ground = c(drop_case::origin_altitude);
  if (print) print_row(0.0);
  for (long n = 1; n <= steps; ++n) {
    const S z_before = g_plant.state()(state::z1);
    const S x_before = g_plant.state()(state::x1), y_before = g_plant.state()(state::y1);
    const StepResult<S> r = g_loop.step();
    if (!r.ok()) {
      std::printf("# step %ld failed: %s\n", n, status_name(r.status));
      return 3;
    }
    const StateVector<S>& y = g_plant.state();
    if (!out.landed && y(state::z1) >= ground) {
      const double f = static_cast<double>((ground - z_before) / (y(state::z1) - z_before));
      out.landed = true;
      out.x1 = static_cast<double>(x_before) + f * static_cast<double>(y(state::x1) - x_before);
      out.y1 = static_cast<double>(y_before) + f * static_cast<double>(y(state::y1) - y_before);
      out.t = (static_cast<double>(n - 1) + f) * drop_case::step_s;
      out.miss = std::hypot(out.x1 - drop_case::guidance_target[0],
                            out.y1 - drop_case::guidance_target[1]);
    }
    if (print && n % every == 0) print_row(static_cast<double>(n) * drop_case::step_s);
  }
  return out.landed ? 0 : 4;
}

}  // namespace

int main() {
  using namespace chutedyn;
  if (drop_case::aero_table(g_table) != Status::ok) return 2;
  std::printf("t,x1,y1,z1,u,v,w,p,q,r,theta,phi,psi,attitude,alpha_c,airspeed_c");
  for (int i = 0; i < drop_case::control_channels; ++i)
    std::printf(",a_%s", drop_case::control_names[i]);
  std::printf("\n");
  Landing guided, unguided;
  int rc = fly(true, true, guided);
  if (rc != 0) return rc;
  const std::uint32_t predictions = g_loop.law().predictions();
  const std::uint32_t flags = g_loop.port_flags();
  const std::uint32_t new_commands = g_loop.adapter().track.health.new_commands;
  rc = fly(false, false, unguided);
  if (rc != 0) return rc;
  std::printf("# guided landing: x1 %.4f m, y1 %.4f m, t %.3f s, miss from the target %.4f m\n",
              guided.x1, guided.y1, guided.t, guided.miss);
  std::printf("# unguided landing: x1 %.4f m, y1 %.4f m, t %.3f s, miss from the target %.4f m\n",
              unguided.x1, unguided.y1, unguided.t, unguided.miss);
  std::printf("# predictions %lu, commands accepted by the port %lu, port flags 0x%08lx\n",
              static_cast<unsigned long>(predictions), static_cast<unsigned long>(new_commands),
              static_cast<unsigned long>(flags));
  std::printf("# scalar %s, sizeof plant %u bytes\n", sizeof(S) == 4 ? "float" : "double",
              static_cast<unsigned>(sizeof(Plant)));
  return 0;
}
