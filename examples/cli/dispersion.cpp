#include "dispersion.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <thread>

#include "formatted.hpp"
#include "lane_campaign.hpp"
#include "limits.hpp"
#include "plot.hpp"
#include "run_case.hpp"

namespace chutedyn::host {

namespace {

// CSV row columns (run_case.hpp): angles in degrees.
constexpr size_t kT = 0, kX1 = 1, kY1 = 2, kZ1 = 3, kTheta = 10, kAttitude = 13;

}  // namespace

std::vector<DropInput> drop_inputs(const Case& c) {
  std::vector<DropInput> in;
  // Lamb's coefficients as the core would compute them, made explicit so
  // that each can be varied alone.
  const CanopyParameters<double>& canopy = c.params.canopy;
  ApparentMassCoefficients<double> k = canopy.apparent_mass;
  if (!canopy.override_apparent_mass) k = lamb_coefficients(canopy.ellipsoid_axis_ratio);
  const auto apparent = [k](int which) {
    return [k, which](Case& x, double v) {
      CanopyParameters<double>& xc = x.params.canopy;
      if (!xc.override_apparent_mass) {  // the first one set: all four become explicit
        xc.override_apparent_mass = true;
        xc.apparent_mass = k;
      }
      ApparentMassCoefficients<double>& a = xc.apparent_mass;
      (which == 0 ? a.k1 : which == 1 ? a.k3 : which == 2 ? a.k1p : a.k3p) = v;
    };
  };
  in.push_back({"canopy.apparent_mass.k1", k.k1, false, apparent(0)});
  in.push_back({"canopy.apparent_mass.k3", k.k3, false, apparent(1)});
  in.push_back({"canopy.apparent_mass.k1p", k.k1p, false, apparent(2)});
  in.push_back({"canopy.apparent_mass.k3p", k.k3p, false, apparent(3)});
  in.push_back({"canopy.mass", canopy.mass_kg, false,
                [](Case& x, double v) { x.params.canopy.mass_kg = v; }});
  in.push_back({"canopy.inertia_equatorial", canopy.inertia_equatorial_kg_m2, false,
                [](Case& x, double v) { x.params.canopy.inertia_equatorial_kg_m2 = v; }});
  const PayloadParameters<double>& payload = c.params.payload;
  in.push_back({"payload.mass", payload.mass_kg, false,
                [](Case& x, double v) { x.params.payload.mass_kg = v; }});
  in.push_back({"payload.distance", payload.distance_m, false,
                [](Case& x, double v) { x.params.payload.distance_m = v; }});
  in.push_back({"payload.drag_coefficient", payload.drag_coefficient, false,
                [](Case& x, double v) { x.params.payload.drag_coefficient = v; }});
  // The table's columns scaled by a factor (1 in the case as written).
  const std::vector<TableRow> table = c.table;
  const auto scale = [table](int column) {
    return [table, column](Case& x, double factor) {
      for (size_t i = 0; i < x.table.size() && i < table.size(); ++i) {
        if (column == 0) x.table[i].cl = table[i].cl * factor;
        if (column == 1) x.table[i].cd = table[i].cd * factor;
        if (column == 2) x.table[i].cm_apex = table[i].cm_apex * factor;
      }
    };
  };
  // A two-angle grid's force and moment coefficients, each group by one
  // factor.
  const std::vector<GridRow> grid = c.grid;
  const auto scale_grid = [grid](bool moments) {
    return [grid, moments](Case& x, double factor) {
      for (size_t i = 0; i < x.grid.size() && i < grid.size(); ++i) {
        GridRow& r = x.grid[i];
        const GridRow& o = grid[i];
        if (moments) {
          r.cl_apex = o.cl_apex * factor;
          r.cm_apex = o.cm_apex * factor;
          r.cn_apex = o.cn_apex * factor;
        } else {
          r.cx = o.cx * factor;
          r.cy = o.cy * factor;
          r.cz = o.cz * factor;
        }
      }
    };
  };
  if (grid.empty()) {
    in.push_back({"table.cl_scale", 1.0, false, scale(0)});
    in.push_back({"table.cd_scale", 1.0, false, scale(1)});
    in.push_back({"table.cm_scale", 1.0, false, scale(2)});
  } else {
    in.push_back({"grid.force_scale", 1.0, false, scale_grid(false)});
    in.push_back({"grid.moment_scale", 1.0, false, scale_grid(true)});
  }
  in.push_back({"initial.w", c.initial[state::w], false,
                [](Case& x, double v) { x.initial[state::w] = v; }});
  in.push_back({"initial.theta_deg", rad_to_deg(c.initial[state::theta]), true,
                [](Case& x, double v) { x.initial[state::theta] = deg_to_rad(v); }});
  // A sounding (at most one profile in a case): all its speeds by one
  // factor, all its directions turned by one offset.
  for (std::size_t w = 0; w < c.wind.sources.size(); ++w) {
    if (c.wind.sources[w].sounding.empty()) continue;
    in.push_back({"wind.sounding.speed_scale", 1.0, false, [w](Case& x, double v) {
                    x.wind.sources[w].sounding_speed_scale = v;
                    apply_sounding(x.wind.sources[w]);
                  }});
    in.push_back({"wind.sounding.direction_offset_deg", 0.0, true,
                  [w](Case& x, double v) {
                    x.wind.sources[w].sounding_direction_offset_deg = v;
                    apply_sounding(x.wind.sources[w]);
                  },
                  true});
  }
  return in;
}

DropMetrics measure(const Case& c, const std::vector<std::array<double, 16>>& rows) {
  DropMetrics m;
  if (rows.empty()) return m;
  // The ground, if the case has one: z1 = origin_altitude (z1 down).
  size_t end = rows.size() - 1;
  double end_t = rows[end][kT], end_x = rows[end][kX1], end_y = rows[end][kY1];
  if (c.origin_altitude > 0) {
    for (size_t i = 1; i < rows.size(); ++i) {
      if (rows[i][kZ1] >= c.origin_altitude) {
        const auto& a = rows[i - 1];
        const auto& b = rows[i];
        const double f = (c.origin_altitude - a[kZ1]) / (b[kZ1] - a[kZ1]);
        end = i;
        end_t = a[kT] + f * (b[kT] - a[kT]);
        end_x = a[kX1] + f * (b[kX1] - a[kX1]);
        end_y = a[kY1] + f * (b[kY1] - a[kY1]);
        m.landed = true;
        break;
      }
    }
  }
  m.landing_x_m = end_x;
  m.landing_y_m = end_y;
  m.drift_m = std::hypot(end_x - rows[0][kX1], end_y - rows[0][kY1]);
  const double t_half = rows[0][kT] + (end_t - rows[0][kT]) / 2;
  size_t mid = 0;
  while (mid < end && rows[mid][kT] < t_half)
    ++mid;
  if (end > mid && rows[end][kT] > rows[mid][kT])
    m.descent_rate_m_s = (rows[end][kZ1] - rows[mid][kZ1]) / (rows[end][kT] - rows[mid][kT]);
  std::vector<double> up;
  for (size_t i = mid; i <= end; ++i) {
    m.amplitude_deg = std::max(m.amplitude_deg, rows[i][kAttitude]);
    if (i > mid && rows[i - 1][kTheta] < 0 && rows[i][kTheta] >= 0) {
      const auto& a = rows[i - 1];
      const auto& b = rows[i];
      up.push_back(a[kT] + (b[kT] - a[kT]) * -a[kTheta] / (b[kTheta] - a[kTheta]));
    }
  }
  if (up.size() >= 2) m.period_s = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  return m;
}

bool fly(const Case& c, DropMetrics& m, std::string& error) {
  RunOptions options;
  options.use_float = false;
  RunOutput out;
  if (run_case(c, options, out, error) != RunStatus::ok) return false;
  m = measure(c, out.rows);
  return true;
}

bool sensitivity(const Case& c, double fraction, SensitivityResult& out, std::string& error,
                 const ProgressCallback& progress) {
  out = SensitivityResult{};
  out.fraction = fraction;
  if (!(fraction > 0 && fraction < 0.5)) {
    error = "--fraction: must be in (0, 0.5)";
    return false;
  }
  if (!fly(c, out.base, error)) return false;
  const std::vector<DropInput> inputs = drop_inputs(c);
  for (const DropInput& input : inputs) {
    SensitivityRow row;
    row.input = input.name;
    row.base = input.base;
    row.varied = input.base != 0;
    if (row.varied) {
      row.minus = input.base * (1 - fraction);
      row.plus = input.base * (1 + fraction);
      Case lo = c, hi = c;
      input.set(lo, row.minus);
      input.set(hi, row.plus);
      std::string e;
      if (!fly(lo, row.low, e) || !fly(hi, row.high, e)) {
        error = input.name + " varied by " + formatted("%g", fraction) + ": " + e;
        return false;
      }
    }
    out.rows.push_back(row);
    if (progress) progress(out.rows.size(), inputs.size());
  }
  return true;
}

namespace {

struct MetricView {
  const char* name;
  double DropMetrics::*field;
};
const MetricView kMetrics[] = {{"descent_rate_m_s", &DropMetrics::descent_rate_m_s},
                               {"amplitude_deg", &DropMetrics::amplitude_deg},
                               {"period_s", &DropMetrics::period_s},
                               {"drift_m", &DropMetrics::drift_m}};

}  // namespace

std::string format_sensitivity_csv(const SensitivityResult& r) {
  std::string s = "input,base,minus,plus";
  for (const MetricView& mv : kMetrics)
    s += std::string(",") + mv.name + "_minus," + mv.name + "_plus," + mv.name + "_per_unit";
  s += "\n";
  for (const SensitivityRow& row : r.rows) {
    s += row.input + "," + formatted("%.10g", row.base);
    if (!row.varied) {
      s += ",,";
      for (size_t k = 0; k < 4; ++k)
        s += ",,,";
      s += "\n";
      continue;
    }
    s += "," + formatted("%.10g", row.minus) + "," + formatted("%.10g", row.plus);
    for (const MetricView& mv : kMetrics) {
      const double lo = row.low.*mv.field, hi = row.high.*mv.field;
      s += "," + formatted("%.10g", lo) + "," + formatted("%.10g", hi) + "," +
           formatted("%.10g", (hi - lo) / (2 * r.fraction));
    }
    s += "\n";
  }
  return s;
}

std::string format_sensitivity_report(const Case& c, const SensitivityResult& r) {
  std::string s = "# chutedyn sensitivity: " + c.name + ", each input by +-" +
                  formatted("%g", 100 * r.fraction) + " % (central differences, double)\n";
  s += "# base: descent rate " + formatted("%.4f", r.base.descent_rate_m_s) + " m/s, amplitude " +
       formatted("%.3f", r.base.amplitude_deg) + " deg, period " +
       formatted("%.3f", r.base.period_s) + " s, drift " + formatted("%.3f", r.base.drift_m) +
       " m" + (r.base.landed ? " (at the ground)\n" : " (at the end of the run)\n");
  s += "# per input: the change of each result for +-1 (100 %) of the input, i.e.\n";
  s += "# (result(+f) - result(-f)) / 2f, in the result's unit, and (elasticity) that\n";
  s += "# divided by the base result: % per %\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-28s %12s  %19s  %19s  %19s  %19s\n", "input", "base",
                "descent (m/s) [el]", "amplitude (deg) [el]", "period (s) [el]", "drift (m) [el]");
  s += buf;
  for (const SensitivityRow& row : r.rows) {
    if (!row.varied) {
      std::snprintf(buf, sizeof buf, "%-28s %12.6g  (0: not varied)\n", row.input.c_str(),
                    row.base);
      s += buf;
      continue;
    }
    std::string cells;
    for (const MetricView& mv : kMetrics) {
      const double d = (row.high.*mv.field - row.low.*mv.field) / (2 * r.fraction);
      const double b = r.base.*mv.field;
      char cell[64];
      if (std::abs(b) > 1e-9)
        std::snprintf(cell, sizeof cell, "  %+10.4f [%+6.3f]", d, d / b);
      else
        std::snprintf(cell, sizeof cell, "  %+10.4f [   -  ]", d);
      cells += cell;
    }
    std::snprintf(buf, sizeof buf, "%-28s %12.6g%s\n", row.input.c_str(), row.base, cells.c_str());
    s += buf;
  }
  return s;
}

