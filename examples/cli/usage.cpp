#include "usage.hpp"

#include <algorithm>
#include <cstdio>

#include "chutedyn/version.hpp"

namespace chutedyn::host {
namespace {

struct Command {
  const char* name;
  const char* brief;     // what it does, for the list of commands
  const char* synopsis;  // the command line (lines after the first indented)
  const char* details;   // the options, each on its line
};

const Command kCommands[] = {
    {"run", "fly a case: the CSV on stdout or -o, plots", "chutedyn run CASE.json [options]",
     "  -o, --output FILE    write the CSV (MODEL.md section 7) to FILE instead of stdout\n"
     "  --scalar float|double  scalar of the run (default: the build's, " CHUTEDYN_SCALAR_NAME ")\n"
     "  --step H             fixed step in s, overriding integration.step\n"
     "  --adaptive TOL       variable-step mode (the paper's ADSBH): halve/double the step to\n"
     "                       keep every component's error estimate below TOL\n"
     "  --table INTERVAL     print the paper's OUT table (Earth coordinates, Euler angles,\n"
     "                       attitude) every INTERVAL s on stdout (needs -o for the CSV)\n"
     "  --plot PREFIX        render PREFIX-trajectory.png and PREFIX-attitude.png (gnuplot)\n"
     "  --geojson FILE       the trajectory, release and landing points on the Earth (GeoJSON;\n"
     "                       the case needs release.*)\n"
     "  --kml FILE           the same as KML\n"},
    {"compare", "fly several cases and overlay their plots",
     "chutedyn compare CASE.json CASE.json... --plot PREFIX [--scalar float|double]",
     "  runs every case and overlays them in PREFIX-trajectory.png and PREFIX-attitude.png;\n"
     "  each run's CSV is written to PREFIX-NAME.csv (NAME: the case's name)\n"},
    {"diff", "compare two drop CSVs within tolerances",
     "chutedyn diff A.csv B.csv [--position-m P] [--velocity-m-s V] [--rate-deg-s R]\n"
     "                     [--angle-deg A] [--control C]",
     "  compares two CSVs row by row ('#' lines skipped); exit 0 if every difference is within\n"
     "  its tolerance (default 0), 5 if not; prints the worst difference per column\n"
     "  (C: of the control channels' a_<name> columns, which both files must have alike)\n"},
    {"animate", "an animated SVG of a drop",
     "chutedyn animate RUN.csv -o OUT.svg [--payload-distance L] [--frames N]",
     "  an animated SVG of the drop (the swing from the side, the trajectory), for any web\n"
     "  browser; L: canopy centroid to payload, m (default 4.5); N: at most N frames (400)\n"},
    {"modes", "steady descents and glides, their modes, the controls' authority",
     "chutedyn modes CASE.json [--controls A1,...,AN]",
     "  the steady descents of the case's canopy in still air (vertical, gliding) and the\n"
     "  period, damping and growth or decay time of each mode about them; with control\n"
     "  channels, each channel's authority (the glide at full deflection) and, with\n"
     "  --controls, the glides and modes at those positions (one per channel)\n"},
    {"sensitivity", "each input varied by a fraction, and what it changes",
     "chutedyn sensitivity CASE.json [--fraction F] [-o OUT.csv]",
     "  varies each input (apparent mass, masses, inertia, line length, payload drag, table\n"
     "  scaling, initial w and theta) by +-F (default 0.05) and reports the change in descent\n"
     "  rate, oscillation amplitude and period, and drift\n"},
    {"montecarlo", "a seeded dispersion campaign (or one shard of it)",
     "chutedyn montecarlo CASE.json [--runs N] [--seed S] [--sigma F] [--sigma-theta-deg D]\n"
     "                           [--sigma-wind-direction-deg W] [--threads T] [--duration T]\n"
     "                           [--shard K/M] [--lanes auto|off|NAME] [-o OUT.csv]\n"
     "                           [--plot PREFIX] [--geojson FILE] [--kml FILE]\n"
     "       chutedyn montecarlo CASE.json [--runs N] ... [--shard K/M] --summary FILE [--cell-m "
     "H]",
     "  N seeded runs (1000) with every input scaled by 1 + F z (F 0.05) and theta0 + D z\n"
     "  (D 5 deg), z standard normal; on T threads (all); the summary, CSV of every run,\n"
     "  PREFIX-footprint.png and PREFIX-importance.png; --duration to reach the ground;\n"
     "  a case with a sounding: its speeds by 1 + F z, its directions turned by W z (W 10 deg)\n"
     "  --lanes auto|off|NAME  auto (the default): drops of the paper's model in still air,\n"
     "                       steady winds, profiles and gusts fly several at once in SIMD\n"
     "                       lanes (avx512: 8, avx2: 4) where the CPU has them, the same bits\n"
     "                       as one by one; off: alone; NAME: that flyer\n"
     "  --shard K/M          fly only runs K, K+M, K+2M, ... (0 <= K < M) and write them to\n"
     "                       the shard file -o names (required), for `chutedyn merge`\n"
     "  --geojson FILE, --kml FILE  the landing points, their mean, the CEP50 and CEP95\n"
     "                       circles, the 1- and 2-sigma ellipses, the release point and the\n"
     "                       target on the Earth (the case needs release.*)\n"
     "  --summary FILE       keep no run (up to 10^9 runs): counts, means, sd, extremes,\n"
     "                       co-moments and a histogram of the landings in cells of H m\n"
     "                       (1) into FILE, for `chutedyn merge`; the report when unsharded\n"},
    {"merge", "join a campaign's shards into its CSV and summary",
     "chutedyn merge SHARD... [-o OUT.csv] [--plot PREFIX]\n"
     "                      [--case CASE.json [--geojson FILE] [--kml FILE]]\n"
     "       chutedyn merge SUMMARY... [-o MERGED]",
     "  joins the shard files of one campaign (montecarlo --shard K/M, every K once, in any\n"
     "  order) into the CSV and summary the campaign writes unsharded, byte for byte; a\n"
     "  missing, repeated or foreign shard (another case, seed, runs, sigma, duration,\n"
     "  scalar or version) is refused, named; summaries (montecarlo --summary) merge into\n"
     "  the campaign's summary report, -o the merged summary file\n"
     "  --case CASE.json     the shards' case (its digest must match): --geojson and --kml\n"
     "                       write the maps the unsharded campaign writes\n"},
    {"identify", "fit a case's parameters to a recorded drop",
     "chutedyn identify CASE.json DROP.csv --fit NAME[,NAME...] [--sigma COLUMN=V,...]\n"
     "                         [--bounds NAME=LO:HI,...] [--loss huber|cauchy|none[:K]]\n"
     "                         [--no-continuation] [--max-iterations N] [-o FIT.json]\n"
     "                         [--plot PREFIX]",
     "  nonlinear least squares (Ceres Solver): the NAMEs (the sensitivity tool's inputs,\n"
     "  wind.velocity.x/y/z, initial.u ... initial.z1) that make the case fly like DROP.csv\n"
     "  (t and any of MODEL.md section 7's columns, its units; empty cells missing), with\n"
     "  standard errors, correlations and identifiability; sigma: each column's noise\n"
     "  (defaults: 1 m, 0.2 m/s, 2 deg/s, 1 deg); loss: robust, K standard deviations (huber:3);\n"
     "  -o: FIT.json and the fitted case FIT.case.json; PREFIX-fit.png, PREFIX-residuals.png\n"
     "  (lib/docs/identification.md)\n"},
    {"help", "a command's options", "chutedyn help [COMMAND]",
     "  a command's full usage (also: chutedyn COMMAND --help); alone, the list of commands\n"},
};

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

const std::vector<std::string>& command_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Command& c : kCommands)
      n.emplace_back(c.name);
    return n;
  }();
  return names;
}

std::string command_usage(const std::string& command) {
  for (const Command& c : kCommands)
    if (command == c.name) return std::string("usage: ") + c.synopsis + "\n" + c.details;
  return {};
}

std::string short_usage() {
  std::string s = "usage: chutedyn COMMAND ... (or chutedyn --help | --version); the commands:\n";
  for (const Command& c : kCommands) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-12s %s\n", c.name, c.brief);
    s += line;
  }
  s += "chutedyn help COMMAND (or chutedyn COMMAND --help) gives a command's options.\n";
  return s;
}

std::string closest_command(const std::string& word) {
  if (word.empty() || word.size() > 64) return {};
  std::string best;
  std::size_t best_distance = 3;
  for (const Command& c : kCommands) {
    const std::string name = c.name;
    const std::size_t d =
        name.compare(0, word.size(), word) == 0 && word.size() >= 2 ? 1 : edit_distance(word, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return best;
}

}  // namespace chutedyn::host
