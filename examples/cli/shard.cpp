#include "shard.hpp"

namespace chutedyn::host {
namespace {

constexpr const char* kShardMagic = "chutedyn-montecarlo-shard 1";
// A shard holds every run of its part, so a campaign of shards is bounded
// by the per-run CSV's 10^6 runs (monte_carlo).
constexpr double kMaxShardRuns = 1e6;

struct Shard {
  std::string path;
  CampaignHeader header;
  std::vector<std::pair<int, MonteCarloRun>> runs;
};

bool read_shard(const std::string& path, Shard& s, std::string& error) {
  s = Shard{};
  s.path = path;
  int line_no = 0;
  bool ended = false;
  const auto bad = [&](const std::string& why) {
    error = path + ":" + std::to_string(line_no) + ": " + why;
    return false;
  };
  int next_run = -1;
  CampaignHeader& h = s.header;
  const auto take = [&](const std::string& line) -> bool {
    ++line_no;
    if (ended) return bad("text after the end line");
    if (line_no <= kCampaignHeaderLines) {
      std::string why;
      if (!read_campaign_header_line(line_no, line, kShardMagic, "shard", kMaxShardRuns, h, why))
        return bad(why);
      next_run = h.index;
      return true;
    }
    const std::vector<std::string> t = campaign_split(line);
    if (t[0] == "end") {
      std::uint64_t n = 0;
      if (t.size() != 2 || !campaign_parse_whole(t[1], kMaxShardRuns, n) || n != s.runs.size())
        return bad("the end line does not count the runs above it");
      const int own = (h.id.runs - h.index + h.count - 1) / h.count;
      if (static_cast<int>(n) != own)
        return bad("holds " + std::to_string(n) + " runs; shard " + std::to_string(h.index) +
                   " of " + std::to_string(h.count) + " has " + std::to_string(own));
      ended = true;
      return true;
    }
    if (t[0] != "run") return bad("expected a run line or the end line");
    const std::size_t metrics = h.guided ? 14 : 7;
    if (t.size() != 3 + h.input_names.size() + metrics + 1) return bad("a run line's length");
    std::uint64_t i = 0;
    if (!campaign_parse_whole(t[1], kMaxShardRuns, i) || static_cast<int>(i) != next_run ||
        next_run >= h.id.runs)
      return bad("run " + t[1] + " is not this shard's next run (" + std::to_string(next_run) +
                 ")");
    next_run += h.count;
    if (t[2] != "0" && t[2] != "1") return bad("a run's ok is not 0 or 1");
    MonteCarloRun run;
    run.flown = true;
    run.ok = t[2] == "1";
    std::size_t k = 3;
    for (std::size_t n = 0; n < h.input_names.size(); ++n, ++k) {
      double v = 0;
      if (!campaign_parse_double(t[k], v)) return bad("a run's input is not a number");
      run.inputs.push_back(v);
    }
    for (DropMetrics* m : {&run.metrics, &run.unguided}) {
      if (m == &run.unguided && !h.guided) break;
      double* fields[] = {&m->descent_rate_m_s, &m->amplitude_deg, &m->period_s,
                          &m->drift_m,          &m->landing_x_m,   &m->landing_y_m};
      for (double* f : fields)
        if (!campaign_parse_double(t[k++], *f)) return bad("a run's metric is not a number");
      if (t[k] != "0" && t[k] != "1") return bad("a run's landed is not 0 or 1");
      m->landed = t[k++] == "1";
    }
    if (t[k] != "-" && !campaign_unescape(t[k], run.error)) return bad("a run's error text");
    s.runs.emplace_back(static_cast<int>(i), std::move(run));
    return true;
  };
  if (!for_each_campaign_line(path, take, error)) return false;
  if (line_no == 0) {
    error = path + ": empty: not a shard file";
    return false;
  }
  if (!ended) {
    error = path + ": no end line: the file is cut short";
    return false;
  }
  return true;
}

}  // namespace

std::string format_shard(const CampaignIdentity& id, const MonteCarloOptions& o,
                         const MonteCarloResult& r) {
  CampaignHeader h;
  h.id = id;
  h.index = o.shard_index;
  h.count = o.shard_count;
  h.guided = r.guided;
  h.target_x_m = r.target_x_m;
  h.target_y_m = r.target_y_m;
  h.release_x_m = r.release_x_m;
  h.release_y_m = r.release_y_m;
  h.input_names = r.input_names;
  std::string s = format_campaign_header(kShardMagic, h);
  const auto number = campaign_number;
  std::size_t lines = 0;
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const MonteCarloRun& run = r.runs[i];
    if (!run.flown) continue;
    s += "run " + std::to_string(i) + (run.ok ? " 1" : " 0");
    for (const double v : run.inputs)
      s += " " + number(v);
    for (const DropMetrics* m : {&run.metrics, &run.unguided}) {
      if (m == &run.unguided && !r.guided) break;
      for (const double v : {m->descent_rate_m_s, m->amplitude_deg, m->period_s, m->drift_m,
                             m->landing_x_m, m->landing_y_m})
        s += " " + number(v);
      s += m->landed ? " 1" : " 0";
    }
    s += " " + (run.ok ? std::string("-") : campaign_escape(run.error)) + "\n";
    ++lines;
  }
  s += "end " + std::to_string(lines) + "\n";
  return s;
}

bool merge_shards(const std::vector<std::string>& paths, CampaignIdentity& id,
                  MonteCarloResult& out, std::string& error, const ProgressCallback& progress) {
  out = MonteCarloResult{};
  if (paths.empty()) {
    error = "merge: no shard files given";
    return false;
  }
  std::vector<Shard> shards(paths.size());
  std::vector<const CampaignHeader*> headers;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    if (!read_shard(paths[k], shards[k], error)) return false;
    headers.push_back(&shards[k].header);
    if (progress) progress(k + 1, paths.size());
  }
  std::vector<std::size_t> order;
  if (!order_campaign_parts(paths, headers, "shard", {}, order, error)) return false;
  const CampaignHeader& first = shards[0].header;
  id = first.id;
  out.input_names = first.input_names;
  out.guided = first.guided;
  out.target_x_m = first.target_x_m;
  out.target_y_m = first.target_y_m;
  out.release_x_m = first.release_x_m;
  out.release_y_m = first.release_y_m;
  out.duration_s = first.id.duration_s;
  out.runs.resize(static_cast<std::size_t>(first.id.runs));
  for (Shard& s : shards)
    for (auto& [i, run] : s.runs)
      out.runs[static_cast<std::size_t>(i)] = std::move(run);
  out.threads_used = 0;
  return true;
}

}  // namespace chutedyn::host