namespace {

// The checks of a campaign's options, and the case as each run starts from
// it (with --duration). max_runs: the campaign's largest --runs.
bool plan_campaign(const Case& c, const MonteCarloOptions& o, double max_runs, Case& base,
                   std::string& error) {
  if (!(o.runs >= 1 && o.runs <= max_runs)) {
    error = "--runs: must be 1 to " + formatted("%.0f", max_runs);
    if (max_runs < kMaxSummaryRuns) error += " (to 10^9 with --summary)";
    return false;
  }
  if (!(o.sigma >= 0 && o.sigma < 0.3) || !(o.sigma_theta_deg >= 0 && o.sigma_theta_deg < 45)) {
    error = "--sigma must be in [0, 0.3) and --sigma-theta-deg in [0, 45)";
    return false;
  }
  if (!(o.sigma_wind_direction_deg >= 0 && o.sigma_wind_direction_deg < 180)) {
    error = "--sigma-wind-direction-deg must be in [0, 180)";
    return false;
  }
  if (!(o.shard_count >= 1 && o.shard_count <= o.runs && o.shard_index >= 0 &&
        o.shard_index < o.shard_count)) {
    error = "--shard K/M: need 0 <= K < M and M no more than --runs";
    return false;
  }
  if (o.lanes != "auto" && o.lanes != "off" && lane_variant(o.lanes).width == 0) {
    error = "--lanes: '" + o.lanes + "' is not a flyer this build has and this CPU runs (auto, off";
    for (const LaneVariant& v : lane_variants())
      error += std::string(", ") + v.name;
    error += ")";
    return false;
  }
  if (!(o.duration_s >= 0 && std::isfinite(o.duration_s))) {
    error = "--duration: must be > 0";
    return false;
  }
  base = c;
  if (o.duration_s > 0) {
    std::int64_t k = 0;
    if (!whole_multiple(o.duration_s, c.output_interval, k)) {
      error = "--duration: must be a whole number of output intervals (" +
              formatted("%g", c.output_interval) + " s)";
      return false;
    }
    base.duration = o.duration_s;
  }
  error = beyond_limit("--duration", base.duration / c.step, kMaxStepsPerRun, "steps of a run");
  if (error.empty())
    error = beyond_limit("--duration", base.duration / c.output_interval + 1, kMaxOutputRows,
                         "rows of a run");
  if (error.empty())
    error = beyond_limit(
        "montecarlo",
        std::ceil(static_cast<double>(o.runs) / o.shard_count) * (base.duration / c.step),
        kMaxCampaignSteps, "steps in all (--runs x the steps of a run)");
  return error.empty();
}

// The campaign's description (everything but its runs).
void describe_campaign(const Case& base, const std::vector<DropInput>& inputs,
                       MonteCarloResult& out) {
  if (base.guidance.enabled) {
    out.guided = true;
    out.target_x_m = base.guidance.target[0];
    out.target_y_m = base.guidance.target[1];
    out.input_names = {"wind_speed_m_s", "wind_from_deg"};
  } else {
    for (const DropInput& in : inputs)
      out.input_names.push_back(in.name);
  }
  out.duration_s = base.duration;
  out.release_x_m = base.initial[state::x1];
  out.release_y_m = base.initial[state::y1];
}

// Run i of the campaign, unguided: the case with its inputs drawn from
// (seed, i) alone (into run.inputs).
Case dispersed_case(const Case& base, const std::vector<DropInput>& inputs,
                    const MonteCarloOptions& o, int i, MonteCarloRun& run) {
  SplitMix64 mix{o.seed * 0x9e3779b97f4a7c15ull + static_cast<std::uint64_t>(i)};
  Xoshiro128StarStar g(mix.next());
  Case x = base;
  for (const DropInput& in : inputs) {
    double z0 = 0, z1 = 0;
    normal_pair<double>(g, z0, z1);  // one variate per input (z1 unused): a fixed stream
    const double v = in.wind_direction ? in.base + o.sigma_wind_direction_deg * z0
                     : in.additive     ? in.base + o.sigma_theta_deg * z0
                                       : in.base * (1 + o.sigma * z0);
    in.set(x, v);
    run.inputs.push_back(v);
  }
  for (WindSourceSpec& w : x.wind.sources)
    if (w.type == WindType::dryden) w.seed = mix.next();
  return x;
}

// Run i of the campaign: its inputs drawn from (seed, i) alone, flown.
void fly_run(const Case& base, const std::vector<DropInput>& inputs, const MonteCarloOptions& o,
             int i, MonteCarloRun& run) {
  run.flown = true;
  if (base.guidance.enabled) {
    // The run's own generator: (seed, i) through splitmix64.
    SplitMix64 mix{o.seed * 0x9e3779b97f4a7c15ull + static_cast<std::uint64_t>(i)};
    Xoshiro128StarStar g(mix.next());
    Case x = base;
    double z0 = 0, z1 = 0;
    normal_pair<double>(g, z0, z1);
    const double speed =
        std::abs(base.guidance.wind_speed_mean + base.guidance.wind_speed_sigma * z0);
    const double from_deg = 360.0 * uniform01<double>(g);
    const double from = deg_to_rad(from_deg);
    // Wind from `from` (clockwise from north): the air moves the other way.
    WindSourceSpec w;
    w.type = WindType::steady;
    w.velocity = {-speed * std::cos(from), -speed * std::sin(from), 0.0};
    x.wind.sources = {w};
    x.guidance.gnss_seed = mix.next();
    run.inputs = {speed, from_deg};
    Case unguided = x;
    unguided.guidance.enabled = false;
    run.ok = fly(x, run.metrics, run.error) && fly(unguided, run.unguided, run.error);
    return;
  }
  const Case x = dispersed_case(base, inputs, o, i, run);
  run.ok = fly(x, run.metrics, run.error);
}

// Runs[j0, j0 + n) (run first + j stride each, n at most the variant's
// width) flown in the lanes of one flight, the lanes beyond n flying copies
// of the last drop. False if the lanes did not fly them all to the end
// (a check or a step failed): the caller then flies each alone, to its own
// result or error.
bool fly_runs_in_lanes(const LaneVariant& v, const Case& base, const std::vector<DropInput>& inputs,
                       const MonteCarloOptions& o, int first, int stride, int j0, int n,
                       std::vector<MonteCarloRun>& runs) {
  // The steps and rows as run_case counts them; a case it would refuse is
  // left to it (and its message).
  const double h = base.step;
  std::int64_t every = 0, total = 0;
  if (!beyond_limit("--step", base.duration / h, kMaxStepsPerRun, "").empty() ||
      !whole_multiple(base.output_interval, h, every) || every < 1)
    return false;
  whole_multiple(base.duration, h, total);
  const std::int64_t per_drop = total / every + 1;
  const auto width = static_cast<std::size_t>(v.width);
  std::vector<Case> cases(static_cast<std::size_t>(n));
  std::vector<MonteCarloRun> flown(static_cast<std::size_t>(n));
  std::vector<LaneDrop> drops(width);
  std::vector<const LaneDrop*> views(width);
  for (std::size_t k = 0; k < width; ++k) {
    if (k < static_cast<std::size_t>(n)) {
      flown[k].flown = true;
      cases[k] =
          dispersed_case(base, inputs, o, first + (j0 + static_cast<int>(k)) * stride, flown[k]);
      if (make_lane_drop(cases[k], drops[k]) != Status::ok) return false;
    } else {
      drops[k] = drops[static_cast<std::size_t>(n) - 1];
    }
    views[k] = &drops[k];
  }
  std::vector<LaneRow> rows(width * static_cast<std::size_t>(per_drop));
  if (v.fly(views.data(), h, total, every, rows.data(), sizeof(LaneDrop), sizeof(LaneRow)) !=
      Status::ok)
    return false;
  std::vector<CsvRow> csv(static_cast<std::size_t>(per_drop));
  for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
    for (std::size_t r = 0; r < csv.size(); ++r) {
      const LaneRow& row = rows[k * static_cast<std::size_t>(per_drop) + r];
      const std::int64_t step = static_cast<std::int64_t>(r) * every;
      const double t_s = static_cast<double>(step) * h;
      csv[r] = csv_row(t_s, row.y, outputs_at(t_s, row.y, row.diag));
    }
    flown[k].metrics = measure(cases[k], csv);
    flown[k].ok = true;
    runs[static_cast<std::size_t>(j0) + k] = std::move(flown[k]);
  }
  return true;
}

