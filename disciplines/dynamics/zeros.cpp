#include "disciplines/dynamics/zeros.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace tandem::dynamics {

std::vector<std::complex<double>> channel_zeros(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                                std::size_t output) {
  // An input that does not act (b = 0: no rudder) has no transfer function; its pencil is
  // singular for every s and its generalised eigenvalues would be rounding noise.
  if (b.isZero(0.0)) return {};
  const Eigen::Index n = a.rows();
  Eigen::MatrixXd pencil = Eigen::MatrixXd::Zero(n + 1, n + 1);
  pencil.topLeftCorner(n, n) = a;
  pencil.topRightCorner(n, 1) = b;
  pencil(n, static_cast<Eigen::Index>(output)) = 1.0;
  Eigen::MatrixXd identity = Eigen::MatrixXd::Zero(n + 1, n + 1);
  identity.topLeftCorner(n, n).setIdentity();
  const Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> solver(pencil, identity, false);
  const double scale = std::max(1.0, pencil.cwiseAbs().maxCoeff());
  std::vector<std::complex<double>> zeros;
  for (Eigen::Index i = 0; i < n + 1; ++i) {
    const double beta = solver.betas()(i);
    // An infinite eigenvalue (beta = 0) is no finite zero; a tiny beta is its rounding.
    if (std::abs(beta) <= 1e-10) continue;
    const std::complex<double> zero = solver.alphas()(i) / beta;
    if (std::abs(zero) > 1e8 * scale) continue;
    zeros.push_back(zero);
  }
  std::sort(zeros.begin(), zeros.end(), [](const auto& x, const auto& y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() > y.imag();
  });
  return zeros;
}

}  // namespace tandem::dynamics
