// `chutedyn modes`: the steady descents of a case's canopy in still air and
// the period and damping of each mode about them (stability.hpp,
// lib/docs/stability.md). Host tool: strings and the heap.
#ifndef CHUTEDYN_EXAMPLES_MODES_HPP
#define CHUTEDYN_EXAMPLES_MODES_HPP

#include <string>
#include <vector>

#include "case_file.hpp"
#include "chutedyn/analysis/stability.hpp"

namespace chutedyn::host {

struct TrimModes {
  Trim<double> trim;
  ModeSet<double> modes;
};

// Every distinct trim with theta >= 0 that Newton's method reaches from the
// guesses 0, 5, ..., 60 deg (the mirror images at -theta are the same
// motions; with a two-angle grid, which need not be symmetric in pitch,
// guesses from -60 deg and every trim), vertical first, then by incidence. The analysis is in
// double whatever the build's scalar (float's central differences are too coarse for small real
// parts; stability.md). False with error set if the case's parameters are refused or no trim is
// found.
bool find_trims(const Case& c, std::vector<TrimModes>& out, std::string& error);

// The report `chutedyn modes` prints: one block per trim, one line per mode.
std::string format_modes(const Case& c, const std::vector<TrimModes>& trims);

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_MODES_HPP