// Flies runs[j] = run first + j * stride for j in [0, runs.size()) on up to
// `threads` threads (0: every hardware thread); the number used. Where the
// CPU and the case allow (o.lanes, lane_campaign.hpp), each thread takes the
// runs a lane flight holds at a time.
int fly_runs(const Case& base, const std::vector<DropInput>& inputs, const MonteCarloOptions& o,
             int first, int stride, std::vector<MonteCarloRun>& runs,
             const std::function<void()>& one_done, MonteCarloResult& counts) {
  const int count = static_cast<int>(runs.size());
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int threads =
      std::max(1, std::min(count, o.threads > 0 ? o.threads : static_cast<int>(hw)));
  const LaneVariant lanes = o.lanes == "off" || !lanes_can_fly(base) ? LaneVariant{}
                            : o.lanes == "auto"                      ? lane_variant()
                                                                     : lane_variant(o.lanes);
  const int take = std::max(1, lanes.width);
  std::atomic<int> next{0}, in_lanes{0};
  const auto worker = [&]() {
    for (int j = next.fetch_add(take); j < count; j = next.fetch_add(take)) {
      const int n = std::min(take, count - j);
      if (lanes.width > 0 && fly_runs_in_lanes(lanes, base, inputs, o, first, stride, j, n, runs)) {
        in_lanes += n;
      } else {
        for (int k = 0; k < n; ++k)
          fly_run(base, inputs, o, first + (j + k) * stride, runs[static_cast<std::size_t>(j + k)]);
      }
      if (one_done)
        for (int k = 0; k < n; ++k)
          one_done();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool)
    t.join();
  counts.runs_in_lanes += in_lanes;
  if (in_lanes > 0) counts.lanes = lanes.name;
  return threads;
}

// The runs of shard K of M: K, K + M, ...
int shard_runs(const MonteCarloOptions& o) {
  return (o.runs - o.shard_index + o.shard_count - 1) / o.shard_count;
}

}  // namespace

