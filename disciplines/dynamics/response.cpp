#include "disciplines/dynamics/response.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace tandem::dynamics {

Eigen::MatrixXd simulate(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                         const InputSignal& signal, double dt_s, std::size_t steps) {
  const Eigen::Index n = a.rows();
  const Eigen::Index m = b.cols();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = a * dt_s;
  augmented.topRightCorner(n, m) = b * dt_s;
  const Eigen::MatrixXd exponential = augmented.exp();
  const Eigen::MatrixXd phi = exponential.topLeftCorner(n, n);
  // One input channel is driven: Gamma u is its column times the amplitude while it is on.
  const Eigen::VectorXd driven =
      exponential.topRightCorner(n, m).col(static_cast<Eigen::Index>(signal.input)) *
      signal.amplitude;

  // States as columns while stepping (each step writes one contiguous column, no temporaries),
  // returned as rows.
  Eigen::MatrixXd states = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(steps) + 1);
  for (std::size_t k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt_s;
    const bool on = signal.duration_s < 0.0 || t < signal.duration_s - 1e-12 * dt_s;
    const auto k_index = static_cast<Eigen::Index>(k);
    states.col(k_index + 1).noalias() = phi * states.col(k_index);
    if (on) states.col(k_index + 1) += driven;
  }
  return states.transpose();
}

}  // namespace tandem::dynamics
