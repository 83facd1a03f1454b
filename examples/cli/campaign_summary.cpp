#include "campaign_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "chutedyn/port/host/text_file.hpp"
#include "formatted.hpp"
#include "limits.hpp"

namespace chutedyn::host {
namespace {

constexpr const char* kSummaryMagic = "chutedyn-montecarlo-summary 1";
const char* const kResults[] = {"descent_rate_m_s", "amplitude_deg", "period_s",
                                "drift_m",          "landing_x_m",   "landing_y_m"};
constexpr std::size_t kResultCount = 6;
// A cell index beyond this is no landing point a drop reaches (2^53: the
// indices are exact in a double).
constexpr double kMaxCellIndex = 9007199254740992.0;

void lay_out(CampaignSummary& s, const MonteCarloResult& d) {
  s.header.guided = d.guided;
  s.header.target_x_m = d.target_x_m;
  s.header.target_y_m = d.target_y_m;
  s.header.release_x_m = d.release_x_m;
  s.header.release_y_m = d.release_y_m;
  s.header.input_names = d.input_names;
  s.variables = d.input_names;
  for (const char* r : kResults)
    s.variables.emplace_back(r);
  if (d.guided)
    for (const char* r : kResults)
      s.variables.push_back(std::string("unguided_") + r);
  s.moments = Comoments(s.variables.size());
  for (LandingGrid* g : {&s.landing, &s.unguided_landing}) {
    g->cell_m = s.cell_m;
    g->origin_x_m = d.release_x_m;
    g->origin_y_m = d.release_y_m;
  }
}

bool in_grid(const LandingGrid& g, double x, double y) {
  return std::abs((x - g.origin_x_m) / g.cell_m) < kMaxCellIndex &&
         std::abs((y - g.origin_y_m) / g.cell_m) < kMaxCellIndex;
}

void add_run(CampaignSummary& s, int i, const MonteCarloRun& run) {
  ++s.flown;
  bool ok = run.ok;
  std::string error = run.error;
  if (ok && (!in_grid(s.landing, run.metrics.landing_x_m, run.metrics.landing_y_m) ||
             (s.header.guided &&
              !in_grid(s.unguided_landing, run.unguided.landing_x_m, run.unguided.landing_y_m)))) {
    ok = false;
    error = "the landing point is beyond the summary's grid (2^53 cells from the release)";
  }
  if (!ok) {
    if (s.first_failed_run < 0) {  // runs come in increasing order
      s.first_failed_run = i;
      s.first_error = error;
    }
    return;
  }
  ++s.ok;
  std::vector<double> x = run.inputs;
  for (const DropMetrics* m : {&run.metrics, &run.unguided}) {
    if (m == &run.unguided && !s.header.guided) break;
    for (const double v : {m->descent_rate_m_s, m->amplitude_deg, m->period_s, m->drift_m,
                           m->landing_x_m, m->landing_y_m})
      x.push_back(v);
  }
  s.moments.add(x);
  s.landed += run.metrics.landed ? 1u : 0u;
  s.landing.add(run.metrics.landing_x_m, run.metrics.landing_y_m);
  if (s.header.guided) {
    s.unguided_landed += run.unguided.landed ? 1u : 0u;
    s.unguided_landing.add(run.unguided.landing_x_m, run.unguided.landing_y_m);
  }
}

std::string values(const std::vector<double>& v) {
  std::string s;
  for (const double x : v)
    s += " " + campaign_number(x);
  return s;
}

// A summary file read line by line.
struct SummaryReader {
  std::string path;
  CampaignSummary& s;
  int line_no = 0;
  std::string error;
  // What comes next after the header.
  enum class Next {
    cell,
    counts,
    failure,
    variables,
    moments,
    mean,
    min,
    max,
    comoment,
    cells,
    cell_line,
    end,
    done
  };
  Next next = Next::cell;
  std::size_t row = 0, grid = 0;
  std::uint64_t cells_left = 0, cells_counted = 0;
  std::pair<std::int64_t, std::int64_t> last_cell{};
  bool any_cell = false;

