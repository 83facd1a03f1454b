// chutedyn: command-line front end of the library.
//
//   chutedyn run CASE.json [-o OUT.csv] [--scalar float|double] [--step H]
//                [--adaptive TOL] [--table INTERVAL] [--plot PREFIX]
//   chutedyn compare CASE.json CASE.json... --plot PREFIX [--scalar float|double]
//   chutedyn diff A.csv B.csv [--position-m P] [--velocity-m-s V] [--rate-deg-s R]
//                 [--angle-deg A]
//   chutedyn animate RUN.csv -o OUT.svg [--payload-distance L] [--frames N]
//   chutedyn modes CASE.json [--controls A1,...,AN]
//   chutedyn sensitivity CASE.json [--fraction F] [-o OUT.csv]
//   chutedyn montecarlo CASE.json [--runs N] [--seed S] [--sigma F] [--sigma-theta-deg D]
//                       [--threads T] [--duration T] [--shard K/M] [-o OUT.csv] [--plot PREFIX]
//   chutedyn merge SHARD... [-o OUT.csv] [--plot PREFIX] [--case CASE.json --geojson F --kml F]
//   chutedyn identify CASE.json DROP.csv --fit NAME[,NAME...] [--sigma COLUMN=V,...]
//                     [--bounds NAME=LO:HI,...] [--loss huber|cauchy|none[:K]] [-o FIT.json]
//                     [--plot PREFIX]
//   chutedyn help [COMMAND]
// (usage.cpp has each command's usage.)
//
// A command's files are written whole or not at all: each is checked
// before any work starts, staged next to its target and renamed into
// place only when every one of them is ready (output_set.hpp says which
// targets are refused and what happens to links and permissions).
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "animate.hpp"
#include "campaign_summary.hpp"
#include "case_file.hpp"
#include "chutedyn/port/host/text_file.hpp"
#include "csv_diff.hpp"
#include "dispersion.hpp"
#ifdef CHUTEDYN_HAVE_CERES
#include "identify.hpp"
#endif
#include "map_output.hpp"
#include "modes.hpp"
#include "output_set.hpp"
#include "plot.hpp"
#include "progress.hpp"
#include "run_case.hpp"
#include "shard.hpp"
#include "usage.hpp"

namespace {

constexpr int kExitUsage = 2;   // bad command line or case file
constexpr int kExitRun = 3;     // the simulation stopped with a status
constexpr int kExitOutput = 4;  // an output refused or not written, or stdout failed

// The command being run: its usage follows its errors.
std::string g_command;

int usage_error(const std::string& message) {
  const std::string usage = chutedyn::host::command_usage(g_command);
  std::fprintf(stderr, "chutedyn: %s\n%s", message.c_str(),
               usage.empty() ? chutedyn::host::short_usage().c_str() : usage.c_str());
  return kExitUsage;
}

// A finite decimal number, the whole of text: strtod alone also takes
// "inf", "nan" and hexadecimal ("0x5"), none of which an option means.
bool parse_number(const char* text, double& out) {
  if (std::strpbrk(text, "xX") != nullptr) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text, &end);
  return end != text && *end == '\0' && errno == 0 && std::isfinite(out);
}

// Adds an output to the set; false (its message printed) if it is refused.
// Reads a case; false after printing the reader's message (exit 2 follows).
bool read_case(const std::string& path, chutedyn::host::Case& c) {
  std::string error;
  if (chutedyn::host::load_case(path, c, error)) return true;
  std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
  return false;
}

bool stage(chutedyn::host::OutputSet& outputs, const std::string& target, std::string& staged) {
  std::string error;
  if (outputs.add(target, staged, error)) return true;
  std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
  return false;
}

// The files a case reads (itself, its table or grid, its soundings): never
// an output.
void add_case_inputs(chutedyn::host::OutputSet& outputs, const chutedyn::host::Case& c) {
  for (const std::string& file : chutedyn::host::case_input_files(c))
    outputs.add_input(file);
}

bool stage_plots(chutedyn::host::OutputSet& outputs, const std::string& prefix,
                 chutedyn::host::PlotFiles& staged) {
  return stage(outputs, prefix + "-trajectory.png", staged.trajectory_png) &&
         stage(outputs, prefix + "-attitude.png", staged.attitude_png);
}

// Writes content to a staged output, or commits the set: false with the
// message printed.
bool write_staged(const std::string& staged, const std::string& content) {
  std::string error;
  if (chutedyn::host::OutputSet::write(staged, content, error)) return true;
  std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
  return false;
}
bool commit(chutedyn::host::OutputSet& outputs) {
  std::string error;
  if (outputs.commit(error)) return true;
  std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
  return false;
}

// The map files of a command (--geojson, --kml): staged with the others.
struct MapFiles {
  std::string geojson, kml;                // targets (empty: not asked for)
  std::string staged_geojson, staged_kml;  // where they are written
  bool any() const { return !geojson.empty() || !kml.empty(); }
  // Takes `--geojson FILE` or `--kml FILE`; false for any other option
  // (or no FILE), which is then not consumed.
  bool take(const std::string& option, const char* file) {
    std::string* target = option == "--geojson" ? &geojson : option == "--kml" ? &kml : nullptr;
    if (target == nullptr || file == nullptr) return false;
    *target = file;
    return true;
  }
};

