#include "run_case.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <type_traits>

#include "chutedyn/analysis.hpp"
#include "guided_loop.hpp"
#include "limits.hpp"

namespace chutedyn::host {
namespace {

TableRow8 table_row(const CsvRow& r) {
  return {r[0], r[1], r[2], r[3], r[10], r[11], r[12], r[13]};
}

std::string failure(double t, Status s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "step to t = %.6g s failed: ", t);
  return std::string(buf) + status_name(s);
}

// The case's guidance block as the guided loop's configuration.
template <typename Scalar>
guidance::GuidedLoopConfig<Scalar> guided_config(const Case& c) {
  const GuidanceSpec& g = c.guidance;
  guidance::GuidedLoopConfig<Scalar> k;
  k.law.target_x1_m = narrow<Scalar>(g.target[0]);
  k.law.target_y1_m = narrow<Scalar>(g.target[1]);
  k.law.ground_z1_m = narrow<Scalar>(c.origin_altitude);
  k.law.channel_x = g.slip_channels[0];
  k.law.channel_y = g.slip_channels[1];
  k.law.authority_x_m_s = narrow<Scalar>(g.authority[0]);
  k.law.authority_y_m_s = narrow<Scalar>(g.authority[1]);
  k.law.gain = narrow<Scalar>(g.gain);
  k.law.wind_time_constant_s = narrow<Scalar>(g.wind_time_constant);
  k.law.min_time_to_go_s = narrow<Scalar>(g.min_time_to_go);
  // Room for 10 minutes of descent at the scratch step.
  k.law.max_prediction_steps = static_cast<std::uint32_t>(600.0 / g.scratch_step + 0.5);
  k.gnss_interval_s = narrow<Scalar>(g.gnss_interval);
  k.gnss_sigma_position_m = narrow<Scalar>(g.gnss_sigma_position);
  k.gnss_sigma_velocity_m_s = narrow<Scalar>(g.gnss_sigma_velocity);
  k.gnss_seed = g.gnss_seed;
  k.predict_interval_s = narrow<Scalar>(g.predict_interval);
  return k;
}

// Any case: every model option, and room for the case's controls.
using AnyCaseModel = Steerable<SelectableModel, kMaxCaseControlChannels>;

template <typename Scalar, AttitudeForm Form, class Options = AnyCaseModel>
RunStatus run_fixed(const Case& c, const RunOptions& o, RunOutput& out, std::string& error) {
  const double h = o.step_s > 0 ? o.step_s : c.step;
  std::int64_t csv_every = 0, table_every = 0, total = 0;
  error = beyond_limit("--step", c.duration / h, kMaxStepsPerRun, "steps of the case's duration");
  if (error.empty() && o.table_interval_s > 0)
    error = beyond_limit("--table", c.duration / o.table_interval_s + 1, kMaxOutputRows, "rows");
  if (!error.empty()) return RunStatus::bad_input;
  if (!whole_multiple(c.output_interval, h, csv_every) || csv_every < 1) {
    error = "--step: integration.output_interval must be a multiple of the step";
    return RunStatus::bad_input;
  }
  if (o.table_interval_s > 0 &&
      (!whole_multiple(o.table_interval_s, h, table_every) || table_every < 1)) {
    error = "--table: the interval must be a positive multiple of the step";
    return RunStatus::bad_input;
  }
  whole_multiple(c.duration, h, total);
  // The control schedule's rows, each at its step with this run's step.
  std::vector<std::int64_t> command_steps;
  for (const ControlScheduleRow& row : c.controls.schedule) {
    std::int64_t k = 0;
    if (!whole_multiple(row.t, h, k)) {
      error = "--step: the times of controls.schedule must be whole multiples of the step";
      return RunStatus::bad_input;
    }
    command_steps.push_back(k);
  }
  CaseAero<Scalar> aero;  // viewed by the simulator (the grid): outlives it
  Status s = aero.make(c);
  WindMix<Scalar> wind;
  if (s == Status::ok) s = make_wind<Scalar>(c, wind);
  Simulator<Scalar, WindMix<Scalar>, Form, Abm4, Options> sim;
  if constexpr (std::is_same_v<Options, AnyCaseModel>) {
    if (s == Status::ok)
      s = aero.with([&](const auto& data) {
        return sim.init(make_parameters<Scalar>(c), data, make_initial_state<Scalar>(c),
                        narrow<Scalar>(h), make_controls<Scalar>(c), wind);
      });
  } else if (s == Status::ok) {  // flies_the_paper_model: the table, no controls
    s = sim.init(make_parameters<Scalar>(c), aero.table, make_initial_state<Scalar>(c),
                 narrow<Scalar>(h), wind);
  }
  if (s != Status::ok) {
    // Every check of init() is a check of the case's inputs: a named input
    // error (exit 2), like the reader's own.
    error = std::string("the simulator refused the case's inputs: ") + status_name(s);
    return RunStatus::bad_input;
  }
  // With a guidance block, the guidance flies the channels (guided_loop.hpp):
  // its scratch simulator flies the same case at the prediction step.
  using Plant = decltype(sim);
  using Scratch = Simulator<Scalar, SteadyWind<Scalar>, Form, Abm4,
                            Steerable<SelectableModel, kMaxCaseControlChannels>>;
  std::unique_ptr<Scratch> scratch;
  std::unique_ptr<guidance::GuidedLoop<Scalar, Plant, Scratch>> guided;
  if (c.guidance.enabled) {
    scratch = std::make_unique<Scratch>();
    guided = std::make_unique<guidance::GuidedLoop<Scalar, Plant, Scratch>>();
    s = aero.with([&](const auto& data) {
      return scratch->init(make_parameters<Scalar>(c), data, make_initial_state<Scalar>(c),
                           narrow<Scalar>(c.guidance.scratch_step), make_controls<Scalar>(c),
                           SteadyWind<Scalar>{});
    });
    if (s == Status::ok) {
      // The t = 0 row of the schedule first: the port starts from it.
      for (int i = 0; i < static_cast<int>(c.controls.channels.size()) && s == Status::ok; ++i)
        s = sim.command(i, narrow<Scalar>(c.controls.schedule[0].commands[static_cast<size_t>(i)]));
    }
    if (s == Status::ok) s = guided->init(guided_config<Scalar>(c), sim, *scratch);
    if (s != Status::ok) {
      error = std::string("guidance: the guided loop refused the case: ") + status_name(s);
      return RunStatus::bad_input;
    }
  }
  for (const ControlChannelSpec& ch : c.controls.channels)
    out.control_names.push_back(ch.name);
  const int channels = static_cast<int>(c.controls.channels.size());
  size_t next_row = 0;
  for (std::int64_t n = 0;; ++n) {
    const double t = static_cast<double>(n) * h;
    // A schedule row holds from the start of its step.
    const size_t row_now = next_row;
    while (next_row < command_steps.size() && command_steps[next_row] <= n) {
      const std::vector<double>& commands = c.controls.schedule[next_row].commands;
      for (int i = 0; i < channels; ++i) {
        const Status cs = sim.command(i, narrow<Scalar>(commands[static_cast<size_t>(i)]));
        if (cs != Status::ok) {  // the reader checked every command: not expected
          error = failure(t, cs);
          return RunStatus::failed;
        }
      }
      ++next_row;
    }
    if (n % csv_every == 0 || (table_every > 0 && n % table_every == 0)) {
      const CsvRow row = csv_row(t, sim.state(), sim.outputs());
      if (n % csv_every == 0) {
        out.rows.push_back(row);
        // The position from t on: a channel without lag is at the command
        // given at t (the simulator's own is the step's that ended at t).
        std::vector<double> positions;
        for (int i = 0; i < channels; ++i) {
          const bool jumps =
              c.controls.channels[static_cast<size_t>(i)].time_constant == 0 && next_row > row_now;
          positions.push_back(static_cast<double>(
              jumps ? narrow<Scalar>(
                          c.controls.schedule[next_row - 1].commands[static_cast<size_t>(i)])
                    : sim.control_position(i)));
        }
        out.control_positions.push_back(positions);
      }
      if (table_every > 0 && n % table_every == 0) out.table.push_back(table_row(row));
    }
    if (n == total) break;
    const StepResult<Scalar> r = guided ? guided->step() : sim.step();
    if (!r.ok()) {
      error = failure(static_cast<double>(n + 1) * h, r.status);
      return RunStatus::failed;
    }
    out.table_range_left = out.table_range_left || (r.flags & step_flag::table_range_left) != 0u;
    out.wind_flags |= r.flags & (step_flag::wind_model_mask | step_flag::port_mask);
  }
  out.steps = sim.step_count();
  return RunStatus::ok;
}

template <typename Scalar>
RunStatus run_variable(const Case& c, const RunOptions& o, RunOutput& out, std::string& error) {
  std::int64_t table_every = 0, total = 0;
  if (o.table_interval_s > 0 &&
      (!whole_multiple(o.table_interval_s, c.output_interval, table_every) || table_every < 1)) {
    error = "--table: with --adaptive the interval must be a multiple of output_interval";
    return RunStatus::bad_input;
  }
  whole_multiple(c.duration, c.output_interval, total);
  // The schedule's rows at output times: the variable-step mode changes a
  // command only where it stops.
  std::vector<std::int64_t> command_rows;
  for (const ControlScheduleRow& row : c.controls.schedule) {
    std::int64_t k = 0;
    if (!whole_multiple(row.t, c.output_interval, k)) {
      error =
          "--adaptive: with controls, every time of controls.schedule must be a multiple of "
          "integration.output_interval";
      return RunStatus::bad_input;
    }
    command_rows.push_back(k);
  }
  VariableStepOptions<Scalar> vo;
  vo.max_step_s = narrow<Scalar>(c.output_interval);
  vo.initial_step_s = narrow<Scalar>(o.step_s > 0 ? o.step_s : c.step);
  vo.absolute_tolerance = narrow<Scalar>(o.adaptive_tolerance);
  if (case_has_turbulence(c)) {
    error =
        "--adaptive: dryden turbulence is advanced once per fixed step; run it without "
        "--adaptive";
    return RunStatus::bad_input;
  }
  CaseAero<Scalar> aero;  // viewed by the simulator (the grid): outlives it
  Status s = aero.make(c);
  StaticWind<Scalar> wind;
  if (s == Status::ok) s = make_wind<Scalar>(c, wind.mix);
  VariableStepSimulator<Scalar, StaticWind<Scalar>,
                        Steerable<SelectableModel, kMaxCaseControlChannels>>
      sim;
  if (s == Status::ok)
    s = aero.with([&](const auto& data) {
      return sim.init(make_parameters<Scalar>(c), data, make_initial_state<Scalar>(c), vo,
                      make_controls<Scalar>(c), wind);
    });
  if (s != Status::ok) {
    // Every check of init() is a check of the case's inputs: a named input
    // error (exit 2), like the reader's own.
    error = std::string("the simulator refused the case's inputs: ") + status_name(s);
    return RunStatus::bad_input;
  }
  for (const ControlChannelSpec& ch : c.controls.channels)
    out.control_names.push_back(ch.name);
  const int channels = static_cast<int>(c.controls.channels.size());
  for (std::int64_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * c.output_interval;
    if (k > 0) {
      s = sim.advance_to(narrow<Scalar>(t));
      if (s != Status::ok) {
        error = failure(static_cast<double>(sim.time_s()), s);
        return RunStatus::failed;
      }
      const double steps =
          static_cast<double>(sim.statistics().accepted + sim.statistics().rejected);
      if (steps > o.max_adaptive_steps) {
        char at[48];
        std::snprintf(at, sizeof at, " by t = %.6g s", t);
        error = beyond_limit("--adaptive", steps, o.max_adaptive_steps, "steps") + at +
                ": the tolerance is too tight for this case";
        return RunStatus::bad_input;
      }
    }
    for (size_t r = 0; r < command_rows.size(); ++r) {
      if (command_rows[r] != k) continue;
      for (int i = 0; i < channels; ++i) {
        s = sim.command(i, narrow<Scalar>(c.controls.schedule[r].commands[static_cast<size_t>(i)]));
        if (s != Status::ok) {  // the reader checked every command: not expected
          error = failure(t, s);
          return RunStatus::failed;
        }
      }
    }
    const CsvRow row = csv_row(t, sim.state(), sim.outputs());
    out.rows.push_back(row);
    std::vector<double> positions;
    for (int i = 0; i < channels; ++i)
      positions.push_back(static_cast<double>(sim.control_position(i)));
    out.control_positions.push_back(positions);
    if (table_every > 0 && k % table_every == 0) out.table.push_back(table_row(row));
    if (k == total) break;
  }
  out.steps = sim.statistics().accepted;
  out.rejected = sim.statistics().rejected;
  return RunStatus::ok;
}

}  // namespace