  bool bad(const std::string& why) {
    error = path + ":" + std::to_string(line_no) + ": " + why;
    return false;
  }
  bool numbers(const std::vector<std::string>& t, std::vector<double>& out) {
    const std::size_t d = s.variables.size();
    if (t.size() != d + 1) return bad("expected " + std::to_string(d) + " values after " + t[0]);
    out.assign(d, 0.0);
    for (std::size_t k = 0; k < d; ++k)
      if (!campaign_parse_double(t[k + 1], out[k]) || !std::isfinite(out[k]))
        return bad(t[0] + ": not a finite number");
    return true;
  }
  LandingGrid& current_grid() { return grid == 0 ? s.landing : s.unguided_landing; }

  bool take(const std::string& line) {
    ++line_no;
    if (next == Next::done) return bad("text after the end line");
    if (line_no <= kCampaignHeaderLines) {
      std::string why;
      if (!read_campaign_header_line(line_no, line, kSummaryMagic, "summary", kMaxSummaryRuns,
                                     s.header, why))
        return bad(why);
      return true;
    }
    const std::vector<std::string> t = campaign_split(line);
    const auto expect = [&](const char* field, std::size_t size) {
      if (t[0] != field) return bad(std::string("expected the field '") + field + "'");
      if (t.size() != size) return bad(std::string("a bad '") + field + "' line");
      return true;
    };
    std::uint64_t u[4] = {};
    switch (next) {
      case Next::cell: {
        if (!expect("cell_m", 2)) return false;
        if (!campaign_parse_double(t[1], s.cell_m) ||
            !(s.cell_m >= kMinSummaryCell && s.cell_m <= kMaxSummaryCell))
          return bad("cell_m: not in [0.01, 10000] m");
        next = Next::counts;
        return true;
      }
      case Next::counts: {
        if (!expect("counts", 5)) return false;
        for (int k = 0; k < 4; ++k)
          if (!campaign_parse_whole(t[static_cast<std::size_t>(k) + 1], kMaxSummaryRuns, u[k]))
            return bad("counts: not whole numbers of runs");
        s.flown = u[0];
        s.ok = u[1];
        s.landed = u[2];
        s.unguided_landed = u[3];
        const int own = (s.header.id.runs - s.header.index + s.header.count - 1) / s.header.count;
        if (s.flown != static_cast<std::uint64_t>(own))
          return bad("counts: " + std::to_string(s.flown) + " runs flown; shard " +
                     std::to_string(s.header.index) + " of " + std::to_string(s.header.count) +
                     " has " + std::to_string(own));
        if (s.ok > s.flown || s.landed > s.ok || s.unguided_landed > s.ok ||
            (!s.header.guided && s.unguided_landed != 0))
          return bad("counts: more runs ok or landed than flown");
        next = Next::failure;
        return true;
      }
      case Next::failure: {
        if (!expect("first_failure", 3)) return false;
        if (t[1] == "-") {
          if (t[2] != "-") return bad("first_failure: a message without a run");
          if (s.ok != s.flown) return bad("first_failure: runs failed, none named");
        } else {
          std::uint64_t i = 0;
          if (!campaign_parse_whole(t[1], kMaxSummaryRuns, i) ||
              i >= static_cast<std::uint64_t>(s.header.id.runs) ||
              static_cast<int>(i) % s.header.count != s.header.index)
            return bad("first_failure: not a run of this shard");
          if (s.ok == s.flown) return bad("first_failure: a failed run, but every run is ok");
          if (!campaign_unescape(t[2], s.first_error)) return bad("first_failure: its message");
          s.first_failed_run = static_cast<std::int64_t>(i);
        }
        next = Next::variables;
        return true;
      }
      case Next::variables: {
        std::uint64_t d = 0;
        if (t[0] != "variables" || t.size() < 2 ||
            !campaign_parse_whole(t[1], kMaxCampaignInputs + 2 * kResultCount, d) ||
            t.size() != d + 2)
          return bad("expected the field 'variables' and its names");
        std::vector<std::string> names;
        for (std::size_t k = 2; k < t.size(); ++k) {
          std::string n;
          if (!campaign_unescape(t[k], n)) return bad("variables: a bad name");
          names.push_back(n);
        }
        std::vector<std::string> expected = s.header.input_names;
        for (const char* r : kResults)
          expected.emplace_back(r);
        if (s.header.guided)
          for (const char* r : kResults)
            expected.push_back(std::string("unguided_") + r);
        if (names != expected) return bad("variables: not the inputs and the results");
        s.variables = names;
        s.moments = Comoments(names.size());
        next = Next::moments;
        return true;
      }
      case Next::moments: {
        if (!expect("moments", 2)) return false;
        if (!campaign_parse_whole(t[1], kMaxSummaryRuns, s.moments.n) || s.moments.n != s.ok)
          return bad("moments: not the count of successful runs");
        next = Next::mean;
        return true;
      }
      case Next::mean:
        if (t[0] != "mean") return bad("expected the field 'mean'");
        if (!numbers(t, s.moments.mean)) return false;
        next = Next::min;
        return true;
      case Next::min:
        if (t[0] != "min") return bad("expected the field 'min'");
        if (!numbers(t, s.moments.min)) return false;
        next = Next::max;
        return true;
      case Next::max:
        if (t[0] != "max") return bad("expected the field 'max'");
        if (!numbers(t, s.moments.max)) return false;
        for (std::size_t k = 0; k < s.variables.size(); ++k)
          if (s.moments.n > 0 &&
              !(s.moments.min[k] <= s.moments.mean[k] + 1e-9 * std::abs(s.moments.mean[k]) &&
                s.moments.mean[k] <= s.moments.max[k] + 1e-9 * std::abs(s.moments.mean[k])))
            return bad("max: a mean outside its minimum and maximum");
        next = Next::comoment;
        row = 0;
        return true;
      case Next::comoment: {
        std::uint64_t i = 0;
        if (t[0] != "comoment" || t.size() < 2 || !campaign_parse_whole(t[1], 1e3, i) || i != row)
          return bad("expected comoment " + std::to_string(row));
        std::vector<double> r;
        const std::vector<std::string> rest(t.begin() + 1, t.end());
        if (!numbers(rest, r)) return false;
        const std::size_t d = s.variables.size();
        for (std::size_t k = 0; k < d; ++k)
          s.moments.c[row * d + k] = r[k];
        if (s.moments.c[row * d + row] < 0) return bad("comoment: a negative sum of squares");
        if (++row == d) {
          for (std::size_t a = 0; a < d; ++a)
            for (std::size_t b = 0; b < a; ++b)
              if (s.moments.c[a * d + b] != s.moments.c[b * d + a])
                return bad("comoment: not symmetric");
          next = Next::cells;
          grid = 0;
        }
        return true;
      }
      case Next::cells: {
        if (!expect("cells", 3)) return false;
        std::uint64_t g = 0;
        if (!campaign_parse_whole(t[1], 1, g) || g != grid)
          return bad("cells: expected grid " + std::to_string(grid));
        if (!campaign_parse_whole(t[2], kMaxSummaryRuns, cells_left))
          return bad("cells: a bad count");
        LandingGrid& lg = current_grid();
        lg.cell_m = s.cell_m;
        lg.origin_x_m = s.header.release_x_m;
        lg.origin_y_m = s.header.release_y_m;
        cells_counted = 0;
        any_cell = false;
        return finish_grid_if_empty();
      }
      case Next::cell_line: {
        if (!expect("cell", 4)) return false;
        double ix = 0, iy = 0;
        std::uint64_t n = 0;
        if (!campaign_parse_double(t[1], ix) || !campaign_parse_double(t[2], iy) ||
            ix != std::floor(ix) || iy != std::floor(iy) || std::abs(ix) >= kMaxCellIndex ||
            std::abs(iy) >= kMaxCellIndex || !campaign_parse_whole(t[3], kMaxSummaryRuns, n) ||
            n < 1)
          return bad("cell: expected two whole indices and a count of at least 1");
        const std::pair<std::int64_t, std::int64_t> key{static_cast<std::int64_t>(ix),
                                                        static_cast<std::int64_t>(iy)};
        if (any_cell && !(last_cell < key)) return bad("cell: not in increasing order");
        last_cell = key;
        any_cell = true;
        LandingGrid& lg = current_grid();
        lg.cells[key] = n;
        lg.count += n;
        cells_counted += n;
        if (cells_counted > s.ok) return bad("cell: more landings than successful runs");
        --cells_left;
        return finish_grid_if_empty();
      }
      case Next::end:
        if (!expect("end", 1)) return false;
        next = Next::done;
        return true;
      case Next::done:
        break;
    }
    return bad("text after the end line");
  }

