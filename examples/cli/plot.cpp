#include "plot.hpp"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>

namespace chutedyn::host {
namespace {

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

// Data blocks inline in the script, so gnuplot reads no file of ours.
std::string data_block(size_t index, const RunOutput& run) {
  std::string s = "$run" + std::to_string(index) + " << EOD\n";
  char buf[160];
  for (const CsvRow& r : run.rows) {
    const double horizontal = std::sqrt(r[1] * r[1] + r[2] * r[2]);
    std::snprintf(buf, sizeof buf, "%.6g %.6g %.6g %.6g %.6g %.6g\n", r[0], horizontal, -r[3],
                  r[10], r[11], r[13]);
    s += buf;
  }
  return s + "EOD\n";
}

}  // namespace

bool write_plots(const std::string& prefix, const std::string& title,
                 const std::vector<PlotSeries>& series, std::string& error) {
  std::string script;
  for (size_t i = 0; i < series.size(); ++i)
    script += data_block(i, *series[i].run);
  script +=
      "set terminal pngcairo size 960,640 font 'Sans,11'\n"
      "set grid\n"
      "set key top right\n";
  // Trajectory (Fig. 5): horizontal distance against height.
  script += "set output " + quoted(prefix + "-trajectory.png") + "\n";
  script += "set title " + quoted(title + ": trajectory") + "\n";
  script += "set xlabel 'horizontal distance from the start (m)'\n";
  script += "set ylabel 'height relative to the start (m)'\n";
  script += "plot ";
  for (size_t i = 0; i < series.size(); ++i) {
    if (i > 0) script += ", ";
    script +=
        "$run" + std::to_string(i) + " using 2:3 with lines lw 2 title " + quoted(series[i].label);
  }
  script += "\n";
  // Attitude (Fig. 6 and 7) against time.
  script += "set output " + quoted(prefix + "-attitude.png") + "\n";
  script += "set title " + quoted(title + ": attitude") + "\n";
  script += "set xlabel 'time (s)'\nset ylabel 'angle (deg)'\n";
  script += "plot ";
  for (size_t i = 0; i < series.size(); ++i) {
    const std::string d = "$run" + std::to_string(i);
    const std::string who = series.size() > 1 ? series[i].label + ": " : "";
    if (i > 0) script += ", ";
    if (series.size() == 1) script += d + " using 1:4 with lines lw 2 title 'theta', ";
    script += d + " using 1:5 with lines lw 2 title " + quoted(who + "phi") + ", ";
    script += d + " using 1:6 with lines lw 2 title " + quoted(who + "attitude");
  }
  script += "\nset output\n";

  return run_gnuplot(script, error);
}

bool run_gnuplot(const std::string& script, std::string& error) {
  FILE* gp = popen("gnuplot", "w");
  if (gp == nullptr) {
    error = "cannot start gnuplot";
    return false;
  }
  std::fwrite(script.data(), 1, script.size(), gp);
  const int status = pclose(gp);
  if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
    error = "gnuplot failed (is it installed? apt-get install gnuplot-nox)";
    return false;
  }
  return true;
}

}  // namespace chutedyn::host
