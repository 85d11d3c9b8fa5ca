#include "optimizers/sweep/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "optimizers/sweep/distributions.hpp"

namespace tandem::sweep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double sum_of(std::span<const double> values) {
  return std::accumulate(values.begin(), values.end(), 0.0);
}

// Type-7 quantile of sorted values (p in [0, 1]).
double sorted_quantile(std::span<const double> sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto below = static_cast<std::size_t>(std::floor(h));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (h - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

std::vector<double> ranks(std::span<const double> values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> rank(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    const double average = 0.5 * static_cast<double>(i + j) + 1.0;  // ranks from 1, ties averaged
    for (std::size_t m = i; m <= j; ++m) rank[order[m]] = average;
    i = j + 1;
  }
  return rank;
}

double pearson(std::span<const double> x, std::span<const double> y) {
  const double n = static_cast<double>(x.size());
  const double mx = sum_of(x) / n;
  const double my = sum_of(y) / n;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0.0 && syy > 0.0 ? sxy / std::sqrt(sxx * syy) : kNaN;
}

// The Saltelli estimators on the rows `rows` (indices into the row arrays, repeats allowed).
void saltelli_estimators(std::span<const double> f_a, std::span<const double> f_b,
                         std::span<const double> f_ab, std::size_t k,
                         std::span<const std::size_t> rows, std::vector<double>& first,
                         std::vector<double>& total) {
  const double n = static_cast<double>(rows.size());
  double sum = 0.0, sum_squares = 0.0;
  for (const std::size_t j : rows) {
    sum += f_a[j] + f_b[j];
    sum_squares += f_a[j] * f_a[j] + f_b[j] * f_b[j];
  }
  const double mean = sum / (2.0 * n);
  const double variance = sum_squares / (2.0 * n) - mean * mean;
  first.assign(k, 0.0);
  total.assign(k, 0.0);
  for (const std::size_t j : rows) {
    for (std::size_t i = 0; i < k; ++i) {
      const double ab = f_ab[j * k + i];
      // f_B centred on the mean: the same expectation (f_ABi - f_A has mean zero), but without
      // the mean^2 / V growth of the estimator's variance for a margin far from zero.
      first[i] += (f_b[j] - mean) * (ab - f_a[j]);
      total[i] += (f_a[j] - ab) * (f_a[j] - ab);
    }
  }
  for (std::size_t i = 0; i < k; ++i) {
    first[i] = variance > 0.0 ? first[i] / n / variance : kNaN;
    total[i] = variance > 0.0 ? total[i] / (2.0 * n) / variance : kNaN;
  }
}

}  // namespace

// A quantity that does not vary over the sample: a margin held at its bound by a sizing loop (a
// tail sized to its C_n_beta target) scatters by rounding alone, and its rank correlations and
// Sobol indices would rank that noise. Constant: a spread of at most 1e-9 of its largest magnitude
// (rounding of a value computed in about 1e2 operations is about 1e-14 of it), or at most 1e-12
// in its own unit (a margin that is zero by construction, whose every scale is its rounding).
bool is_constant(std::span<const double> values) {
  if (values.empty()) return true;
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  const double magnitude = std::max(std::abs(*low), std::abs(*high));
  return *high - *low <= std::max(1e-9 * magnitude, 1e-12);
}

double two_sided_z(double confidence) { return normal_quantile(0.5 * (1.0 + confidence)); }

Proportion wilson(std::size_t successes, std::size_t trials, double confidence) {
  Proportion result{.successes = successes, .trials = trials, .probability = kNoEstimate};
  if (trials == 0) return result;
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z = two_sided_z(confidence);
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  result.probability = {p, std::max(0.0, centre - half), std::min(1.0, centre + half)};
  return result;
}

Estimate mean_estimate(std::span<const double> values, double confidence) {
  if (values.size() < 2) return values.empty() ? kNoEstimate : Estimate{values[0], kNaN, kNaN};
  const double n = static_cast<double>(values.size());
  const double mean = sum_of(values) / n;
  double squares = 0.0;
  for (const double v : values) squares += (v - mean) * (v - mean);
  const double half = two_sided_z(confidence) * std::sqrt(squares / (n - 1.0) / n);
  return {mean, mean - half, mean + half};
}

Estimate sd_estimate(std::span<const double> values, double confidence) {
  if (values.size() < 4) return kNoEstimate;
  const double n = static_cast<double>(values.size());
  const double mean = sum_of(values) / n;
  double m2 = 0.0, m4 = 0.0;
  for (const double v : values) {
    const double d2 = (v - mean) * (v - mean);
    m2 += d2;
    m4 += d2 * d2;
  }
  const double s2 = m2 / (n - 1.0);
  const double s = std::sqrt(s2);
  const double variance_of_s2 = std::max(0.0, (m4 / n - s2 * s2 * (n - 3.0) / (n - 1.0)) / n);
  const double half =
      s > 0.0 ? two_sided_z(confidence) * std::sqrt(variance_of_s2) / (2.0 * s) : 0.0;
  return {s, std::max(0.0, s - half), s + half};
}

Estimate quantile_estimate(std::vector<double> values, double p, double confidence) {
  if (values.empty()) return kNoEstimate;
  std::sort(values.begin(), values.end());
  const double n = static_cast<double>(values.size());
  const double spread = two_sided_z(confidence) * std::sqrt(n * p * (1.0 - p));
  // 1-based ranks of the order statistics that bound the interval.
  const double low_rank = std::clamp(std::floor(n * p - spread), 1.0, n);
  const double high_rank = std::clamp(std::ceil(n * p + spread), 1.0, n);
  return {sorted_quantile(values, p), values[static_cast<std::size_t>(low_rank) - 1],
          values[static_cast<std::size_t>(high_rank) - 1]};
}

Estimate spearman(std::span<const double> x, std::span<const double> y, double confidence) {
  if (x.size() < 4) return kNoEstimate;
  const double rho = pearson(ranks(x), ranks(y));
  if (!std::isfinite(rho)) return kNoEstimate;
  if (std::abs(rho) >= 1.0) return {rho, rho, rho};
  const double half =
      two_sided_z(confidence) * std::sqrt(1.06 / (static_cast<double>(x.size()) - 3.0));
  return {rho, std::tanh(std::atanh(rho) - half), std::tanh(std::atanh(rho) + half)};
}

SobolEstimates sobol_indices(std::span<const double> f_a, std::span<const double> f_b,
                             std::span<const double> f_ab, std::size_t k, double confidence,
                             std::size_t bootstrap_samples, std::uint64_t seed) {
  SobolEstimates result{std::vector<Estimate>(k, kNoEstimate),
                        std::vector<Estimate>(k, kNoEstimate)};
  const std::size_t n = f_a.size();
  if (n < 2) return result;
  std::vector<std::size_t> rows(n);
  std::iota(rows.begin(), rows.end(), 0);
  std::vector<double> first, total;
  saltelli_estimators(f_a, f_b, f_ab, k, rows, first, total);
  // Percentile bootstrap over the rows (Efron and Tibshirani 1993, ch. 13); the generator is
  // seeded, so the interval is reproducible.
  std::vector<std::vector<double>> boot_first(k), boot_total(k);
  std::mt19937_64 rng(seed);
  std::vector<double> b_first, b_total;
  for (std::size_t b = 0; b < bootstrap_samples; ++b) {
    for (auto& row : rows) row = static_cast<std::size_t>((rng() >> 11) * 0x1.0p-53 * n);
    saltelli_estimators(f_a, f_b, f_ab, k, rows, b_first, b_total);
    for (std::size_t i = 0; i < k; ++i) {
      boot_first[i].push_back(b_first[i]);
      boot_total[i].push_back(b_total[i]);
    }
  }
  const double tail = 0.5 * (1.0 - confidence);
  for (std::size_t i = 0; i < k; ++i) {
    if (!std::isfinite(first[i])) continue;
    for (auto* samples : {&boot_first[i], &boot_total[i]}) {
      std::erase_if(*samples, [](double v) { return !std::isfinite(v); });
      std::sort(samples->begin(), samples->end());
    }
    if (boot_first[i].empty() || boot_total[i].empty()) continue;
    result.first_order[i] = {first[i], sorted_quantile(boot_first[i], tail),
                             sorted_quantile(boot_first[i], 1.0 - tail)};
    result.total[i] = {total[i], sorted_quantile(boot_total[i], tail),
                       sorted_quantile(boot_total[i], 1.0 - tail)};
  }
  return result;
}

}  // namespace tandem::sweep
