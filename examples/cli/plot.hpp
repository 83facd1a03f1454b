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

// Writes PREFIX-trajectory.png (horizontal distance against height) and
// PREFIX-attitude.png (theta, phi and attitude against time). With several
// series each plot overlays them (the attitude plot then shows attitude and
// phi per series). Returns false with a message if gnuplot fails or is missing.
bool write_plots(const std::string& prefix, const std::string& title,
                 const std::vector<PlotSeries>& series, std::string& error);

// Feeds a gnuplot script to gnuplot; false with a message if it cannot be
// started or fails.
bool run_gnuplot(const std::string& script, std::string& error);

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_PLOT_HPP
