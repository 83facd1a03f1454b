// The browser trainer's core (examples/web/README.md): the library's
// simulator, compiled to WebAssembly with emscripten, flying
// trainer-case.json (its numbers compiled in: drop_case.hpp is generated
// from the case file at build time, as for the firmware), stepped by the
// page in real time with the trainee's commands, and a landing prediction
// at the current commands. A C interface for the page's JavaScript: every
// function returns a chutedyn::Status as an int (0: ok) or a plain value.
#include <cmath>
#include <cstdint>

#include "case_structs.hpp"
#include "chutedyn/chutedyn.hpp"

namespace {

using S = double;
constexpr int kRoom = 4;
using Trainer =
    chutedyn::Simulator<S, chutedyn::SteadyWind<S>, chutedyn::AttitudeForm::euler, chutedyn::Abm4,
                        chutedyn::Steerable<chutedyn::PaperModel, kRoom>>;

Trainer g_sim;
Trainer g_scratch;  // the landing prediction's, at kPredictionStep_s
chutedyn::AeroTableData<S> g_table;
constexpr S kPredictionStep_s = 0.05;
constexpr std::uint32_t kPredictionSteps = 20000;  // 1000 s of descent

// What the page reads (trainer_view): t, x1, y1, z1, u, v, w, p, q, r,
// theta, phi, psi (SI, rad), attitude, alpha_c, airspeed_c, the Earth
// velocity (north, east, down), the height above the ground, the
// positions of 4 channels, the predicted landing x1, y1 and time to go
// (NaN before the first prediction).
enum View {
  kT,
  kState,
  kAttitude = kState + 12,
  kAlpha,
  kAirspeed,
  kEarthVelocity,
  kHeight = kEarthVelocity + 3,
  kPositions,
  kLandingX1 = kPositions + kRoom,
  kLandingY1,
  kTimeToGo,
  kViewSize
};
double g_view[kViewSize];
std::int64_t g_steps = 0;

void update_view() {
  using namespace chutedyn;
  const StateVector<S>& y = g_sim.state();
  g_view[kT] = static_cast<double>(g_steps) * drop_case::step_s;
  for (int i = 0; i < 12; ++i)
    g_view[kState + i] = y(i);
  const Outputs<S>& o = g_sim.outputs();
  g_view[kAttitude] = o.attitude_rad;
  g_view[kAlpha] = o.air.alpha_c_rad;
  g_view[kAirspeed] = o.air.airspeed_c_m_s();
  // Body to Earth (the 3-2-1 rotation of math/rotation.hpp) applied to (u, v, w).
  const Vector3<S> earth =
      body_to_earth(EulerTrig<S>::from_angles(y(state::theta), y(state::phi), y(state::psi))) *
      Vector3<S>(y(state::u), y(state::v), y(state::w));
  for (int i = 0; i < 3; ++i)
    g_view[kEarthVelocity + i] = earth(i);
  g_view[kHeight] = drop_case::origin_altitude - y(state::z1);
  for (int i = 0; i < kRoom; ++i)
    g_view[kPositions + i] = i < g_sim.control_count() ? g_sim.control_position(i) : 0.0;
}

}  // namespace

extern "C" {

// Starts (or restarts) the drop at the case's initial state.
int trainer_init() {
  using namespace chutedyn;
  Status s = drop_case::aero_table(g_table);
  SteadyWind<S> wind;
  wind.velocity_earth_m_s << drop_case::wind_velocity[0], drop_case::wind_velocity[1],
      drop_case::wind_velocity[2];
  const ControlSetup<S, kRoom> controls = drop_case::controls<S, kRoom>();
  if (s == Status::ok)
    s = g_sim.init(drop_case::parameters<S>(), g_table, drop_case::initial_state<S>(),
                   drop_case::step_s, controls, wind);
  if (s == Status::ok)
    s = g_scratch.init(drop_case::parameters<S>(), g_table, drop_case::initial_state<S>(),
                       kPredictionStep_s, controls, wind);
  g_steps = 0;
  for (double& x : g_view)
    x = std::nan("");
  if (s == Status::ok) update_view();
  return static_cast<int>(s);
}

// n model steps (n >= 0); stops at the first that fails (its status).
int trainer_step(int n) {
  for (int i = 0; i < n; ++i) {
    const auto r = g_sim.step();
    if (!r.ok()) {
      update_view();
      return static_cast<int>(r.status);
    }
    ++g_steps;
  }
  update_view();
  return 0;
}

// The command of a channel, in [-1, 1], held from the next step.
int trainer_command(int channel, double command) {
  return static_cast<int>(g_sim.command(channel, command));
}

// Where the canopy lands if the commands stay as they are.
int trainer_predict() {
  using namespace chutedyn;
  S positions[kRoom] = {}, commands[kRoom] = {};
  for (int i = 0; i < g_sim.control_count(); ++i) {
    positions[i] = g_sim.control_position(i);
    commands[i] = g_sim.control_command(i);
  }
  LandingPrediction<S> p;
  const Status s = predict_landing(g_scratch, g_sim.state(), S(drop_case::origin_altitude),
                                   kPredictionSteps, p, positions, commands);
  if (s == Status::ok) {
    g_view[kLandingX1] = p.x1_m;
    g_view[kLandingY1] = p.y1_m;
    g_view[kTimeToGo] = p.time_to_go_s;
  }
  return static_cast<int>(s);
}

const double* trainer_view() {
  return g_view;
}
int trainer_view_size() {
  return kViewSize;
}
int trainer_channels() {
  return drop_case::control_channels;
}
const char* trainer_channel_name(int i) {
  return i >= 0 && i < drop_case::control_channels ? drop_case::control_names[i] : "";
}
double trainer_step_s() {
  return drop_case::step_s;
}
double trainer_payload_distance_m() {
  return drop_case::payload_distance;
}
double trainer_canopy_diameter_m() {
  return drop_case::inflated_diameter;
}

}  // extern "C"
