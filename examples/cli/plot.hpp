// PNG plots of a run with gnuplot, like the paper's Fig. 5 to 7.
#ifndef CHUTEDYN_EXAMPLES_PLOT_HPP
#define CHUTEDYN_EXAMPLES_PLOT_HPP

#include <string>
#include <vector>

#include "run_case.hpp"

namespace chutedyn::host {

struct PlotSeries {
  std::string label;
  const RunOutput* run;
};

// The files of a run's plots: PREFIX-trajectory.png and PREFIX-attitude.png
// for a CLI prefix (the CLI writes them to staged paths, output_set.hpp).
struct PlotFiles {
  std::string trajectory_png, attitude_png;
};

// Writes the trajectory (horizontal distance against height) and the
// attitude (theta, phi and attitude against time). With several series
// each plot overlays them (the attitude plot then shows attitude and phi
// per series). Returns false with a message if gnuplot fails or is missing.
bool write_plots(const PlotFiles& files, const std::string& title,
                 const std::vector<PlotSeries>& series, std::string& error);

// A gnuplot string literal whose value is s, byte for byte, in which
// gnuplot's command language sees no character of s: every byte but an
// ASCII letter is a three-digit octal escape inside double quotes (digits
// too: gnuplot would read a digit after an escape as part of it).
// gnuplot substitutes `commands` and @macros in the raw line, before it
// decodes a string's escapes, so no text can run a command or end the
// string or the line. Every text from an input (a case's name, a path)
// reaches a script only through this; with a terminal's `noenhanced` it
// is also drawn as written.
std::string gnuplot_string(const std::string& s);

// Feeds a gnuplot script to gnuplot; false with a message if it cannot be
// started or fails.
bool run_gnuplot(const std::string& script, std::string& error);

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_PLOT_HPP
