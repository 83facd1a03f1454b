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
  bool glide = false;  // from find_glide (out of the plane), with controls held
};

// Every distinct trim with theta >= 0 that Newton's method reaches from the
// guesses 0, 5, ..., 60 deg (the mirror images at -theta are the same
// motions; with a two-angle grid, which need not be symmetric in pitch,
// guesses from -60 deg and every trim), vertical first, then by incidence. The analysis is in
// double whatever the build's scalar (float's central differences are too coarse for small real
// parts; stability.md). False with error set if the case's parameters are refused or no trim is
// found.
bool find_trims(const Case& c, std::vector<TrimModes>& out, std::string& error);

// With the case's control channels held at `positions` (one per channel,
// in [-1, 1]): every distinct glide (find_glide) from the guesses theta,
// phi in -30, -20, ..., 30 deg and its modes, by incidence.
bool find_glides(const Case& c, const std::vector<double>& positions, std::vector<TrimModes>& out,
                 std::string& error);

// What each channel can do alone: the glide at full deflection, +1 and
// -1, the others at 0, reached from the hanging canopy (theta = phi = 0;
// else the least tilted guess that converges).
struct Authority {
  std::string channel;
  double position = 0;
  bool found = false;
  Trim<double> glide;
};
bool control_authority(const Case& c, std::vector<Authority>& out, std::string& error);

// The report `chutedyn modes` prints: one block per trim, one line per mode.
std::string format_modes(const Case& c, const std::vector<TrimModes>& trims);
std::string format_authority(const std::vector<Authority>& table);

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_MODES_HPP
