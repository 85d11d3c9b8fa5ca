#pragma once

#include <cmath>

#include "disciplines/control/linear_system.hpp"

// Gain and phase margins of a loop transfer function L(s) (paper III.F, Fig 21 and 23), with the
// conventions of python-control's stability_margins and MATLAB's margin.
namespace tandem::control {

// Frequency band in which crossovers are looked for, on a logarithmic grid, each bracketed
// crossing refined by bisection. Two crossings closer than one grid step can be missed.
struct MarginGrid {
  double min_frequency_rad_s = 1e-4;
  double max_frequency_rad_s = 1e4;
  int points_per_decade = 50;
};

// Gain margin: 1/|L(j w180)| at a phase crossover w180 (Im L = 0, Re L < 0), as a ratio and in
// dB; of several, the one closest to 1 (smallest |log GM|). Phase margin: 180 deg + arg L(j wc)
// at a gain crossover wc (|L| = 1), wrapped into [-180, 180); of several, the smallest in
// magnitude. No phase crossover: infinite gain margin; no gain crossover: infinite phase margin;
// their frequencies are then NaN.
struct Margins {
  double gain_margin = 0;  // ratio
  double gain_margin_db = 0;
  double phase_crossover_rad_s = 0;  // where the gain margin is read
  double phase_margin_deg = 0;
  double gain_crossover_rad_s = 0;  // where the phase margin is read
};

// Margins of the SISO channel (input 0, output 0) of `loop`, taken as the open-loop transfer of a
// negative-feedback loop (closed loop L / (1 + L)).
[[nodiscard]] Margins stability_margins(const LinearSystem& loop, const MarginGrid& grid = {});

// A model output must be finite (Component::compute): an infinite margin (no crossover) is
// reported as kInfiniteMargin, in dB for a gain margin and in degrees for a phase margin, and the
// frequency of a crossover that does not exist as 0. Every discipline that writes a margin uses
// these (docs/config.md, cruise_control). 999 lies beyond every finite phase margin (|PM| <= 180
// deg) and beyond any gain margin of practical meaning (999 dB is a factor of 1e50).
inline constexpr double kInfiniteMargin = 999.0;
inline constexpr double kNoCrossover_rad_s = 0.0;
[[nodiscard]] inline double finite_margin(double margin) {
  return std::isfinite(margin) ? margin : kInfiniteMargin;
}
[[nodiscard]] inline double finite_frequency(double frequency_rad_s) {
  return std::isfinite(frequency_rad_s) ? frequency_rad_s : kNoCrossover_rad_s;
}

// Wraps an angle in degrees into [-180, 180).
[[nodiscard]] double wrap_degrees(double angle_deg);

}  // namespace tandem::control