  // After a grid's last cell: its count checked, then the next grid or the end.
  bool finish_grid_if_empty() {
    if (cells_left > 0) {
      next = Next::cell_line;
      return true;
    }
    const std::uint64_t expected = grid == 0 || s.header.guided ? s.ok : 0;
    if (cells_counted != expected)
      return bad("cells: " + std::to_string(cells_counted) + " landings, not " +
                 std::to_string(expected));
    if (grid == 0) {
      grid = 1;
      next = Next::cells;
    } else {
      next = Next::end;
    }
    return true;
  }
};

bool read_summary(const std::string& path, CampaignSummary& s, std::string& error) {
  s = CampaignSummary{};
  SummaryReader r{path, s, 0, {}};
  if (!for_each_campaign_line(
          path, [&](const std::string& line) { return r.take(line); }, error)) {
    if (!r.error.empty()) error = r.error;
    return false;
  }
  if (r.line_no == 0) {
    error = path + ": empty: not a summary file";
    return false;
  }
  if (r.next != SummaryReader::Next::done) {
    error = path + ": no end line: the file is cut short";
    return false;
  }
  return true;
}

}  // namespace

Comoments::Comoments(std::size_t d)
    : mean(d, 0.0), min(d, 0.0), max(d, 0.0), c(d * d, 0.0), deviation_(d, 0.0) {}

void Comoments::add(const std::vector<double>& x) {
  const std::size_t d = dimension();
  ++n;
  const auto count = static_cast<double>(n);
  std::vector<double>& before = deviation_;  // x - the mean before this sample
  before.resize(d);
  for (std::size_t i = 0; i < d; ++i) {
    before[i] = x[i] - mean[i];
    mean[i] += before[i] / count;
    min[i] = n == 1 ? x[i] : std::min(min[i], x[i]);
    max[i] = n == 1 ? x[i] : std::max(max[i], x[i]);
  }
  // c += (x - old mean)(x - new mean)^T, made symmetric from one triangle.
  for (std::size_t i = 0; i < d; ++i)
    for (std::size_t j = 0; j <= i; ++j) {
      c[i * d + j] += before[i] * (x[j] - mean[j]);
      c[j * d + i] = c[i * d + j];
    }
}

void Comoments::merge(const Comoments& b) {
  if (b.n == 0) return;
  if (n == 0) {
    *this = b;
    return;
  }
  const std::size_t d = dimension();
  const double na = static_cast<double>(n), nb = static_cast<double>(b.n), total = na + nb;
  std::vector<double> delta(d);
  for (std::size_t i = 0; i < d; ++i) {
    delta[i] = b.mean[i] - mean[i];
    mean[i] += delta[i] * (nb / total);
    min[i] = std::min(min[i], b.min[i]);
    max[i] = std::max(max[i], b.max[i]);
  }
  for (std::size_t i = 0; i < d; ++i)
    for (std::size_t j = 0; j <= i; ++j) {
      c[i * d + j] += b.c[i * d + j] + delta[i] * delta[j] * (na * nb / total);
      c[j * d + i] = c[i * d + j];
    }
  n += b.n;
}

double Comoments::covariance(std::size_t i, std::size_t j) const {
  return n > 1 ? c[i * dimension() + j] / static_cast<double>(n - 1) : 0.0;
}

void LandingGrid::add(double x_m, double y_m) {
  const auto ix = static_cast<std::int64_t>(std::floor((x_m - origin_x_m) / cell_m));
  const auto iy = static_cast<std::int64_t>(std::floor((y_m - origin_y_m) / cell_m));
  ++cells[{ix, iy}];
  ++count;
}

void LandingGrid::merge(const LandingGrid& b) {
  for (const auto& [key, n] : b.cells)
    cells[key] += n;
  count += b.count;
}

double LandingGrid::radius(double x_m, double y_m, double q) const {
  if (count == 0) return 0;
  std::vector<std::pair<double, std::uint64_t>> by_distance;
  by_distance.reserve(cells.size());
  for (const auto& [key, n] : cells) {
    const double cx = origin_x_m + (static_cast<double>(key.first) + 0.5) * cell_m;
    const double cy = origin_y_m + (static_cast<double>(key.second) + 0.5) * cell_m;
    by_distance.emplace_back(std::hypot(cx - x_m, cy - y_m), n);
  }
  std::sort(by_distance.begin(), by_distance.end());
  const auto total = static_cast<double>(count);
  const std::uint64_t k = std::min(count - 1, static_cast<std::uint64_t>(q * total));
  std::uint64_t seen = 0;
  for (const auto& [distance, n] : by_distance) {
    seen += n;
    if (seen > k) return distance;
  }
  return by_distance.back().first;
}

bool monte_carlo_summary(const Case& c, const MonteCarloOptions& o, double cell_m,
                         CampaignSummary& out, std::string& error,
                         const ProgressCallback& progress) {
  out = CampaignSummary{};
  if (!(cell_m >= kMinSummaryCell && cell_m <= kMaxSummaryCell)) {
    error = "--cell-m: the summary's histogram cell must be in [0.01, 10000] m";
    return false;
  }
  out.cell_m = cell_m;
  MonteCarloResult d;
  bool laid_out = false;
  const bool flown = monte_carlo_stream(
      c, o, d,
      [&](int i, const MonteCarloRun& run) {
        if (!laid_out) lay_out(out, d);  // d is described before the first run
        laid_out = true;
        add_run(out, i, run);
      },
      error, progress);
  if (!flown) return false;
  if (!laid_out) lay_out(out, d);
  out.header.index = o.shard_index;
  out.header.count = o.shard_count;
  return campaign_identity(c, o, d.duration_s, out.header.id, error);
}

std::string format_summary_file(const CampaignSummary& s) {
  std::string f = format_campaign_header(kSummaryMagic, s.header);
  f += "cell_m " + campaign_number(s.cell_m) + "\n";
  f += "counts " + std::to_string(s.flown) + " " + std::to_string(s.ok) + " " +
       std::to_string(s.landed) + " " + std::to_string(s.unguided_landed) + "\n";
  f += s.first_failed_run < 0 ? std::string("first_failure - -\n")
                              : "first_failure " + std::to_string(s.first_failed_run) + " " +
                                    campaign_escape(s.first_error) + "\n";
  f += "variables " + std::to_string(s.variables.size());
  for (const std::string& v : s.variables)
    f += " " + campaign_escape(v);
  f += "\n";
  const Comoments& m = s.moments;
  f += "moments " + std::to_string(m.n) + "\n";
  f += "mean" + values(m.mean) + "\n";
  f += "min" + values(m.min) + "\n";
  f += "max" + values(m.max) + "\n";
  const std::size_t d = m.dimension();
  for (std::size_t i = 0; i < d; ++i)
    f += "comoment " + std::to_string(i) +
         values(std::vector<double>(m.c.begin() + static_cast<std::ptrdiff_t>(i * d),
                                    m.c.begin() + static_cast<std::ptrdiff_t>((i + 1) * d))) +
         "\n";
  int g = 0;
  for (const LandingGrid* grid : {&s.landing, &s.unguided_landing}) {
    f += "cells " + std::to_string(g++) + " " + std::to_string(grid->cells.size()) + "\n";
    for (const auto& [key, n] : grid->cells)
      f += "cell " + std::to_string(key.first) + " " + std::to_string(key.second) + " " +
           std::to_string(n) + "\n";
  }
  f += "end\n";
  return f;
}

bool is_summary_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  char buf[64] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  const std::string head(buf, n);
  return head.rfind(std::string(kSummaryMagic) + "\n", 0) == 0;
}

