#include "plot.hpp"

#include <sys/wait.h>

#include <csignal>

#include <cmath>
#include <cstdio>

namespace chutedyn::host {
namespace {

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

std::string gnuplot_string(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    const auto byte = static_cast<unsigned char>(c);
    // Digits are escaped too: gnuplot reads an octal escape's digits for
    // as long as they come ("\0554" is one byte, 0554), so a digit after
    // an escape would join it.
    const bool plain = (byte >= 'A' && byte <= 'Z') || (byte >= 'a' && byte <= 'z');
    if (plain) {
      q += c;
    } else {
      const char octal[5] = {'\\', static_cast<char>('0' + (byte >> 6)),
                             static_cast<char>('0' + ((byte >> 3) & 7u)),
                             static_cast<char>('0' + (byte & 7u)), '\0'};
      q += octal;
    }
  }
  return q + "\"";
}

bool write_plots(const PlotFiles& files, const std::string& title,
                 const std::vector<PlotSeries>& series, std::string& error) {
  std::string script;
  for (size_t i = 0; i < series.size(); ++i)
    script += data_block(i, *series[i].run);
  script +=
      "set terminal pngcairo size 960,640 font 'Sans,11' noenhanced\n"
      "set grid\n"
      "set key top right\n";
  // Trajectory (Fig. 5): horizontal distance against height.
  script += "set output " + gnuplot_string(files.trajectory_png) + "\n";
  script += "set title " + gnuplot_string(title + ": trajectory") + "\n";
  script += "set xlabel 'horizontal distance from the start (m)'\n";
  script += "set ylabel 'height relative to the start (m)'\n";
  script += "plot ";
  for (size_t i = 0; i < series.size(); ++i) {
    if (i > 0) script += ", ";
    script += "$run" + std::to_string(i) + " using 2:3 with lines lw 2 title " +
              gnuplot_string(series[i].label);
  }
  script += "\n";
  // Attitude (Fig. 6 and 7) against time.
  script += "set output " + gnuplot_string(files.attitude_png) + "\n";
  script += "set title " + gnuplot_string(title + ": attitude") + "\n";
  script += "set xlabel 'time (s)'\nset ylabel 'angle (deg)'\n";
  script += "plot ";
  for (size_t i = 0; i < series.size(); ++i) {
    const std::string d = "$run" + std::to_string(i);
    const std::string who = series.size() > 1 ? series[i].label + ": " : "";
    if (i > 0) script += ", ";
    if (series.size() == 1) script += d + " using 1:4 with lines lw 2 title 'theta', ";
    script += d + " using 1:5 with lines lw 2 title " + gnuplot_string(who + "phi") + ", ";
    script += d + " using 1:6 with lines lw 2 title " + gnuplot_string(who + "attitude");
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
  // A gnuplot that is missing or exits early closes the pipe: the write
  // then fails (EPIPE) instead of SIGPIPE ending the program.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, &previous);
  const bool written = std::fwrite(script.data(), 1, script.size(), gp) == script.size();
  const int status = pclose(gp);
  sigaction(SIGPIPE, &previous, nullptr);
  if (!written || !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
    error = "gnuplot failed (is it installed? apt-get install gnuplot-nox)";
    return false;
  }
  return true;
}

}  // namespace chutedyn::host