bool monte_carlo(const Case& c, const MonteCarloOptions& o, MonteCarloResult& out,
                 std::string& error, const ProgressCallback& progress) {
  out = MonteCarloResult{};
  Case base;
  if (!plan_campaign(c, o, kMaxCampaignRuns, base, error)) return false;
  const std::vector<DropInput> inputs = drop_inputs(base);
  describe_campaign(base, inputs, out);
  out.runs.resize(static_cast<size_t>(o.runs));
  // This shard's runs, flown in place: shard_index + j shard_count.
  const int own = shard_runs(o);
  std::vector<MonteCarloRun> mine(static_cast<std::size_t>(own));
  std::atomic<std::size_t> done{0};
  out.threads_used = fly_runs(
      base, inputs, o, o.shard_index, o.shard_count, mine,
      [&]() {
        const std::size_t d = ++done;
        if (progress) progress(d, static_cast<std::size_t>(own));
      },
      out);
  for (int j = 0; j < own; ++j)
    out.runs[static_cast<std::size_t>(o.shard_index + j * o.shard_count)] =
        std::move(mine[static_cast<std::size_t>(j)]);
  return true;
}

bool monte_carlo_stream(const Case& c, const MonteCarloOptions& o, MonteCarloResult& description,
                        const std::function<void(int, const MonteCarloRun&)>& take,
                        std::string& error, const ProgressCallback& progress) {
  description = MonteCarloResult{};
  Case base;
  if (!plan_campaign(c, o, kMaxSummaryRuns, base, error)) return false;
  const std::vector<DropInput> inputs = drop_inputs(base);
  describe_campaign(base, inputs, description);
  const int own = shard_runs(o);
  // Blocks of runs: flown on the threads, then handed over in order.
  constexpr int kBlock = 4096;
  std::atomic<std::size_t> done{0};
  std::vector<MonteCarloRun> block;
  for (int start = 0; start < own; start += kBlock) {
    block.assign(static_cast<std::size_t>(std::min(kBlock, own - start)), MonteCarloRun{});
    description.threads_used =
        std::max(description.threads_used,
                 fly_runs(
                     base, inputs, o, o.shard_index + start * o.shard_count, o.shard_count, block,
                     [&]() {
                       const std::size_t d = ++done;
                       if (progress) progress(d, static_cast<std::size_t>(own));
                     },
                     description));
    for (std::size_t j = 0; j < block.size(); ++j)
      take(o.shard_index + (start + static_cast<int>(j)) * o.shard_count, block[j]);
  }
  return true;
}