// The maps place the drop on the Earth: the case must give its release
// point. Exit 2 with the command's name when it does not.
bool maps_placed(const MapFiles& m, const chutedyn::host::Case& c, const char* command) {
  if (!m.any() || c.release.given) return true;
  (void)usage_error(std::string(command) +
                    "--geojson and --kml need the case's release point (release.*)");
  return false;
}

bool stage_maps(chutedyn::host::OutputSet& outputs, MapFiles& m) {
  return (m.geojson.empty() || stage(outputs, m.geojson, m.staged_geojson)) &&
         (m.kml.empty() || stage(outputs, m.kml, m.staged_kml));
}

bool write_maps(const MapFiles& m, const chutedyn::host::MapLayer& layer) {
  using namespace chutedyn::host;
  return (m.geojson.empty() || write_staged(m.staged_geojson, format_geojson(layer))) &&
         (m.kml.empty() || write_staged(m.staged_kml, format_kml(layer)));
}

// A run's two plots under a prefix, staged.

constexpr int kExitDifferent = 5;  // diff: outside the tolerances

int diff(int argc, char** argv) {
  using namespace chutedyn::host;
  if (argc < 4) return usage_error("diff: expected two CSV files");
  CsvTolerances tol;
  for (int i = 4; i < argc; i += 2) {  // option, value
    const std::string arg = argv[i];
    double* target = arg == "--position-m"     ? &tol.position_m
                     : arg == "--velocity-m-s" ? &tol.velocity_m_s
                     : arg == "--rate-deg-s"   ? &tol.rate_deg_s
                     : arg == "--angle-deg"    ? &tol.angle_deg
                     : arg == "--control"      ? &tol.control_position
                                               : nullptr;
    if (target == nullptr || i + 1 >= argc || !parse_number(argv[i + 1], *target) ||
        !(*target >= 0))
      return usage_error("diff: unknown option or bad tolerance '" + arg + "'");
  }
  std::string text[2], error;
  for (int k = 0; k < 2; ++k) {
    if (!chutedyn::port::host::read_text_file(argv[2 + k], text[k], error)) {
      std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
      return kExitUsage;
    }
  }
  const CsvDiffResult r = diff_csv(text[0], text[1], tol);
  std::fputs(r.report.c_str(), stdout);
  if (!r.report.empty() && r.report.back() != '\n') std::fputc('\n', stdout);
  if (!r.comparable) return kExitUsage;
  return r.within ? 0 : kExitDifferent;
}

int animate(int argc, char** argv) {
  using namespace chutedyn::host;
  if (argc < 3) return usage_error("animate: expected a CSV file");
  AnimationOptions options;
  std::string out;
  for (int i = 3; i < argc; i += 2) {
    const std::string arg = argv[i];
    double v = 0;
    if (i + 1 >= argc) return usage_error("animate: " + arg + " needs a value");
    if (arg == "-o") {
      out = argv[i + 1];
    } else if (arg == "--payload-distance" && parse_number(argv[i + 1], v) && v > 0) {
      options.payload_distance_m = v;
    } else if (arg == "--frames" && parse_number(argv[i + 1], v) && v >= 2 && v <= 100000) {
      options.max_frames = static_cast<int>(v);
    } else {
      return usage_error("animate: unknown option or bad value '" + arg + "'");
    }
  }
  if (out.empty()) return usage_error("animate: -o OUT.svg is required");
  OutputSet outputs;
  outputs.add_input(argv[2]);
  std::string staged;
  if (!stage(outputs, out, staged)) return kExitOutput;
  std::string text, svg, error;
  if (!chutedyn::port::host::read_text_file(argv[2], text, error)) {
    std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
    return kExitUsage;
  }
  if (!animate_svg(text, options, svg, error)) {
    std::fprintf(stderr, "chutedyn: %s: %s\n", argv[2], error.c_str());
    return kExitUsage;
  }
  if (!write_staged(staged, svg) || !commit(outputs)) return kExitOutput;
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

int modes(int argc, char** argv) {
  using namespace chutedyn::host;
  if (argc != 3 && !(argc == 5 && std::strcmp(argv[3], "--controls") == 0))
    return usage_error("modes: expected one case file and at most --controls A1,...,AN");
  Case c;
  std::string error;
  if (!read_case(argv[2], c)) return kExitUsage;
  std::vector<double> positions;
  if (argc == 5) {
    const std::string list = argv[4];
    size_t start = 0;
    while (start <= list.size()) {
      const size_t comma = std::min(list.find(',', start), list.size());
      double a = 0;
      if (!parse_number(list.substr(start, comma - start).c_str(), a) || !(a >= -1 && a <= 1))
        return usage_error("modes: --controls: each position a number in [-1, 1]");
      positions.push_back(a);
      start = comma + 1;
    }
    if (positions.size() != c.controls.channels.size())
      return usage_error("modes: --controls: give one position per channel of the case (" +
                         std::to_string(c.controls.channels.size()) + ")");
  }
  std::vector<TrimModes> trims;
  std::vector<Authority> authority;
  const bool found =
      positions.empty() ? find_trims(c, trims, error) : find_glides(c, positions, trims, error);
  if (!found || !control_authority(c, authority, error)) {
    std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
    return kExitUsage;
  }
  std::string report = format_modes(c, trims);
  if (!authority.empty()) report += format_authority(authority);
  std::fputs(report.c_str(), stdout);
  return 0;
}

int sensitivity(int argc, char** argv) {
  using namespace chutedyn::host;
  if (argc < 3) return usage_error("sensitivity: expected a case file");
  double fraction = 0.05;
  std::string out;
  for (int i = 3; i < argc; i += 2) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) return usage_error("sensitivity: " + arg + " needs a value");
    if (arg == "-o") {
      out = argv[i + 1];
    } else if (arg == "--fraction" && parse_number(argv[i + 1], fraction)) {
    } else {
      return usage_error("sensitivity: unknown option or bad value '" + arg + "'");
    }
  }
  Case c;
  std::string error;
  SensitivityResult r;
  if (!read_case(argv[2], c)) return kExitUsage;
  if (!(fraction > 0 && fraction < 0.5)) return usage_error("--fraction: must be in (0, 0.5)");
  OutputSet outputs;
  add_case_inputs(outputs, c);
  std::string staged;
  if (!out.empty() && !stage(outputs, out, staged)) return kExitOutput;
  Progress progress = Progress::on_stderr("sensitivity", "inputs");
  const bool flown = sensitivity(c, fraction, r, error, [&](std::size_t done, std::size_t total) {
    progress.update(done, total);
  });
  progress.finish();
  if (!flown) {
    std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
    return kExitRun;
  }
  if (!out.empty() && (!write_staged(staged, format_sensitivity_csv(r)) || !commit(outputs)))
    return kExitOutput;
  std::fputs(format_sensitivity_report(c, r).c_str(), stdout);
  return 0;
}

