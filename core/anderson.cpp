#include "core/anderson.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace tandem {

namespace {

double dot(std::span<const double> a, std::span<const double> b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i] * b[i];
  return sum;
}

}  // namespace

AndersonMixing::AndersonMixing(std::size_t size, std::size_t depth)
    : size_(size),
      depth_(depth),
      previous_u_(size),
      previous_f_(size),
      du_(size * depth),
      df_(size * depth),
      q_(size * depth),
      r_(depth * depth),
      gamma_(depth) {}

std::span<double> AndersonMixing::du(std::size_t j) {
  return {du_.data() + ((newest_ + j) % depth_) * size_, size_};
}

std::span<double> AndersonMixing::df(std::size_t j) {
  return {df_.data() + ((newest_ + j) % depth_) * size_, size_};
}

void AndersonMixing::solve_least_squares(std::span<const double> f) {
  // Q R = dF (columns newest first), then R gamma = Q' f.
  const auto q = [&](std::size_t j) { return std::span<double>(q_.data() + j * size_, size_); };
  const auto r = [&](std::size_t row, std::size_t column) -> double& {
    return r_[row * depth_ + column];
  };
  for (std::size_t j = 0; j < columns_; ++j) {
    const std::span<double> column = q(j);
    std::copy_n(df(j).begin(), size_, column.begin());
    const double original_norm = std::sqrt(dot(column, column));
    for (std::size_t k = 0; k < j; ++k) {
      r(k, j) = dot(q(k), column);
      for (std::size_t i = 0; i < size_; ++i) column[i] -= r(k, j) * q(k)[i];
    }
    const double norm = std::sqrt(dot(column, column));
    if (!(norm > kDependentColumn * original_norm)) {
      columns_ = j;  // this difference and the older ones add nothing the newer ones lack
      break;
    }
    r(j, j) = norm;
    for (double& value : column) value /= norm;
  }
  for (std::size_t j = columns_; j-- > 0;) {
    double sum = dot(q(j), f);
    for (std::size_t k = j + 1; k < columns_; ++k) sum -= r(j, k) * gamma_[k];
    gamma_[j] = sum / r(j, j);
  }
}

void AndersonMixing::step(std::span<const double> u, std::span<const double> f, double mixing,
                          std::span<double> next) {
  assert(u.size() == size_ && f.size() == size_ && next.size() == size_);
  if (depth_ > 0 && has_previous_) {
    newest_ = (newest_ + depth_ - 1) % depth_;
    columns_ = std::min(columns_ + 1, depth_);
    const std::span<double> new_du = du(0), new_df = df(0);
    for (std::size_t i = 0; i < size_; ++i) {
      new_du[i] = u[i] - previous_u_[i];
      new_df[i] = f[i] - previous_f_[i];
    }
  }
  std::copy(u.begin(), u.end(), previous_u_.begin());
  std::copy(f.begin(), f.end(), previous_f_.begin());
  has_previous_ = true;
  solve_least_squares(f);
  for (std::size_t i = 0; i < size_; ++i) next[i] = u[i] + mixing * f[i];
  for (std::size_t j = 0; j < columns_; ++j) {
    const std::span<const double> column_du = du(j), column_df = df(j);
    for (std::size_t i = 0; i < size_; ++i) {
      next[i] -= gamma_[j] * (column_du[i] + mixing * column_df[i]);
    }
  }
}

}  // namespace tandem
