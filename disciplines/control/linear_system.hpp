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

// G(j omega) = C (j omega I - A)^-1 B + D of a system at many frequencies (Laub 1981, "Efficient
// multivariable frequency response computations"): A is balanced and reduced once to upper
// Hessenberg form, S^-1 A S = Q H Q^T (S diagonal, Q orthogonal), so that
// G(j omega) = C S Q (j omega I - H)^-1 Q^T S^-1 B + D and each frequency costs one O(n^2)
// Hessenberg solve instead of a dense O(n^3) LU. The call reuses a workspace (no heap allocation
// per frequency): one object per thread.
class FrequencyResponse {
 public:
  explicit FrequencyResponse(const LinearSystem& system);

  // G(j omega) of the single-input single-output channel (input `input`, output `output`).
  [[nodiscard]] std::complex<double> operator()(double omega_rad_s, Eigen::Index input = 0,
                                                Eigen::Index output = 0);

 private:
  Eigen::MatrixXd h_;      // upper Hessenberg H
  Eigen::MatrixXd q_t_b_;  // Q^T S^-1 B
  Eigen::MatrixXd c_q_;    // C S Q
  Eigen::MatrixXd d_;      // D
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m_;
  Eigen::VectorXcd x_;
};

// G(j omega) at one frequency (FrequencyResponse for many).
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
