#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

// Transmission zeros of single input-output channels (paper Fig 16, 25).
namespace tandem::dynamics {

// Invariant zeros of y_j / u_i = e_j' (sI - A)^-1 b_i: the finite generalised eigenvalues of the
// Rosenbrock pencil ([A b; e_j' 0], [I 0; 0 0]), sorted by real part. They are the transmission
// zeros of the channel plus any decoupling zero (a mode the output cannot see or the input cannot
// move), which lies on top of its pole and cancels in the transfer function. An input with b = 0
// (a control surface the aircraft does not have) has no transfer function and no zeros.
[[nodiscard]] std::vector<std::complex<double>> channel_zeros(const Eigen::MatrixXd& a,
                                                              const Eigen::VectorXd& b,
                                                              std::size_t output);

}  // namespace tandem::dynamics
