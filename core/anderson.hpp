#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace tandem {

// Anderson acceleration of a fixed-point iteration u = G(u) (Walker and Ni, "Anderson
// acceleration for fixed-point iterations", SIAM J. Numer. Anal. 49(4), 2011, type II with
// mixing): from the iterate u_k and its residual f_k = G(u_k) - u_k, and the differences of the
// last m iterates and residuals (columns of dU and dF),
//   gamma   = argmin |f_k - dF gamma|_2,
//   u_{k+1} = u_k + beta f_k - (dU + beta dF) gamma.
// With m = 0 the step is the relaxed iteration u + beta f. On an affine map with m at least the
// dimension it is GMRES, so exact after dimension + 1 residuals (in exact arithmetic).
//
// The caller scales u and f so that their entries are comparable (the fixed-point solver divides
// each coupling slot by its starting magnitude): the least-squares problem weighs them alike.
class AndersonMixing {
 public:
  // `size` unknowns, at most `depth` differences kept (the oldest is dropped first).
  AndersonMixing(std::size_t size, std::size_t depth);

  // The next iterate from u_k and f_k, into `next` (size() entries each). Columns that are
  // numerically dependent on the newer ones (their part orthogonal to them below
  // kDependentColumn of their norm) are dropped, oldest first, so gamma stays well determined.
  void step(std::span<const double> u, std::span<const double> f, double mixing,
            std::span<double> next);

  [[nodiscard]] std::size_t size() const { return size_; }
  // How many differences the last step used.
  [[nodiscard]] std::size_t columns() const { return columns_; }

  static constexpr double kDependentColumn = 1e-8;

 private:
  // Difference column j of the history (j = 0 the newest), of dU or of dF.
  [[nodiscard]] std::span<double> du(std::size_t j);
  [[nodiscard]] std::span<double> df(std::size_t j);
  // Least squares by modified Gram-Schmidt on dF's columns: gamma for the first columns_
  // columns, dropping dependent ones from the back (the oldest).
  void solve_least_squares(std::span<const double> f);

  std::size_t size_;
  std::size_t depth_;
  std::size_t columns_ = 0;
  std::size_t newest_ = 0;  // ring position of column 0
  bool has_previous_ = false;
  std::vector<double> previous_u_, previous_f_;
  std::vector<double> du_, df_;  // depth_ columns of size_ each, a ring
  std::vector<double> q_, r_, gamma_;
};

}  // namespace tandem
