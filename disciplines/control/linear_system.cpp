#include "disciplines/control/linear_system.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

namespace tandem::control {

namespace {

// |Re| + |Im|, the size LAPACK compares when it pivots (no hypot).
double pivot_size(std::complex<double> z) { return std::abs(z.real()) + std::abs(z.imag()); }

// 1/z by Smith's algorithm (no overflow for large |z|), inline instead of libgcc's general complex
// division; NaN for z = 0.
std::complex<double> reciprocal(std::complex<double> z) {
  if (std::abs(z.real()) >= std::abs(z.imag())) {
    const double ratio = z.imag() / z.real(), inverse = 1.0 / (z.real() + z.imag() * ratio);
    return {inverse, -ratio * inverse};
  }
  const double ratio = z.real() / z.imag(), inverse = 1.0 / (z.imag() + z.real() * ratio);
  return {ratio * inverse, -inverse};
}

// Balances `a` in place into S^-1 a S, S diagonal with powers of 2 (exact), so that each state's
// row and column have similar 1-norms (Parlett & Reinsch 1969, LAPACK dgebal without
// permutations); returns diag S. The Hessenberg reduction rounds relative to the norm of the
// matrix: unbalanced, the Wigeon's rudder loop (an integrator fed through 4.5e-4, a washed-out
// yaw rate that cancels at low frequency) had its 82 dB gain margin off by 1e-10 (against a
// 50-digit solve), balanced by 4e-13.
Eigen::VectorXd balance(Eigen::MatrixXd& a) {
  constexpr double kRadix = 2.0;
  const Eigen::Index n = a.rows();
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(n);
  for (bool converged = false; !converged;) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double column = 0.0, row = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        column += std::abs(a(j, i));
        row += std::abs(a(i, j));
      }
      if (column == 0.0 || row == 0.0 || !std::isfinite(column + row)) continue;
      double factor = 1.0, scaled_column = column;
      while (scaled_column < row / kRadix) {
        factor *= kRadix;
        scaled_column *= kRadix * kRadix;
      }
      while (scaled_column > row * kRadix) {
        factor /= kRadix;
        scaled_column /= kRadix * kRadix;
      }
      if ((scaled_column + row) / factor >= 0.95 * (column + row)) continue;
      converged = false;
      scale(i) *= factor;
      a.row(i) /= factor;
      a.col(i) *= factor;
    }
  }
  return scale;
}

}  // namespace

FrequencyResponse::FrequencyResponse(const LinearSystem& system)
    : h_(system.A),
      q_t_b_(system.B),
      c_q_(system.C),
      d_(system.D),
      m_(system.A.rows(), system.A.rows()),
      x_(system.A.rows()) {
  if (system.A.rows() < 2) return;  // already Hessenberg with Q = I
  // S^-1 A S = Q H Q^T, so G = C S Q (j omega I - H)^-1 Q^T S^-1 B + D.
  Eigen::MatrixXd balanced = system.A;
  const Eigen::VectorXd scale = balance(balanced);
  const Eigen::HessenbergDecomposition<Eigen::MatrixXd> hessenberg(balanced);
  h_ = hessenberg.matrixH();
  const Eigen::MatrixXd q = hessenberg.matrixQ();
  q_t_b_ = q.transpose() * (scale.cwiseInverse().asDiagonal() * system.B);
  c_q_ = (system.C * scale.asDiagonal()) * q;
}

std::complex<double> FrequencyResponse::operator()(double omega_rad_s, Eigen::Index input,
                                                   Eigen::Index output) {
  using Complex = std::complex<double>;
  const Eigen::Index n = h_.rows();
  // M = j omega I - H (upper Hessenberg) and the right-hand side Q^T S^-1 b.
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = std::max<Eigen::Index>(i - 1, 0); j < n; ++j) m_(i, j) = -h_(i, j);
    m_(i, i) += Complex(0.0, omega_rad_s);
    x_(i) = q_t_b_(i, input);
  }
  // Gaussian elimination of the subdiagonal, pivoting between the two adjacent rows.
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (m_(k + 1, k) == 0.0) continue;
    if (pivot_size(m_(k + 1, k)) > pivot_size(m_(k, k))) {
      m_.row(k).tail(n - k).swap(m_.row(k + 1).tail(n - k));
      std::swap(x_(k), x_(k + 1));
    }
    const Complex factor = m_(k + 1, k) * reciprocal(m_(k, k));
    for (Eigen::Index j = k + 1; j < n; ++j) m_(k + 1, j) -= factor * m_(k, j);
    x_(k + 1) -= factor * x_(k);
  }
  // Back substitution in the upper triangle, then G = C S Q x + D.
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    Complex sum = x_(i);
    for (Eigen::Index j = i + 1; j < n; ++j) sum -= m_(i, j) * x_(j);
    x_(i) = sum * reciprocal(m_(i, i));
  }
  Complex value = d_(output, input);
  for (Eigen::Index i = 0; i < n; ++i) value += c_q_(output, i) * x_(i);
  return value;
}

std::complex<double> frequency_response(const LinearSystem& system, double omega_rad_s,
                                        Eigen::Index input, Eigen::Index output) {
  return FrequencyResponse(system)(omega_rad_s, input, output);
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
