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
  const Eigen::MatrixXd gamma = exponential.topRightCorner(n, m);

  Eigen::MatrixXd states = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(steps) + 1, n);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m);
  for (std::size_t k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt_s;
    const bool on = signal.duration_s < 0.0 || t < signal.duration_s - 1e-12 * dt_s;
    u.setZero();
    u(static_cast<Eigen::Index>(signal.input)) = on ? signal.amplitude : 0.0;
    x = phi * x + gamma * u;
    states.row(static_cast<Eigen::Index>(k) + 1) = x.transpose();
  }
  return states;
}

}  // namespace tandem::dynamics
