#pragma once

#include <Eigen/Dense>
#include <vector>

// Time responses of a linear system by exact (zero-order-hold) discretisation (paper Fig 17-19).
namespace tandem::dynamics {

// An input history: `amplitude` from t = 0, for `duration_s` (a pulse) or for ever (duration
// < 0: a step), on input channel `input`.
struct InputSignal {
  std::size_t input = 0;
  double amplitude = 0.0;
  double duration_s = -1.0;
};

// x(t_k) for t_k = k dt, k = 0..steps, from x(0) = 0. Each row: the state at one time.
// Phi = e^(A dt) and Gamma = int_0^dt e^(A s) ds B from the exponential of [A B; 0 0] dt.
[[nodiscard]] Eigen::MatrixXd simulate(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                       const InputSignal& signal, double dt_s, std::size_t steps);

}  // namespace tandem::dynamics