std::string format_monte_carlo_csv(const MonteCarloResult& r) {
  std::string s = "run,ok";
  for (const std::string& n : r.input_names)
    s += "," + n;
  s += ",descent_rate_m_s,amplitude_deg,period_s,drift_m,landing_x_m,landing_y_m,landed";
  s += r.guided
           ? ",miss_m,unguided_landing_x_m,unguided_landing_y_m,unguided_landed,unguided_miss_m\n"
           : "\n";
  for (size_t i = 0; i < r.runs.size(); ++i) {
    const MonteCarloRun& run = r.runs[i];
    s += std::to_string(i) + (run.ok ? ",1" : ",0");
    for (double v : run.inputs)
      s += "," + formatted("%.10g", v);
    const DropMetrics& m = run.metrics;
    for (double v :
         {m.descent_rate_m_s, m.amplitude_deg, m.period_s, m.drift_m, m.landing_x_m, m.landing_y_m})
      s += "," + (run.ok ? formatted("%.10g", v) : std::string());
    s += run.ok ? (m.landed ? ",1" : ",0") : ",";
    if (r.guided) {
      const DropMetrics& u = run.unguided;
      const auto miss = [&](const DropMetrics& d) {
        return std::hypot(d.landing_x_m - r.target_x_m, d.landing_y_m - r.target_y_m);
      };
      if (run.ok)
        s += "," + formatted("%.10g", miss(m)) + "," + formatted("%.10g", u.landing_x_m) + "," +
             formatted("%.10g", u.landing_y_m) + (u.landed ? ",1," : ",0,") +
             formatted("%.10g", miss(u));
      else
        s += ",,,,,";
    }
    s += "\n";
  }
  return s;
}

