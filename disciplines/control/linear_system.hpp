#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

// Linear time-invariant systems in state-space form for the cruise controllers (paper III.F):
// x' = A x + B u, y = C x + D u, time in seconds.
namespace tandem::control {

struct LinearSystem {
  Eigen::MatrixXd A;
  Eigen::MatrixXd B;
  Eigen::MatrixXd C;
  Eigen::MatrixXd D;
};

// G(j omega) = C (j omega I - A)^-1 B + D of the single-input single-output channel
// (input `input`, output `output`).
[[nodiscard]] std::complex<double> frequency_response(const LinearSystem& system,
                                                      double omega_rad_s, Eigen::Index input = 0,
                                                      Eigen::Index output = 0);

// The controllable canonical realisation of num(s)/den(s) (coefficients highest power first,
// deg num <= deg den, den[0] != 0). For transfer functions given in polynomial form (the margin
// checks of the MATLAB documentation).
[[nodiscard]] LinearSystem transfer_function(const std::vector<double>& numerator,
                                             const std::vector<double>& denominator);

// Eigenvalues of a square matrix sorted by real part (ascending), then imaginary part (descending).
[[nodiscard]] std::vector<std::complex<double>> poles(const Eigen::MatrixXd& a);

// Largest real part of the eigenvalues (< 0: asymptotically stable).
[[nodiscard]] double max_real_part(const std::vector<std::complex<double>>& roots);

// Smallest damping ratio -Re/|lambda| among the complex roots (Im != 0); 1 when every root is real.
[[nodiscard]] double min_damping_ratio(const std::vector<std::complex<double>>& roots);

}  // namespace tandem::control