bool merge_summaries(const std::vector<std::string>& paths, CampaignSummary& out,
                     std::string& error, const ProgressCallback& progress) {
  out = CampaignSummary{};
  if (paths.empty()) {
    error = "merge: no summary files given";
    return false;
  }
  std::vector<CampaignSummary> parts(paths.size());
  std::vector<const CampaignHeader*> headers;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    if (!read_summary(paths[k], parts[k], error)) return false;
    headers.push_back(&parts[k].header);
    if (progress) progress(k + 1, paths.size());
  }
  const auto other_cell = [&](std::size_t k) {
    return parts[k].cell_m == parts[0].cell_m ? std::string()
                                              : "cell_m " + campaign_number(parts[k].cell_m) +
                                                    ", not " + campaign_number(parts[0].cell_m);
  };
  std::vector<std::size_t> order;
  if (!order_campaign_parts(paths, headers, "summary", other_cell, order, error)) return false;
  const int count = parts[0].header.count;
  // In shard order: the result does not depend on the order given.
  bool first = true;
  for (const std::size_t k : order) {
    const CampaignSummary& s = parts[k];
    if (first) {
      out = s;
      first = false;
      continue;
    }
    out.flown += s.flown;
    out.ok += s.ok;
    out.landed += s.landed;
    out.unguided_landed += s.unguided_landed;
    if (s.first_failed_run >= 0 &&
        (out.first_failed_run < 0 || s.first_failed_run < out.first_failed_run)) {
      out.first_failed_run = s.first_failed_run;
      out.first_error = s.first_error;
    }
    out.moments.merge(s.moments);
    out.landing.merge(s.landing);
    out.unguided_landing.merge(s.unguided_landing);
  }
  out.header.index = 0;
  out.header.count = 1;  // the whole campaign
  out.shards_merged = count;
  return true;
}

