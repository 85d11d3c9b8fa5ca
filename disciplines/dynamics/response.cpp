#include "disciplines/dynamics/response.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace tandem::dynamics {

namespace {

// x_{k+1} = Phi x_k + (the driven column while the input is on), from x_0 = 0, into the columns
// of `states`. N fixes the state count at compile time (the open-loop motions' 4) or is
// Eigen::Dynamic; neither allocates per step.
template <int N>
void step_states(const Eigen::MatrixXd& phi_n, const Eigen::VectorXd& driven_n,
                 const InputSignal& signal, double dt_s, Eigen::MatrixXd& states) {
  using Vector = Eigen::Matrix<double, N, 1>;
  const Eigen::Matrix<double, N, N> phi = phi_n;
  const Vector driven = driven_n;
  Vector x = Vector::Zero(phi.rows());
  Vector next(phi.rows());
  for (Eigen::Index k = 0; k + 1 < states.cols(); ++k) {
    const double t = static_cast<double>(k) * dt_s;
    const bool on = signal.duration_s < 0.0 || t < signal.duration_s - 1e-12 * dt_s;
    next.noalias() = phi * x;
    if (on) next += driven;
    states.col(k + 1) = next;
    x = next;
  }
}

}  // namespace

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

  // States as columns while stepping (contiguous), returned as rows.
  Eigen::MatrixXd states = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(steps) + 1);
  if (n == 4) {
    step_states<4>(phi, driven, signal, dt_s, states);
  } else {
    step_states<Eigen::Dynamic>(phi, driven, signal, dt_s, states);
  }
  return states.transpose();
}

}  // namespace tandem::dynamics