LandingFootprint landing_footprint(const MonteCarloResult& r, bool unguided) {
  LandingFootprint f;
  std::vector<double> x, y;
  for (const MonteCarloRun& run : r.runs)
    if (run.ok) {
      const DropMetrics& m = unguided ? run.unguided : run.metrics;
      x.push_back(m.landing_x_m);
      y.push_back(m.landing_y_m);
    }
  f.count = x.size();
  if (x.empty()) return f;
  for (std::size_t i = 0; i < x.size(); ++i) {
    f.mean_x_m += x[i];
    f.mean_y_m += y[i];
  }
  const auto n = static_cast<double>(x.size());
  f.mean_x_m /= n;
  f.mean_y_m /= n;
  std::vector<double> miss;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - f.mean_x_m, dy = y[i] - f.mean_y_m;
    miss.push_back(std::hypot(dx, dy));
    f.cov_xx += dx * dx;
    f.cov_xy += dx * dy;
    f.cov_yy += dy * dy;
  }
  if (x.size() > 1) {
    f.cov_xx /= n - 1;
    f.cov_xy /= n - 1;
    f.cov_yy /= n - 1;
  }
  std::sort(miss.begin(), miss.end());
  const auto quantile = [&](double q) {
    return miss[std::min(miss.size() - 1, static_cast<std::size_t>(q * n))];
  };
  f.cep50_m = quantile(0.5);
  f.cep95_m = quantile(0.95);
  return f;
}

std::vector<std::array<double, 2>> footprint_ring(const LandingFootprint& f, RingShape shape,
                                                  double radius_or_k, int vertices) {
  double r1 = radius_or_k, r2 = radius_or_k, angle = 0;
  if (shape == RingShape::ellipse) {
    // The covariance in (east, north) and its principal axes.
    const double a = f.cov_yy, b = f.cov_xy, d = f.cov_xx;
    const double mid = (a + d) / 2, half = std::hypot((a - d) / 2, b);
    const double l1 = mid + half, l2 = std::max(0.0, mid - half);  // rounding: never below 0
    angle = 0.5 * std::atan2(2 * b, a - d);
    r1 = radius_or_k * std::sqrt(l1);
    r2 = radius_or_k * std::sqrt(l2);
  }
  const double ce = std::cos(angle), se = std::sin(angle);
  std::vector<std::array<double, 2>> ring;
  for (int k = 0; k <= vertices; ++k) {
    const double t = 2 * kPi<double> * (k % vertices) / vertices;
    const double u = r1 * std::cos(t), v = r2 * std::sin(t);
    const double east = u * ce - v * se, north = u * se + v * ce;
    ring.push_back({f.mean_x_m + north, f.mean_y_m + east});
  }
  return ring;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = std::min(a.size(), b.size());
  if (n < 2) return 0;
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= static_cast<double>(n);
  mb /= static_cast<double>(n);
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

namespace {

struct Importance {
  std::string name;
  double with_drift, with_descent;
};

// The inputs' correlations with drift and descent rate, by |with drift|
// (then |with descent|) largest first, over the successful runs.
std::vector<Importance> importance(const MonteCarloResult& r) {
  std::vector<double> drift, descent;
  for (const MonteCarloRun& run : r.runs)
    if (run.ok) {
      drift.push_back(run.metrics.drift_m);
      descent.push_back(run.metrics.descent_rate_m_s);
    }
  std::vector<Importance> out;
  for (size_t k = 0; k < r.input_names.size(); ++k) {
    std::vector<double> v;
    for (const MonteCarloRun& run : r.runs)
      if (run.ok) v.push_back(run.inputs[k]);
    out.push_back({r.input_names[k], correlation(v, drift), correlation(v, descent)});
  }
  std::stable_sort(out.begin(), out.end(), [](const Importance& a, const Importance& b) {
    const double da = std::abs(a.with_drift), db = std::abs(b.with_drift);
    return da != db ? da > db : std::abs(a.with_descent) > std::abs(b.with_descent);
  });
  return out;
}

struct Spread {
  double mean = 0, sd = 0;
};
Spread spread(const std::vector<double>& v) {
  Spread s;
  if (v.empty()) return s;
  for (double x : v)
    s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v)
    s.sd += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(s.sd / static_cast<double>(v.size() - 1)) : 0;
  return s;
}

}  // namespace