LandingFootprint summary_footprint(const CampaignSummary& s, bool unguided) {
  LandingFootprint f;
  const std::size_t base = s.header.input_names.size() + (unguided ? kResultCount : 0);
  const std::size_t ix = base + 4, iy = base + 5;  // landing_x_m, landing_y_m
  const LandingGrid& g = unguided ? s.unguided_landing : s.landing;
  f.count = static_cast<std::size_t>(s.moments.n);
  if (f.count == 0 || iy >= s.moments.dimension()) return LandingFootprint{};
  f.mean_x_m = s.moments.mean[ix];
  f.mean_y_m = s.moments.mean[iy];
  f.cov_xx = s.moments.covariance(ix, ix);
  f.cov_xy = s.moments.covariance(ix, iy);
  f.cov_yy = s.moments.covariance(iy, iy);
  f.cep50_m = g.radius(f.mean_x_m, f.mean_y_m, 0.5);
  f.cep95_m = g.radius(f.mean_x_m, f.mean_y_m, 0.95);
  return f;
}

std::string format_summary_report(const CampaignSummary& s) {
  const CampaignIdentity& id = s.header.id;
  std::string r = "# chutedyn montecarlo summary: " + id.case_name + "\n";
  r += "# " + std::to_string(id.runs) + " runs, seed " + std::to_string(id.seed) + ", sigma " +
       formatted("%g", id.sigma) + ", sigma_theta " + formatted("%g", id.sigma_theta_deg) + " deg";
  if (s.header.count > 1 || s.shards_merged > 1)
    r += ", " + std::to_string(std::max(s.header.count, s.shards_merged)) + " shards";
  r += "; duration " + formatted("%g", id.duration_s) + " s; no per-run records (summary)\n";
  if (s.header.count > 1)
    r += "# shard " + std::to_string(s.header.index) + " of " + std::to_string(s.header.count) +
         " alone\n";
  r += "runs: " + std::to_string(s.flown) + " flown, " + std::to_string(s.ok) + " ok, " +
       std::to_string(s.flown - s.ok) + " failed";
  if (s.first_failed_run >= 0)
    r += " (first: run " + std::to_string(s.first_failed_run) + ": " + s.first_error + ")";
  r += "; " + std::to_string(s.landed) + " of the ok runs landed\n\n";
  const Comoments& m = s.moments;
  char line[200];
  std::snprintf(line, sizeof line, "%-36s %14s %14s %14s %14s\n", "variable", "mean", "sd", "min",
                "max");
  r += line;
  for (std::size_t i = 0; i < s.variables.size(); ++i) {
    std::snprintf(line, sizeof line, "%-36s %14.6g %14.6g %14.6g %14.6g\n", s.variables[i].c_str(),
                  m.mean[i], std::sqrt(m.covariance(i, i)), m.min[i], m.max[i]);
    r += line;
  }
  for (const bool unguided : {false, true}) {
    if (unguided && !s.header.guided) break;
    const LandingFootprint f = summary_footprint(s, unguided);
    const double a = f.cov_xx, b = f.cov_xy, d = f.cov_yy;
    const double mid = (a + d) / 2, rad = std::hypot((a - d) / 2, b);
    const double major = std::sqrt(std::max(0.0, mid + rad)),
                 minor = std::sqrt(std::max(0.0, mid - rad));
    const double angle = rad_to_deg(0.5 * std::atan2(2 * b, a - d));  // from north toward east
    r += std::string("\n") + (unguided ? "unguided " : "") +
         "landing footprint (x1 north, y1 east; m):\n";
    r += "  mean point " + formatted("%.3f", f.mean_x_m) + ", " + formatted("%.3f", f.mean_y_m) +
         "; sd " + formatted("%.3f", std::sqrt(a)) + ", " + formatted("%.3f", std::sqrt(d)) +
         "; covariance xy " + formatted("%.6g", b) + " m^2\n";
    r += "  1-sigma ellipse: semi-axes " + formatted("%.3f", major) + " and " +
         formatted("%.3f", minor) + ", the major " + formatted("%.1f", angle) +
         " deg from north toward east\n";
    if (s.header.guided)
      r += "  mean point from the target " +
           formatted("%.3f", std::hypot(f.mean_x_m - s.header.target_x_m,
                                        f.mean_y_m - s.header.target_y_m)) +
           "\n";
    r += "  CEP50 " + formatted("%.2f", f.cep50_m) + ", CEP95 " + formatted("%.2f", f.cep95_m) +
         " about the mean point (histogram of " + formatted("%g", s.cell_m) +
         " m cells: each within " + formatted("%.3g", s.cell_m / std::sqrt(2.0)) +
         " m of the value from every run)\n";
  }
  // Correlations of each input with the drift and the descent rate.
  const std::size_t k = s.header.input_names.size();
  if (k > 0 && m.n > 1) {
    std::snprintf(line, sizeof line, "\n%-38s %16s %14s\n",
                  "correlation of each input with:", "descent_rate_m_s", "drift_m");
    r += line;
    const auto corr = [&](std::size_t i, std::size_t j) {
      const double den = std::sqrt(m.c[i * m.dimension() + i] * m.c[j * m.dimension() + j]);
      return den > 0 ? m.c[i * m.dimension() + j] / den : 0.0;
    };
    for (std::size_t i = 0; i < k; ++i) {
      std::snprintf(line, sizeof line, "  %-36s %16.3f %14.3f\n", s.variables[i].c_str(),
                    corr(i, k + 0), corr(i, k + 3));
      r += line;
    }
  }
  return r;
}

}  // namespace chutedyn::host