// Whether a case flies the paper's model alone: the table, the paper's
// equations, the constant density, no pitch damping, no control channels
// and no guidance. Such a case is flown by a simulator with nothing else
// compiled in (PaperModel): the same operations as the selectable, steerable
// simulator's (the same bits, tested), fewer instructions a step
// (bench/RESULTS.md).
bool flies_the_paper_model(const Case& c) {
  const Parameters<double>& p = c.params;
  return c.grid.empty() && p.equations_of_motion == EquationsOfMotion::paper &&
         p.environment.atmosphere == AtmosphereModel::constant_density &&
         p.canopy.pitch_damping == 0 && c.controls.channels.empty() && !c.guidance.enabled;
}

RunStatus run_case(const Case& c, const RunOptions& options, RunOutput& out, std::string& error) {
  if (c.guidance.enabled && options.adaptive_tolerance > 0) {
    error =
        "--adaptive: a case with guidance flies at a fixed step (its GNSS and predictions "
        "come at whole numbers of steps)";
    return RunStatus::bad_input;
  }
  out = RunOutput{};
  if (options.step_s < 0 || !std::isfinite(options.step_s)) {
    error = "--step: must be > 0";
    return RunStatus::bad_input;
  }
  const bool quaternion = c.attitude == "quaternion";
  if (options.adaptive_tolerance > 0) {
    if (quaternion) {
      error =
          "--adaptive: the variable-step mode integrates Euler angles; run the quaternion "
          "attitude with fixed steps";
      return RunStatus::bad_input;
    }
    return options.use_float ? run_variable<float>(c, options, out, error)
                             : run_variable<double>(c, options, out, error);
  }
  if (quaternion) {
    return options.use_float ? run_fixed<float, AttitudeForm::quaternion>(c, options, out, error)
                             : run_fixed<double, AttitudeForm::quaternion>(c, options, out, error);
  }
  if (options.use_float) return run_fixed<float, AttitudeForm::euler>(c, options, out, error);
  // Double with Euler angles, as campaigns fly every drop (dispersion.cpp):
  // the paper's model alone where the case allows it. Not for float or the
  // quaternion form, whose runs are fewer: each simulator type is one more
  // instantiation of the run loop to compile.
  if (!options.force_any_case_model && flies_the_paper_model(c))
    return run_fixed<double, AttitudeForm::euler, PaperModel>(c, options, out, error);
  return run_fixed<double, AttitudeForm::euler>(c, options, out, error);
}