std::string format_monte_carlo_report(const Case& c, const MonteCarloResult& r) {
  std::vector<double> descent, amplitude, period, drift, lx, ly;
  int failed = 0, landed = 0;
  for (const MonteCarloRun& run : r.runs) {
    if (!run.ok) {
      ++failed;
      continue;
    }
    descent.push_back(run.metrics.descent_rate_m_s);
    amplitude.push_back(run.metrics.amplitude_deg);
    period.push_back(run.metrics.period_s);
    drift.push_back(run.metrics.drift_m);
    lx.push_back(run.metrics.landing_x_m);
    ly.push_back(run.metrics.landing_y_m);
    landed += run.metrics.landed ? 1 : 0;
  }
  std::string s = "# chutedyn montecarlo: " + c.name + ", " + std::to_string(r.runs.size()) +
                  " runs, " + std::to_string(failed) + " failed, " + std::to_string(landed) +
                  " reached the ground\n";
  for (size_t i = 0; i < r.runs.size(); ++i) {
    if (r.runs[i].ok) continue;
    s += "# the first failed run, " + std::to_string(i) + ": " + r.runs[i].error + "\n";
    break;
  }
  char buf[256];
  const auto line = [&](const char* name, const std::vector<double>& v, const char* unit) {
    const Spread sp = spread(v);
    std::snprintf(buf, sizeof buf, "%-22s mean %10.4f  sd %9.4f %s\n", name, sp.mean, sp.sd, unit);
    s += buf;
  };
  line("descent rate", descent, "m/s");
  line("amplitude", amplitude, "deg");
  line("period", period, "s");
  line("drift", drift, "m");
  line("landing x1", lx, "m");
  line("landing y1", ly, "m");
  // The footprint: the radius around the mean point that holds half the
  // landings (CEP50), and 95 %.
  const LandingFootprint f = landing_footprint(r);
  if (f.count > 0) {
    std::snprintf(buf, sizeof buf,
                  "footprint: CEP50 %.3f m, 95 %% within %.3f m of the mean point\n", f.cep50_m,
                  f.cep95_m);
    s += buf;
  }
  if (r.guided) {
    // About the target: where the guidance aims, and the unguided drop
    // (released above it) would land without wind.
    const auto cep = [&](bool guided, double q) {
      std::vector<double> d;
      for (const MonteCarloRun& run : r.runs)
        if (run.ok) {
          const DropMetrics& m = guided ? run.metrics : run.unguided;
          d.push_back(std::hypot(m.landing_x_m - r.target_x_m, m.landing_y_m - r.target_y_m));
        }
      std::sort(d.begin(), d.end());
      if (d.empty()) return 0.0;
      return d[std::min(d.size() - 1, static_cast<size_t>(q * static_cast<double>(d.size())))];
    };
    const double g50 = cep(true, 0.5), g95 = cep(true, 0.95), u50 = cep(false, 0.5),
                 u95 = cep(false, 0.95);
    std::snprintf(buf, sizeof buf,
                  "about the target (%.3f, %.3f) m: guided CEP50 %.3f m, CEP95 %.3f m; unguided "
                  "CEP50 %.3f m, CEP95 %.3f m; guided/unguided CEP50 %.4f\n",
                  r.target_x_m, r.target_y_m, g50, g95, u50, u95, u50 > 0 ? g50 / u50 : 0.0);
    s += buf;
  }
  s += "correlation with drift and with descent rate (most important first):\n";
  for (const Importance& im : importance(r)) {
    std::snprintf(buf, sizeof buf, "  %-28s drift %+7.3f  descent %+7.3f\n", im.name.c_str(),
                  im.with_drift, im.with_descent);
    s += buf;
  }
  return s;
}

