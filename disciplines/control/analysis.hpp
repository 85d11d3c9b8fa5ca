#pragma once

#include <complex>
#include <vector>

#include "disciplines/control/linear_system.hpp"
#include "disciplines/control/loops.hpp"
#include "disciplines/control/margins.hpp"

// Closed-loop analysis of a controller (paper III.F, Fig 21-25): poles, margins at each actuator,
// margins of the closed-loop transfer the paper plots, and the step response to the reference.
namespace tandem::control {

// Step of `amplitude_rad` on the reference, simulated with a zero-order hold (exact for a step)
// from 0 to duration_s in steps of dt_s.
struct StepSettings {
  double amplitude_rad = 0.1;
  double dt_s = 0.01;
  double duration_s = 20.0;
};

// Step-response figures relative to the reference r (both loops hold an integrator, so a stable
// loop ends at r): rise time 10 % to 90 % of r, settling time into the 2 % band for good,
// overshoot of the peak beyond r in % of r, and ITAE = int t |y - r| / |r| dt (s^2). A figure the
// response does not reach within the simulated time is the simulated time (`settled` false).
struct StepMetrics {
  double rise_time_s = 0;
  double settling_time_s = 0;
  double overshoot_percent = 0;
  double itae_s2 = 0;
  bool settled = false;
};

// Figures of the sampled output y(k dt) (y(0) first) for a step of size `reference`.
[[nodiscard]] StepMetrics step_metrics(const Eigen::VectorXd& y, double dt_s, double reference);

// Rejection of a constant disturbance (issue 15 item 6): a unit step at the command of actuator
// `channel` (a steady moment, as the surface deflection that makes it), the reference held at 0.
// Only integral action brings the tracked output back: the residual is the largest |error| from
// `rejection_time_s` on over the largest |error| of the whole simulation (1 without integral
// action, which leaves a steady offset).
struct DisturbanceTest {
  Eigen::Index channel = 0;
  double rejection_time_s = 10.0;
};

// The residual of a sampled error y(k dt) (y(0) first) from `rejection_time_s` on.
[[nodiscard]] double disturbance_residual(const Eigen::VectorXd& y, double dt_s,
                                          double rejection_time_s);

struct LoopReport {
  LinearSystem closed;  // input the reference, outputs every state
  std::vector<std::complex<double>> poles;
  double max_real_part_per_s = 0;
  double min_damping = 1;  // smallest damping ratio of the complex closed-loop poles
  bool stable = false;
  // Margins of the loop broken at each actuator input (the others closed), python-control
  // conventions; then the worst of them: the signed value whose magnitude is smallest. For a
  // stable closed loop |GM dB| and |PM| are the distances to instability: a negative gain margin
  // (GM < 1) is a gain reduction that destabilises a conditionally stable loop, a negative phase
  // margin (a loop with unstable open-loop poles) a phase lead that does.
  std::vector<Margins> actuator_margins;
  double worst_gain_margin_db = 0;
  double worst_phase_margin_deg = 0;
  std::size_t worst_gain_channel = 0;  // index into actuator_margins
  std::size_t worst_phase_channel = 0;
  // Margins computed on the closed-loop transfer output/reference, as a Bode plot of it reads
  // (the paper's 22.3 dB / 147 deg and 12.4 dB / -180 deg, Fig 21 and 23). Not a stability margin.
  Margins closed_transfer_margins;
  Eigen::MatrixXd step_states;  // one row per time step, every state
  StepMetrics step;
  double disturbance_residual = 0;  // of DisturbanceTest; 0 when none was asked
};

// Analyses the loop whose tracked output is state `output`. `for_tuning` skips what the tuner does
// not use: an unstable loop returns after its poles, and the closed-transfer margins are left out.
[[nodiscard]] LoopReport analyse_loop(const Interconnection& loop, Eigen::Index output,
                                      const StepSettings& step, const MarginGrid& grid = {},
                                      bool for_tuning = false,
                                      const DisturbanceTest* disturbance = nullptr);

}  // namespace tandem::control