// chutedyn identify CASE.json DROP.csv --fit NAME[,NAME...] [--sigma COLUMN=V,...]
//   [--bounds NAME=LO:HI,...] [--loss huber|cauchy|none[:K]] [--no-continuation]
//   [--max-iterations N] [-o FIT.json] [--plot PREFIX]
int identify(int argc, char** argv) {
#ifdef CHUTEDYN_HAVE_CERES
  using namespace chutedyn::host;
  if (argc < 4) return usage_error("identify: expected a case file and a recorded drop");
  IdentifyOptions o;
  std::string out, plot;
  const auto list = [](const std::string& text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = text.find(',', start);
      items.push_back(text.substr(start, comma == std::string::npos ? comma : comma - start));
      if (comma == std::string::npos) return items;
      start = comma + 1;
    }
  };
  for (int i = 4; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--no-continuation") {
      o.continuation = false;
      continue;
    }
    if (i + 1 >= argc) return usage_error("identify: " + arg + " needs a value");
    const std::string v = argv[++i];
    if (arg == "--fit") {
      o.fit = list(v);
    } else if (arg == "--sigma" || arg == "--bounds") {
      for (const std::string& item : list(v)) {
        const std::size_t eq = item.find('=');
        const std::string name = item.substr(0, eq == std::string::npos ? item.size() : eq);
        const std::string value = eq == std::string::npos ? "" : item.substr(eq + 1);
        if (arg == "--sigma") {
          double x = 0;
          if (!parse_number(value.c_str(), x) || !(x > 0))
            return usage_error("--sigma: expected COLUMN=VALUE with VALUE > 0, not '" + item + "'");
          o.sigma[name] = x;
        } else {
          const std::size_t colon = value.find(':');
          double lo = 0, hi = 0;
          if (colon == std::string::npos || !parse_number(value.substr(0, colon).c_str(), lo) ||
              !parse_number(value.substr(colon + 1).c_str(), hi))
            return usage_error("--bounds: expected NAME=LO:HI, not '" + item + "'");
          o.bounds[name] = {lo, hi};
        }
      }
    } else if (arg == "--loss") {
      const std::size_t colon = v.find(':');
      o.loss = v.substr(0, colon);
      if (colon != std::string::npos &&
          (!parse_number(v.substr(colon + 1).c_str(), o.loss_scale) || !(o.loss_scale > 0)))
        return usage_error("--loss: the scale after ':' must be a positive number");
    } else if (arg == "--max-iterations") {
      double x = 0;
      if (!parse_number(v.c_str(), x) || x != std::floor(x) || x < 1 || x > 10000)
        return usage_error("--max-iterations: a whole number 1..10000");
      o.max_iterations = static_cast<int>(x);
    } else if (arg == "-o") {
      out = v;
    } else if (arg == "--plot") {
      plot = v;
    } else {
      return usage_error("identify: unknown option '" + arg + "'");
    }
  }
  Case c;
  if (!read_case(argv[2], c)) return kExitUsage;
  RecordedDrop drop;
  std::string error;
  if (!load_recorded_drop(argv[3], drop, error)) {
    std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
    return kExitUsage;
  }
  // FIT.json, the fitted case beside it (FIT.case.json) and its table.
  const std::string stem = out.size() > 5 && out.compare(out.size() - 5, 5, ".json") == 0
                               ? out.substr(0, out.size() - 5)
                               : out;
  const std::string case_out = stem + ".case.json", table_out = stem + ".table.csv";
  OutputSet outputs;
  add_case_inputs(outputs, c);
  outputs.add_input(argv[3]);
  std::string staged_fit, staged_case, staged_table, staged_fit_png, staged_residuals_png;
  if (!out.empty() && !(stage(outputs, out, staged_fit) && stage(outputs, case_out, staged_case)))
    return kExitOutput;
  if (!plot.empty() && !(stage(outputs, plot + "-fit.png", staged_fit_png) &&
                         stage(outputs, plot + "-residuals.png", staged_residuals_png)))
    return kExitOutput;
  IdentifyResult r;
  // The inputs' checks are named input errors (exit 2); a fit that could
  // not fly is a run failure (exit 3).
  if (!identify(c, drop, o, r, error, [](const std::string& line) {
        std::fprintf(stderr, "identify: %s\n", line.c_str());
      })) {
    std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
    return error.rfind("the fitted case", 0) == 0 || error.rfind("the case with", 0) == 0
               ? kExitRun
               : kExitUsage;
  }
  if (!out.empty()) {
    std::string case_json, table_csv;
    const std::string table_name = std::filesystem::path(table_out).filename().string();
    if (!fitted_case_text(c, r, table_name, case_json, table_csv, error)) {
      std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
      return kExitOutput;
    }
    if (!table_csv.empty() && !stage(outputs, table_out, staged_table)) return kExitOutput;
    if (!write_staged(staged_fit, format_fit_json(r)) || !write_staged(staged_case, case_json) ||
        (!table_csv.empty() && !write_staged(staged_table, table_csv)))
      return kExitOutput;
  }
  if (!plot.empty() && !write_fit_plots(drop, r, staged_fit_png, staged_residuals_png, error)) {
    std::fprintf(stderr, "chutedyn: --plot: %s\n", error.c_str());
    return kExitOutput;
  }
  if (!commit(outputs)) return kExitOutput;
  std::fputs(format_fit_report(r).c_str(), stdout);
  return 0;
