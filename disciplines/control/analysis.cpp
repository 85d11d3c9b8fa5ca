#include "disciplines/control/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "disciplines/dynamics/response.hpp"

namespace tandem::control {

namespace {

// Time at which the sampled y - level changes sign between samples k-1 and k (linear).
double crossing_time(double y0, double y1, double level, std::size_t k, double dt_s) {
  const double fraction = y1 == y0 ? 0.0 : (level - y0) / (y1 - y0);
  return (static_cast<double>(k) - 1.0 + std::clamp(fraction, 0.0, 1.0)) * dt_s;
}

}  // namespace

StepMetrics step_metrics(const Eigen::VectorXd& y, double dt_s, double reference) {
  StepMetrics m;
  const auto n = static_cast<std::size_t>(y.size());
  const double duration_s = static_cast<double>(n - 1) * dt_s;
  // Work on the response normalised by the reference: it rises from 0 towards 1.
  const Eigen::VectorXd r = y / reference;
  m.rise_time_s = duration_s;
  double t10 = -1.0;
  for (std::size_t k = 1; k < n; ++k) {
    if (t10 < 0.0 && r(k) >= 0.1) t10 = crossing_time(r(k - 1), r(k), 0.1, k, dt_s);
    if (r(k) >= 0.9) {
      m.rise_time_s = crossing_time(r(k - 1), r(k), 0.9, k, dt_s) - std::max(t10, 0.0);
      break;
    }
  }
  m.overshoot_percent = std::max(0.0, (r.maxCoeff() - 1.0) * 100.0);
  constexpr double kBand = 0.02;
  m.settled = std::abs(r(n - 1) - 1.0) <= kBand;
  m.settling_time_s = m.settled ? 0.0 : duration_s;
  if (m.settled) {
    for (std::size_t k = n - 1; k >= 1; --k) {
      if (std::abs(r(k - 1) - 1.0) > kBand) {
        const double level = r(k - 1) > 1.0 ? 1.0 + kBand : 1.0 - kBand;
        m.settling_time_s = crossing_time(r(k - 1), r(k), level, k, dt_s);
        break;
      }
    }
  }
  // Trapezoidal ITAE.
  double itae = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    const double t0 = static_cast<double>(k - 1) * dt_s, t1 = static_cast<double>(k) * dt_s;
    itae += 0.5 * dt_s * (t0 * std::abs(r(k - 1) - 1.0) + t1 * std::abs(r(k) - 1.0));
  }
  m.itae_s2 = itae;
  return m;
}

double disturbance_residual(const Eigen::VectorXd& y, double dt_s, double rejection_time_s) {
  const double peak = y.cwiseAbs().maxCoeff();
  if (!(peak > 0.0)) return 0.0;
  const auto first = static_cast<Eigen::Index>(std::ceil(rejection_time_s / dt_s - 1e-9));
  if (first >= y.size()) return 1.0;
  return y.tail(y.size() - first).cwiseAbs().maxCoeff() / peak;
}

LoopReport analyse_loop(const Interconnection& loop, Eigen::Index output, const StepSettings& step,
                        const MarginGrid& grid, bool for_tuning,
                        const DisturbanceTest* disturbance) {
  LoopReport report;
  report.closed = closed_loop(loop);
  report.poles = poles(report.closed.A);
  report.max_real_part_per_s = max_real_part(report.poles);
  report.min_damping = min_damping_ratio(report.poles);
  report.stable = report.max_real_part_per_s < 0.0;
  if (for_tuning && !report.stable) return report;

  report.worst_gain_margin_db = std::numeric_limits<double>::infinity();
  report.worst_phase_margin_deg = std::numeric_limits<double>::infinity();
  for (Eigen::Index channel = 0; channel < loop.B_actuator.cols(); ++channel) {
    const Margins m = stability_margins(broken_loop(loop, channel), grid);
    report.actuator_margins.push_back(m);
    if (std::abs(m.gain_margin_db) < std::abs(report.worst_gain_margin_db)) {
      report.worst_gain_margin_db = m.gain_margin_db;
      report.worst_gain_channel = static_cast<std::size_t>(channel);
    }
    if (std::abs(m.phase_margin_deg) < std::abs(report.worst_phase_margin_deg)) {
      report.worst_phase_margin_deg = m.phase_margin_deg;
      report.worst_phase_channel = static_cast<std::size_t>(channel);
    }
  }
  if (!for_tuning) {
    LinearSystem transfer = report.closed;
    transfer.C = report.closed.C.row(output);
    transfer.D = Eigen::MatrixXd::Zero(1, 1);
    report.closed_transfer_margins = stability_margins(transfer, grid);
  }

  const auto steps = static_cast<std::size_t>(std::ceil(step.duration_s / step.dt_s));
  report.step_states = dynamics::simulate(report.closed.A, report.closed.B,
                                          {0, step.amplitude_rad, -1.0}, step.dt_s, steps);
  report.step = step_metrics(report.step_states.col(output), step.dt_s, step.amplitude_rad);
  if (disturbance != nullptr) {
    const Eigen::MatrixXd b = loop.B_actuator.col(disturbance->channel);
    const Eigen::MatrixXd states =
        dynamics::simulate(report.closed.A, b, {0, 1.0, -1.0}, step.dt_s, steps);
    report.disturbance_residual =
        disturbance_residual(states.col(output), step.dt_s, disturbance->rejection_time_s);
  }
  return report;
}

}  // namespace tandem::control