bool plot_monte_carlo(const std::string& footprint_png, const std::string& importance_png,
                      const Case& c, const MonteCarloResult& r, std::string& error) {
  std::string script = "set terminal pngcairo size 900,700 noenhanced\n";
  script += "$land << EOD\n";
  for (const MonteCarloRun& run : r.runs)
    if (run.ok)
      script += formatted("%.6g", run.metrics.landing_y_m) + " " +
                formatted("%.6g", run.metrics.landing_x_m) + "\n";
  script += "EOD\n";
  script += "set output " + gnuplot_string(footprint_png) + "\n";
  script +=
      "set title " +
      gnuplot_string(c.name + ": landing footprint, " + std::to_string(r.runs.size()) + " runs") +
      "\nset xlabel 'y1 east (m)'\nset ylabel 'x1 north (m)'\nset size ratio -1\n";
  // The mean point, the CEP50 and CEP95 circles about it, the 1- and
  // 2-sigma ellipses (of the guided flights in a guided campaign), the
  // release point: as on the maps (map_output.hpp).
  const LandingFootprint fp = landing_footprint(r);
  std::string rings = "set style line 11 lc rgb '#1f77b4' lw 1.5\n";
  std::string ring_plots;
  if (fp.count > 0) {
    const struct {
      const char* block;
      const char* title;
      RingShape shape;
      double value;
      const char* style;
    } shapes[] = {
        {"$cep50", "CEP50", RingShape::circle, fp.cep50_m, "lc rgb '#d62728' lw 2"},
        {"$cep95", "CEP95", RingShape::circle, fp.cep95_m, "lc rgb '#d62728' lw 1 dt 2"},
        {"$sigma1", "1-sigma ellipse", RingShape::ellipse, 1, "lc rgb '#2ca02c' lw 2"},
        {"$sigma2", "2-sigma ellipse", RingShape::ellipse, 2, "lc rgb '#2ca02c' lw 1 dt 2"},
    };
    for (const auto& sh : shapes) {
      rings += std::string(sh.block) + " << EOD\n";
      for (const auto& v : footprint_ring(fp, sh.shape, sh.value))
        rings += formatted("%.6g", v[1]) + " " + formatted("%.6g", v[0]) + "\n";
      rings += "EOD\n";
      ring_plots +=
          std::string(", ") + sh.block + " using 1:2 with lines " + sh.style + " title '" +
          sh.title +
          (sh.shape == RingShape::circle ? " " + formatted("%.1f", sh.value) + " m'" : "'");
    }
    rings += "$mean << EOD\n" + formatted("%.6g", fp.mean_y_m) + " " +
             formatted("%.6g", fp.mean_x_m) + "\nEOD\n";
    ring_plots += ", $mean using 1:2 with points pt 2 ps 2.5 lw 2 lc rgb 'black' title 'mean'";
  }
  rings += "$release << EOD\n" + formatted("%.6g", r.release_y_m) + " " +
           formatted("%.6g", r.release_x_m) + "\nEOD\n";
  ring_plots += ", $release using 1:2 with points pt 5 ps 1.5 lc rgb 'orange' title 'release'";
  script += rings;
  if (r.guided) {
    script += "$unguided << EOD\n";
    for (const MonteCarloRun& run : r.runs)
      if (run.ok)
        script += formatted("%.6g", run.unguided.landing_y_m) + " " +
                  formatted("%.6g", run.unguided.landing_x_m) + "\n";
    script += "EOD\n$target << EOD\n" + formatted("%.6g", r.target_y_m) + " " +
              formatted("%.6g", r.target_x_m) + "\nEOD\n";
    script +=
        "set grid\nplot $unguided using 1:2 with points pt 6 ps 0.6 title 'unguided', "
        "$land using 1:2 with points pt 7 ps 0.5 title 'guided', "
        "$target using 1:2 with points pt 3 ps 2.5 lw 2 title 'target'" +
        ring_plots + "\n";
  } else {
    script += "set grid\nplot $land using 1:2 with points pt 7 ps 0.5 title 'landing points'" +
              ring_plots + "\n";
  }
  script += "set output\nset size noratio\nset size 1,1\n";
  // The inputs' names as an array of string literals (gnuplot_string), the
  // data block numbers only.
  const std::vector<Importance> im = importance(r);
  script += "array names[" + std::to_string(im.empty() ? 1 : im.size()) + "]\n";
  for (size_t i = 0; i < im.size(); ++i)
    script += "names[" + std::to_string(i + 1) + "] = " + gnuplot_string(im[i].name) + "\n";
  script += "$imp << EOD\n";
  for (size_t i = 0; i < im.size(); ++i)
    script += std::to_string(i) + " " + formatted("%.6g", im[i].with_drift) + " " +
              formatted("%.6g", im[i].with_descent) + "\n";
  script += "EOD\n";
  script += "set output " + gnuplot_string(importance_png) + "\n";
  script +=
      "set title " + gnuplot_string(c.name + ": correlation of each input with the results") + "\n";
  script += "set xlabel ''\nset ylabel 'correlation'\nset yrange [-1:1]\nset grid y\n";
  script += "set style data histograms\nset style histogram clustered gap 1\n";
  script += "set style fill solid 0.8\nset xtics rotate by -40 left\nset key top right\n";
  script += "set bmargin 12\n";
  script +=
      "plot $imp using 2:xtic(names[int($1) + 1]) title 'with drift', '' using 3 title 'with "
      "descent rate'\n";
  script += "set output\n";
  return run_gnuplot(script, error);
}

}  // namespace chutedyn::host
