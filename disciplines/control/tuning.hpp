#pragma once

#include <functional>
#include <string>
#include <vector>

#include "disciplines/control/analysis.hpp"

// Automatic gain tuning (replaces the paper's hand tuning with Simulink's PID tuner, III.F):
// minimise the ITAE of the step response subject to minimum margins and a maximum overshoot.
namespace tandem::control {

// On a stable closed loop: |GM dB| and |PM| of the worst actuator (see LoopReport) at least the
// minimums, the step overshoot at most the maximum, every oscillatory closed-loop mode damped at
// least min_damping.
struct Requirements {
  double min_gain_margin_db = 6.0;
  double min_phase_margin_deg = 45.0;
  double max_overshoot_percent = 10.0;
  double min_damping = 0.0;  // smallest damping ratio of the complex closed-loop poles
  // Largest disturbance residual (DisturbanceTest): integral action that trims out a constant
  // moment. 1 or more leaves it unchecked.
  double max_disturbance_residual = 1.0;
};

struct TuningSettings {
  double min_gain = 1e-3;  // bounds on every gain magnitude
  double max_gain = 1e2;
  int max_evaluations = 200;
};

struct TuningResult {
  std::vector<double> gains;  // magnitudes
  int evaluations = 0;
};

// The requirements a report misses, each as a sentence ("phase margin |31.2| deg is below the
// minimum 45 deg"); closed-loop stability alone for an unstable loop. Empty when all hold.
[[nodiscard]] std::vector<std::string> unmet_requirements(const LoopReport& report,
                                                          const Requirements& requirements);

// Cost the tuner minimises: ITAE plus 1000 per unit of normalised requirement violation; an
// unstable loop costs 1e6 (1 + its largest real part).
[[nodiscard]] double tuning_cost(const LoopReport& report, const Requirements& requirements);

// Gradient-free bounded search (NLopt Sbplx) over the logarithms of the gain magnitudes, from
// `start` (clamped into the bounds). `analyse(gains, for_tuning)` maps gain magnitudes to a report;
// the tuner calls it with for_tuning = true (see analyse_loop).
[[nodiscard]] TuningResult tune_gains(
    const std::function<LoopReport(const std::vector<double>&, bool for_tuning)>& analyse,
    std::vector<double> start, const Requirements& requirements, const TuningSettings& settings);

}  // namespace tandem::control
