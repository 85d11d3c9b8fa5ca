#pragma once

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

// Wraps an angle in degrees into [-180, 180).
[[nodiscard]] double wrap_degrees(double angle_deg);

}  // namespace tandem::control