std::string format_csv(const RunOutput& out, bool use_float) {
  std::string s = kCsvHeader;
  for (const std::string& name : out.control_names)
    s += ",a_" + name;
  s += '\n';
  // float carries 9 significant digits, double 12 are plenty for analysis.
  const char* fmt = use_float ? "%.9g" : "%.12g";
  char buf[40];
  for (size_t k = 0; k < out.rows.size(); ++k) {
    const CsvRow& r = out.rows[k];
    for (size_t i = 0; i < r.size(); ++i) {
      if (i > 0) s += ',';
      std::snprintf(buf, sizeof buf, i == 0 ? "%.10g" : fmt, r[i]);
      s += buf;
    }
    if (k < out.control_positions.size())
      for (const double a : out.control_positions[k]) {
        std::snprintf(buf, sizeof buf, fmt, a);
        s += ',';
        s += buf;
      }
    s += '\n';
  }
  return s;
}

std::string format_out_table(const Case& c, const RunOutput& out) {
  std::string s = "chutedyn OUT table: " + c.name + "\n";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%9s %11s %11s %11s %10s %10s %10s %10s\n", "t (s)", "x1 (m)",
                "y1 (m)", "z1 (m)", "theta", "phi", "psi", "attitude");
  s += buf;
  std::snprintf(buf, sizeof buf, "%9s %11s %11s %11s %10s %10s %10s %10s\n", "", "", "", "",
                "(deg)", "(deg)", "(deg)", "(deg)");
  s += buf;
  for (const TableRow8& r : out.table) {
    std::snprintf(buf, sizeof buf, "%9.3f %11.3f %11.3f %11.3f %10.3f %10.3f %10.3f %10.3f\n", r[0],
                  r[1], r[2], r[3], r[4], r[5], r[6], r[7]);
    s += buf;
  }
  return s;
}

}  // namespace chutedyn::host
