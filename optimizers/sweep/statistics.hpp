#pragma once

// The statistics of an uncertainty study, from its recorded cases: for each output and constraint
// margin the mean, standard deviation and quantiles with confidence intervals; the probability
// that each constraint holds, and that all hold together (Wilson intervals); the share of cases
// that failed; Spearman rank correlations of each margin with each uncertain input; and, from
// Saltelli's design, first-order and total Sobol indices with bootstrap intervals.
//
// Failed cases (not converged, or a discipline that could not be evaluated) are never dropped
// silently:
// - in a probability they count as trials in which the requirement was not shown to hold, so
//   P(holds) is a lower bound; it would be at most failed / cases higher had they all held;
// - the moments, quantiles and rank correlations are over the converged cases, whose count is
//   reported next to the number that failed;
// - a Saltelli row with a failed case among its k + 2 is left out of the indices, and the number
//   of rows left out is reported.
//
// The intervals assume independent samples (Monte Carlo). A Latin hypercube's mean of any
// square-integrable output (a probability is the mean of an indicator) has a variance at most
// N / (N - 1) times that of independent samples of the same size (Owen 1997), so for it those
// intervals are conservative.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/study.hpp"

namespace tandem::sweep {

// An estimate with its confidence interval.
struct Estimate {
  double value = 0.0;
  double lower = 0.0;
  double upper = 0.0;
};

// A proportion: successes of trials with its Wilson score interval (Wilson 1927).
struct Proportion {
  std::size_t successes = 0;
  std::size_t trials = 0;
  Estimate probability;
};

struct QuantityStatistics {
  std::string name = {};    // an output column, or "margin:<constraint>"
  std::size_t count = 0;    // converged cases with a finite value
  std::size_t missing = 0;  // cases without one (failed, or a non-finite value)
  Estimate mean = {};
  Estimate sd = {};
  std::vector<Estimate> quantiles = {};  // at StatisticsOptions::quantiles
};

struct ConstraintProbability {
  std::string constraint;  // a constraint name, or "all" for every constraint together
  Proportion holds;        // failed cases count as not shown to hold
  std::size_t failed = 0;  // cases that failed (included in holds.trials)
};

struct RankCorrelation {
  std::string constraint;
  std::string input;  // the input's first name
  std::size_t count = 0;
  Estimate rho;  // Spearman's rho of the margin with the input, Fisher-z interval
};

struct SobolIndex {
  std::string constraint;
  std::string input;
  std::size_t rows = 0;          // Saltelli rows used
  std::size_t dropped_rows = 0;  // rows with a failed case, left out
  Estimate first_order;          // S_i
  Estimate total;                // S_Ti
};

struct UncertaintyReport {
  double confidence = 0.95;
  std::vector<double> quantile_levels;  // of QuantityStatistics::quantiles
  std::size_t cases = 0;   // the statistical sample: every case, or Saltelli's A and B cases
  std::size_t failed = 0;  // of those
  Proportion failed_share;
  std::vector<QuantityStatistics> quantities;
  std::vector<ConstraintProbability> probabilities;  // each constraint, then "all"
  std::vector<RankCorrelation> correlations;         // per constraint, by |rho|, largest first
  std::vector<SobolIndex> sobol;                     // per constraint, by S_Ti, largest first
};

// The statistics of a complete uncertainty study; `cases` holds every case, in any order.
[[nodiscard]] UncertaintyReport analyse(const Study& study, std::span<const CaseResult> cases);

// The building blocks, for tests: each takes the values of one quantity.
// No estimate (too few values): every field NaN.
inline constexpr Estimate kNoEstimate{std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::quiet_NaN()};
// A quantity that does not vary over the sample, whose rank correlations and Sobol indices would
// rank rounding noise: a spread of at most 1e-9 of its largest magnitude, or 1e-12 in its unit.
[[nodiscard]] bool is_constant(std::span<const double> values);
// The z of a two-sided interval at `confidence`: Phi^-1((1 + confidence) / 2).
[[nodiscard]] double two_sided_z(double confidence);
[[nodiscard]] Proportion wilson(std::size_t successes, std::size_t trials, double confidence);
// Mean with its normal interval, mean +- z s / sqrt(n).
[[nodiscard]] Estimate mean_estimate(std::span<const double> values, double confidence);
// Sample standard deviation with the large-sample interval of s from the fourth moment (delta
// method: Var(s^2) = (m4 - s^4 (n - 3) / (n - 1)) / n; se(s) = se(s^2) / (2 s)).
[[nodiscard]] Estimate sd_estimate(std::span<const double> values, double confidence);
// The p-quantile (linear interpolation between order statistics, Hyndman and Fan 1996 type 7)
// with the distribution-free order-statistic interval: ranks n p -+ z sqrt(n p (1 - p)).
[[nodiscard]] Estimate quantile_estimate(std::vector<double> values, double p, double confidence);
// Spearman's rho (average ranks for ties) with the Fisher-z interval, variance 1.06 / (n - 3)
// (Fieller, Hartley and Pearson 1957).
[[nodiscard]] Estimate spearman(std::span<const double> x, std::span<const double> y,
                                double confidence);
// First-order and total Sobol indices from Saltelli's design: f_a, f_b and f_ab (row-major, f_ab[j
// * k + i] is row j with input i from B). S_i = mean(f_B (f_ABi - f_A)) / V (Saltelli et al.
// 2010, Table 2 (b)); S_Ti = mean((f_A - f_ABi)^2) / (2 V) (Jansen 1999, same table (f)); V the
// variance of f_A and f_B together. Percentile bootstrap intervals over the rows, seeded.
struct SobolEstimates {
  std::vector<Estimate> first_order;
  std::vector<Estimate> total;
};
[[nodiscard]] SobolEstimates sobol_indices(std::span<const double> f_a, std::span<const double> f_b,
                                           std::span<const double> f_ab, std::size_t inputs,
                                           double confidence, std::size_t bootstrap_samples,
                                           std::uint64_t seed);

// The report's tables in the study database (docs/config.md lists them): `statistics`,
// `quantiles`, `probabilities`, `rank_correlations`, `sobol_indices`; each replaced whole.
void write_report(Recorder& recorder, const UncertaintyReport& report);
// Drops those tables (before a run adds cases, so no table describes fewer cases than recorded).
void drop_report(Recorder& recorder);

// The one-screen summary: failed share, each constraint's probability, all together, the
// leading inputs of each margin, and each output's mean, sd and quantiles.
[[nodiscard]] std::string summary_text(const UncertaintyReport& report);

}  // namespace tandem::sweep