#else
  (void)argc;
  (void)argv;
  std::fprintf(stderr,
               "chutedyn: identify: this build has no Ceres Solver (apt-get install "
               "libceres-dev, then configure again)\n");
  return kExitUsage;
#endif
}

// The staged outputs of a whole campaign: each empty if not asked for.
struct CampaignOutputs {
  std::string csv, footprint_png, importance_png;
};

// Stages -o OUT (a CSV or a shard file) and --plot PREFIX's two PNGs.
bool stage_campaign(chutedyn::host::OutputSet& outputs, const std::string& out,
                    const std::string& prefix, CampaignOutputs& staged) {
  return (out.empty() || stage(outputs, out, staged.csv)) &&
         (prefix.empty() || (stage(outputs, prefix + "-footprint.png", staged.footprint_png) &&
                             stage(outputs, prefix + "-importance.png", staged.importance_png)));
}

// A whole campaign's end (montecarlo unsharded, merge): its CSV, plots and
// maps (maps: montecarlo's, or none) written and committed as one set,
// then the report on stdout; the exit code.
int finish_campaign(chutedyn::host::OutputSet& outputs, const CampaignOutputs& staged,
                    const MapFiles* maps, const chutedyn::host::Case& c,
                    const chutedyn::host::MonteCarloResult& r) {
  using namespace chutedyn::host;
  std::string error;
  if (!staged.csv.empty() && !write_staged(staged.csv, format_monte_carlo_csv(r)))
    return kExitOutput;
  if (!staged.footprint_png.empty() &&
      !plot_monte_carlo(staged.footprint_png, staged.importance_png, c, r, error)) {
    std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
    return kExitOutput;
  }
  if (maps != nullptr && maps->any()) {
    MapLayer layer;
    if (!footprint_map(c, r, layer, error)) {
      std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
      return kExitRun;
    }
    if (!write_maps(*maps, layer)) return kExitOutput;
  }
  if (!commit(outputs)) return kExitOutput;
  std::fputs(format_monte_carlo_report(c, r).c_str(), stdout);
  return 0;
}

