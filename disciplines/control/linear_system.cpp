#include "disciplines/control/linear_system.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace tandem::control {

std::complex<double> frequency_response(const LinearSystem& system, double omega_rad_s,
                                        Eigen::Index input, Eigen::Index output) {
  using Complex = std::complex<double>;
  const Eigen::Index n = system.A.rows();
  Eigen::MatrixXcd resolvent = -system.A.cast<Complex>();
  resolvent.diagonal().array() += Complex(0.0, omega_rad_s);
  const Eigen::VectorXcd x = resolvent.partialPivLu().solve(system.B.col(input).cast<Complex>());
  Complex value = system.D(output, input);
  for (Eigen::Index i = 0; i < n; ++i) value += system.C(output, i) * x(i);
  return value;
}

LinearSystem transfer_function(const std::vector<double>& numerator,
                               const std::vector<double>& denominator) {
  assert(!denominator.empty() && denominator.front() != 0.0);
  assert(numerator.size() <= denominator.size());
  const auto n = static_cast<Eigen::Index>(denominator.size()) - 1;
  const double lead = denominator.front();
  // den and num normalised and padded to degree n: s^n + a1 s^(n-1) + ... + an.
  std::vector<double> a(denominator.begin(), denominator.end());
  std::vector<double> b(static_cast<std::size_t>(n) + 1 - numerator.size(), 0.0);
  b.insert(b.end(), numerator.begin(), numerator.end());
  for (auto& v : a) v /= lead;
  for (auto& v : b) v /= lead;
  LinearSystem system{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 1),
                      Eigen::MatrixXd::Zero(1, n), Eigen::MatrixXd::Constant(1, 1, b[0])};
  for (Eigen::Index i = 0; i + 1 < n; ++i) system.A(i, i + 1) = 1.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(n - j);  // coefficient of s^j
    system.A(n - 1, j) = -a[k];
    system.C(0, j) = b[k] - a[k] * b[0];
  }
  if (n > 0) system.B(n - 1, 0) = 1.0;
  return system;
}

std::vector<std::complex<double>> poles(const Eigen::MatrixXd& a) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(a, false);
  std::vector<std::complex<double>> roots(solver.eigenvalues().begin(), solver.eigenvalues().end());
  std::sort(roots.begin(), roots.end(), [](const auto& x, const auto& y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() > y.imag();
  });
  return roots;
}

double max_real_part(const std::vector<std::complex<double>>& roots) {
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& root : roots) worst = std::max(worst, root.real());
  return worst;
}

double min_damping_ratio(const std::vector<std::complex<double>>& roots) {
  double smallest = 1.0;
  for (const auto& root : roots) {
    if (root.imag() == 0.0) continue;
    smallest = std::min(smallest, -root.real() / std::abs(root));
  }
  return smallest;
}

}  // namespace tandem::control