// montecarlo --summary FILE: the campaign's (or the shard's) statistics
// into FILE, no run kept; the report on stdout for a whole campaign.
int montecarlo_summary(const char* case_path, const chutedyn::host::MonteCarloOptions& o,
                       const std::string& summary, double cell_m, const std::string& out,
                       const std::string& prefix, const MapFiles& maps) {
  using namespace chutedyn::host;
  if (!out.empty() || !prefix.empty() || maps.any())
    return usage_error(
        "montecarlo: --summary keeps no run: -o, --plot, --geojson and --kml need the runs");
  Case c;
  std::string error;
  if (!read_case(case_path, c)) return kExitUsage;
  OutputSet outputs;
  add_case_inputs(outputs, c);
  std::string staged;
  if (!stage(outputs, summary, staged)) return kExitOutput;
  const auto started = std::chrono::steady_clock::now();
  Progress progress = Progress::on_stderr("montecarlo", "runs");
  CampaignSummary s;
  const bool flown = monte_carlo_summary(
      c, o, cell_m, s, error,
      [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  progress.finish();
  if (!flown) return usage_error(error);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (s.ok == 0) {
    std::fprintf(stderr, "chutedyn: montecarlo: all %llu runs failed; run %lld: %s\n",
                 static_cast<unsigned long long>(s.flown),
                 static_cast<long long>(s.first_failed_run), s.first_error.c_str());
    return kExitRun;
  }
  std::fprintf(stderr, "chutedyn: montecarlo: %llu runs in %.2f s\n",
               static_cast<unsigned long long>(s.flown), seconds);
  if (!write_staged(staged, format_summary_file(s)) || !commit(outputs)) return kExitOutput;
  if (o.shard_count > 1) {
    std::printf(
        "# chutedyn montecarlo: %s, summary of shard %d of %d: %llu of %d runs, %llu "
        "failed\n",
        c.name.c_str(), o.shard_index, o.shard_count, static_cast<unsigned long long>(s.flown),
        o.runs, static_cast<unsigned long long>(s.flown - s.ok));
    return 0;
  }
  std::fputs(format_summary_report(s).c_str(), stdout);
  return 0;
}

int montecarlo(int argc, char** argv) {
  using namespace chutedyn::host;
  if (argc < 3) return usage_error("montecarlo: expected a case file");
  MonteCarloOptions o;
  std::string out, prefix;
  bool sharded = false;  // --shard given (0/1 too: a shard file of every run)
  std::string summary;   // --summary FILE: statistics only (campaign_summary.hpp)
  double cell_m = 1;
  MapFiles maps;
  for (int i = 3; i < argc; i += 2) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) return usage_error("montecarlo: " + arg + " needs a value");
    double v = 0;
    const bool number = parse_number(argv[i + 1], v);
    const bool whole = number && v == std::floor(v) && v >= 0 && v < 1e15;
    if (arg == "-o") {
      out = argv[i + 1];
    } else if (arg == "--plot") {
      prefix = argv[i + 1];
    } else if (maps.take(arg, argv[i + 1])) {  // --geojson, --kml
    } else if (arg == "--summary") {
      summary = argv[i + 1];
    } else if (arg == "--cell-m" && number) {
      cell_m = v;
    } else if (arg == "--runs" && whole && v >= 1 && v <= kMaxSummaryRuns) {
      o.runs = static_cast<int>(v);
    } else if (arg == "--seed" && whole) {
      o.seed = static_cast<std::uint64_t>(v);
    } else if (arg == "--sigma" && number) {
      o.sigma = v;
    } else if (arg == "--sigma-theta-deg" && number) {
      o.sigma_theta_deg = v;
    } else if (arg == "--sigma-wind-direction-deg" && number) {
      o.sigma_wind_direction_deg = v;
    } else if (arg == "--lanes") {  // checked by monte_carlo against the flyers
      o.lanes = argv[i + 1];
    } else if (arg == "--threads" && whole && v >= 1 && v <= 256) {
      o.threads = static_cast<int>(v);
    } else if (arg == "--duration" && number && v > 0) {
      o.duration_s = v;
    } else if (arg == "--shard") {
      // K/M, whole numbers: 0 <= K < M (monte_carlo checks M against --runs).
      const std::string t = argv[i + 1];
      const auto slash = t.find('/');
      double k = -1, m = 0;
      if (slash == std::string::npos || !parse_number(t.substr(0, slash).c_str(), k) ||
          !parse_number(t.substr(slash + 1).c_str(), m) || k != std::floor(k) ||
          m != std::floor(m) || k < 0 || m < 1 || k >= m || m > 1e6)
        return usage_error("montecarlo: --shard: expected K/M with 0 <= K < M (e.g. 0/4)");
      o.shard_index = static_cast<int>(k);
      o.shard_count = static_cast<int>(m);
      sharded = true;
    } else {
      return usage_error("montecarlo: unknown option or bad value '" + arg + "'");
    }
  }
  if (!summary.empty()) return montecarlo_summary(argv[2], o, summary, cell_m, out, prefix, maps);
  if (sharded && out.empty()) return usage_error("montecarlo: --shard needs -o SHARD");
  if (sharded && (!prefix.empty() || maps.any()))
    return usage_error("montecarlo: --plot, --geojson and --kml are for the whole campaign");
  Case c;
  std::string error;
  MonteCarloResult r;
  if (!read_case(argv[2], c)) return kExitUsage;
  OutputSet outputs;
  add_case_inputs(outputs, c);
  CampaignOutputs staged;
  if (!stage_campaign(outputs, out, prefix, staged)) return kExitOutput;
  if (!maps_placed(maps, c, "montecarlo: ")) return kExitUsage;
  if (!stage_maps(outputs, maps)) return kExitOutput;
  const auto started = std::chrono::steady_clock::now();
  Progress progress = Progress::on_stderr("montecarlo", "runs");
  const bool started_ok = monte_carlo(
      c, o, r, error, [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  progress.finish();
  if (!started_ok) return usage_error(error);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  // Means over no run would be zeros: when every run failed that is the
  // result, exit 3 with the first run's error, and nothing is written.
  std::size_t ok_runs = 0, flown = 0, first_flown = r.runs.size();
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    ok_runs += r.runs[i].ok ? 1u : 0u;
    flown += r.runs[i].flown ? 1u : 0u;
    if (r.runs[i].flown && first_flown == r.runs.size()) first_flown = i;
  }
  if (ok_runs == 0 && flown > 0) {
    std::fprintf(stderr, "chutedyn: montecarlo: all %zu runs failed; run %zu: %s\n", flown,
                 first_flown, r.runs[first_flown].error.c_str());
    return kExitRun;
  }
  std::fprintf(stderr, "chutedyn: montecarlo: %zu runs on %d threads in %.2f s", flown,
               r.threads_used, seconds);
  if (r.runs_in_lanes > 0)
    std::fprintf(stderr, " (%d of them in %s lanes)", r.runs_in_lanes, r.lanes);
  std::fputc('\n', stderr);
  if (sharded) {
    CampaignIdentity id;
    if (!campaign_identity(c, o, r.duration_s, id, error)) {
      std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
      return kExitUsage;
    }
    if (!write_staged(staged.csv, format_shard(id, o, r)) || !commit(outputs)) return kExitOutput;
    std::printf("# chutedyn montecarlo: %s, shard %d of %d: %zu of %d runs, %zu failed\n",
                c.name.c_str(), o.shard_index, o.shard_count, flown, o.runs, flown - ok_runs);
    return 0;
  }
  return finish_campaign(outputs, staged, &maps, c, r);
}

// merge SUMMARY... [-o MERGED]: the campaign's summary from its shards'
// summaries; the report on stdout, -o the merged summary file.
int merge_summary_files(const std::vector<std::string>& paths, const std::string& out,
                        const std::string& prefix) {
  using namespace chutedyn::host;
  if (!prefix.empty()) return usage_error("merge: --plot needs the runs; summaries keep none");
  OutputSet outputs;
  for (const std::string& p : paths)
    outputs.add_input(p);
  std::string staged;
  if (!out.empty() && !stage(outputs, out, staged)) return kExitOutput;
  CampaignSummary s;
  std::string error;
  Progress progress = Progress::on_stderr("merge", "summaries");
  const bool merged = merge_summaries(
      paths, s, error, [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  progress.finish();
  if (!merged) {
    std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
    return kExitUsage;
  }
  if (s.ok == 0) {
    std::fprintf(stderr, "chutedyn: merge: all %llu runs failed; run %lld: %s\n",
                 static_cast<unsigned long long>(s.flown),
                 static_cast<long long>(s.first_failed_run), s.first_error.c_str());
    return kExitRun;
  }
  if (!out.empty() && (!write_staged(staged, format_summary_file(s)) || !commit(outputs)))
    return kExitOutput;
  std::fputs(format_summary_report(s).c_str(), stdout);
  return 0;
}

int merge(int argc, char** argv) {
  using namespace chutedyn::host;
  std::vector<std::string> paths;
  std::string out, prefix, case_file;
  MapFiles maps;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if ((arg == "-o" || arg == "--plot") && has_value) {
      (arg == "-o" ? out : prefix) = argv[++i];
    } else if (arg == "--case" && has_value) {
      case_file = argv[++i];
    } else if (has_value && maps.take(arg, argv[i + 1])) {
      ++i;
    } else if (!arg.empty() && arg[0] == '-') {
      return usage_error("merge: unknown or incomplete option '" + arg + "'");
    } else {
      paths.push_back(arg);
    }
  }
  if (paths.empty()) return usage_error("merge: expected the shard files");
  if (maps.any() && case_file.empty())
    return usage_error("merge: --geojson and --kml need --case CASE.json (the shards' case)");
  if (!case_file.empty() && !maps.any())
    return usage_error("merge: --case is for --geojson and --kml");
  if (is_summary_file(paths[0])) {
    if (maps.any()) return usage_error("merge: maps need the runs; summaries keep none");
    return merge_summary_files(paths, out, prefix);
  }
  // The case of the maps: its release point and ground (the shards keep
  // its digest, which it must match).
  Case map_case;
  if (!case_file.empty() && !read_case(case_file, map_case)) return kExitUsage;
  if (!maps_placed(maps, map_case, "merge: ")) return kExitUsage;
  OutputSet outputs;
  for (const std::string& p : paths)
    outputs.add_input(p);
  if (!case_file.empty()) add_case_inputs(outputs, map_case);
  CampaignOutputs staged;
  if (!stage_campaign(outputs, out, prefix, staged) || !stage_maps(outputs, maps))
    return kExitOutput;
  CampaignIdentity id;
  MonteCarloResult r;
  std::string error;
  Progress progress = Progress::on_stderr("merge", "shards");
  const bool merged = merge_shards(paths, id, r, error, [&](std::size_t done, std::size_t total) {
    progress.update(done, total);
  });
  progress.finish();
  if (!merged) {
    std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
    return kExitUsage;
  }
  if (!case_file.empty()) {
    CampaignIdentity case_id;
    if (!campaign_identity(map_case, MonteCarloOptions{}, 0, case_id, error)) {
      std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
      return kExitUsage;
    }
    if (case_id.case_name != id.case_name || case_id.case_digest != id.case_digest)
      return usage_error("merge: --case " + case_file + " is not the shards' case: " +
                         (case_id.case_name != id.case_name
                              ? "name " + case_id.case_name + ", not " + id.case_name
                              : "case_digest " + case_id.case_digest + ", not " + id.case_digest));
  }
  Case c;  // what the report and the plots show of the case: its name
  c.name = id.case_name;
  std::size_t ok_runs = 0;
  for (const MonteCarloRun& run : r.runs)
    ok_runs += run.ok ? 1u : 0u;
  if (ok_runs == 0) {
    std::fprintf(stderr, "chutedyn: merge: all %zu runs failed; run 0: %s\n", r.runs.size(),
                 r.runs.front().error.c_str());
    return kExitRun;
  }
  if (maps.any()) return finish_campaign(outputs, staged, &maps, map_case, r);
  return finish_campaign(outputs, staged, nullptr, c, r);
}

// A case's name as a part of a file name: ASCII letters, digits, '.', '_'
// and '-' as they are, every other byte '_' (so never a path separator or a
// control character), at most 64 of them (a file name's limit is 255).
std::string file_name_part(const std::string& name) {
  constexpr std::size_t kMaxPart = 64;
  std::string part = name.substr(0, kMaxPart);
  for (char& c : part) {
    const bool kept = (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                      c == '.' || c == '_' || c == '-';
    if (!kept) c = '_';
  }
  return part;
}

int compare(int argc, char** argv, bool use_float) {
  using namespace chutedyn::host;
  std::vector<std::string> paths;
  std::string prefix;
  RunOptions options;
  options.use_float = use_float;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--plot" && i + 1 < argc) {
      prefix = argv[++i];
    } else if (arg == "--scalar" && i + 1 < argc) {
      const std::string v = argv[++i];
      if (v != "float" && v != "double") return usage_error("--scalar: expected float or double");
      options.use_float = v == "float";
    } else if (!arg.empty() && arg[0] == '-') {
      return usage_error("unknown or incomplete option '" + arg + "'");
    } else {
      paths.push_back(arg);
    }
  }
  if (paths.size() < 2) return usage_error("compare: give at least two case files");
  if (prefix.empty()) return usage_error("compare: --plot PREFIX is required");
  std::vector<Case> cases(paths.size());
  std::vector<RunOutput> runs(paths.size());
  std::vector<std::string> csv_paths(paths.size());
  std::string error;
  for (size_t i = 0; i < paths.size(); ++i) {
    if (!read_case(paths[i], cases[i])) return kExitUsage;
    csv_paths[i] = prefix + "-" + file_name_part(cases[i].name) + ".csv";
    for (size_t j = 0; j < i; ++j)
      if (csv_paths[j] == csv_paths[i])
        return usage_error("compare: " + paths[j] + " and " + paths[i] + " would both write " +
                           csv_paths[i] +
                           " (their cases' names give the same file name): rename one");
  }
  OutputSet outputs;
  for (const Case& c : cases)
    add_case_inputs(outputs, c);
  std::vector<std::string> staged_csvs(paths.size());
  for (size_t i = 0; i < paths.size(); ++i)
    if (!stage(outputs, csv_paths[i], staged_csvs[i])) return kExitOutput;
  PlotFiles staged_plots;
  if (!stage_plots(outputs, prefix, staged_plots)) return kExitOutput;
  for (size_t i = 0; i < paths.size(); ++i) {
    const RunStatus rs = run_case(cases[i], options, runs[i], error);
    if (rs != RunStatus::ok) {
      std::fprintf(stderr, "chutedyn: %s: %s\n", paths[i].c_str(), error.c_str());
      return rs == RunStatus::bad_input ? kExitUsage : kExitRun;
    }
  }
  std::vector<PlotSeries> series;
  for (size_t i = 0; i < paths.size(); ++i) {
    if (!write_staged(staged_csvs[i], format_csv(runs[i], options.use_float))) return kExitOutput;
    series.push_back(PlotSeries{cases[i].name, &runs[i]});
  }
  if (!write_plots(staged_plots, "comparison", series, error)) {
    std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
    return kExitOutput;
  }
  return commit(outputs) ? 0 : kExitOutput;
}

int dispatch(int argc, char** argv) {
  using namespace chutedyn::host;
  if (argc < 2) {
    std::fprintf(stderr, "chutedyn: expected a command\n%s", short_usage().c_str());
    return kExitUsage;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h") {
    std::fputs(short_usage().c_str(), stdout);
    return 0;
  }
  if (command == "--version") {
    std::printf("chutedyn %s (default scalar %s)\n", CHUTEDYN_VERSION_STRING, CHUTEDYN_SCALAR_NAME);
    return 0;
  }
  if (command == "help") {
    if (argc == 2) {
      std::fputs(short_usage().c_str(), stdout);
      return 0;
    }
    const std::string usage = command_usage(argv[2]);
    if (argc == 3 && !usage.empty()) {
      std::fputs(usage.c_str(), stdout);
      return 0;
    }
    g_command = "help";
    return usage_error(std::string("help: unknown command '") + argv[2] + "'");
  }
  if (command_usage(command).empty()) {
    const std::string guess = closest_command(command);
    std::fprintf(stderr, "chutedyn: unknown command '%s'%s\n%s", command.c_str(),
                 guess.empty() ? "" : ("; did you mean '" + guess + "'?").c_str(),
                 short_usage().c_str());
    return kExitUsage;
  }
  g_command = command;
  for (int i = 2; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(command_usage(command).c_str(), stdout);
      return 0;
    }
  if (command == "diff") return diff(argc, argv);
  if (command == "animate") return animate(argc, argv);
  if (command == "modes") return modes(argc, argv);
  if (command == "sensitivity") return sensitivity(argc, argv);
  if (command == "montecarlo") return montecarlo(argc, argv);
  if (command == "merge") return merge(argc, argv);
  if (command == "identify") return identify(argc, argv);
  if (command == "compare")
    return compare(argc, argv, std::strcmp(CHUTEDYN_SCALAR_NAME, "float") == 0);
  if (argc < 3) return usage_error("run: expected a case file");

  std::string case_path = argv[2], output_path, plot_prefix;
  MapFiles maps;
  RunOptions options;
  options.use_float = std::strcmp(CHUTEDYN_SCALAR_NAME, "float") == 0;
  for (int i = 3; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    const auto number_option = [&](double& out) {
      if (!has_value || !parse_number(argv[i + 1], out) || !(out > 0)) return false;
      ++i;
      return true;
    };
    if ((arg == "-o" || arg == "--output") && has_value) {
      output_path = argv[++i];
    } else if (arg == "--scalar" && has_value) {
      const std::string v = argv[++i];
      if (v != "float" && v != "double") return usage_error("--scalar: expected float or double");
      options.use_float = v == "float";
    } else if (arg == "--step") {
      if (!number_option(options.step_s)) return usage_error("--step: expected a number > 0");
    } else if (arg == "--adaptive") {
      if (!number_option(options.adaptive_tolerance))
        return usage_error("--adaptive: expected a tolerance > 0");
    } else if (arg == "--table") {
      if (!number_option(options.table_interval_s))
        return usage_error("--table: expected an interval > 0 in s");
    } else if (arg == "--plot" && has_value) {
      plot_prefix = argv[++i];
    } else if (has_value && maps.take(arg, argv[i + 1])) {
      ++i;
    } else {
      return usage_error("unknown or incomplete option '" + arg + "'");
    }
  }
  if (options.table_interval_s > 0 && output_path.empty())
    return usage_error("--table prints on stdout: give -o FILE for the CSV");

  Case c;
  std::string error;
  if (!read_case(case_path, c)) return kExitUsage;
  OutputSet outputs;
  add_case_inputs(outputs, c);
  std::string staged_csv;
  PlotFiles staged_plots;
  if (!output_path.empty() && !stage(outputs, output_path, staged_csv)) return kExitOutput;
  if (!plot_prefix.empty() && !stage_plots(outputs, plot_prefix, staged_plots)) return kExitOutput;
  if (!maps_placed(maps, c, "")) return kExitUsage;
  if (!stage_maps(outputs, maps)) return kExitOutput;
  RunOutput run;
  const RunStatus rs = run_case(c, options, run, error);
  if (rs != RunStatus::ok) {
    std::fprintf(stderr, "chutedyn: %s: %s\n", case_path.c_str(), error.c_str());
    return rs == RunStatus::bad_input ? kExitUsage : kExitRun;
  }
  if (run.table_range_left) {
    std::fprintf(stderr,
                 "chutedyn: note: the canopy's incidence went beyond the table's last angle; "
                 "mirrored coefficients were used there\n");
  }
  using namespace chutedyn;
  if ((run.wind_flags & wind_flag::profile_range_left) != 0u)
    std::fprintf(stderr,
                 "chutedyn: note: the wind profile's altitude range was left; its end "
                 "value was used there\n");
  if ((run.wind_flags & wind_flag::turbulence_altitude_limited) != 0u)
    std::fprintf(stderr,
                 "chutedyn: note: the Dryden model is defined from 10 to 1000 ft; outside "
                 "that the scales of the nearest limit were used\n");
  if ((run.wind_flags & wind_flag::turbulence_airspeed_floored) != 0u)
    std::fprintf(stderr,
                 "chutedyn: note: the airspeed fell below the Dryden airspeed floor; the "
                 "floor was used for the time constants\n");
  const std::string csv = format_csv(run, options.use_float);
  if (!output_path.empty() && !write_staged(staged_csv, csv)) return kExitOutput;
  if (!plot_prefix.empty() &&
      !write_plots(staged_plots, c.name, {PlotSeries{c.name, &run}}, error)) {
    std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
    return kExitOutput;
  }
  if (maps.any()) {
    MapLayer layer;
    if (!run_map(c, run, layer, error)) {
      std::fprintf(stderr, "chutedyn: %s\n", error.c_str());
      return kExitRun;
    }
    if (!write_maps(maps, layer)) return kExitOutput;
  }
  if (!commit(outputs)) return kExitOutput;
  if (output_path.empty()) std::fwrite(csv.data(), 1, csv.size(), stdout);
  if (options.table_interval_s > 0) std::fputs(format_out_table(c, run).c_str(), stdout);
  return 0;
}

// Every write to stdout is checked here: the stream's error flag is
// sticky, so a failed write at any point shows, and the flush and the close
// report what was still buffered (a full disk, /dev/full, a closed pipe).
// Then exit 4 with a message, whatever the command's own result was.
int finish_stdout(int code) {
  int first_errno = 0;
  const auto check = [&first_errno](bool ok) {
    if (!ok && first_errno == 0) first_errno = errno != 0 ? errno : EIO;
    return ok;
  };
  errno = 0;
  const bool flushed = check(std::fflush(stdout) == 0);
  const bool clean = check(std::ferror(stdout) == 0);
  const bool closed = check(std::fclose(stdout) == 0);
  if (flushed && clean && closed) return code;
  std::fprintf(stderr, "chutedyn: cannot write the standard output: %s\n",
               std::strerror(first_errno));
  return kExitOutput;
}

}  // namespace

int main(int argc, char** argv) {
  return finish_stdout(dispatch(argc, argv));
}
