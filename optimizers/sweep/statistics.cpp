#include "optimizers/sweep/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>

#include "core/text.hpp"
#include "optimizers/sweep/distributions.hpp"

namespace tandem::sweep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const Estimate kNoEstimate{kNaN, kNaN, kNaN};

bool succeeded(const CaseResult& c) { return c.status == "converged" || c.status == "evaluated"; }

// A quantity that does not vary over the sample: a margin held at its bound by a sizing loop (a
// tail sized to its C_n_beta target) scatters by rounding alone, and its rank correlations and
// Sobol indices would rank that noise. Constant: a spread of at most 1e-9 of its largest magnitude
// (rounding of a value computed in about 1e2 operations is about 1e-14 of it), or at most 1e-12
// in its own unit (a margin that is zero by construction, whose every scale is its rounding).
bool constant(std::span<const double> values) {
  if (values.empty()) return true;
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  const double magnitude = std::max(std::abs(*low), std::abs(*high));
  return *high - *low <= std::max(1e-9 * magnitude, 1e-12);
}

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

std::string percent(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f %%", 100.0 * fraction);
  return buffer;
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

}  // namespace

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

UncertaintyReport analyse(const Study& study, std::span<const CaseResult> cases) {
  const StatisticsOptions& options = study.statistics;
  const std::size_t k = study.inputs.size();
  const std::size_t per_row = study.saltelli ? k + 2 : 1;
  std::vector<const CaseResult*> by_index(study.case_count, nullptr);
  for (const CaseResult& c : cases) {
    if (c.index < by_index.size()) by_index[c.index] = &c;
  }
  // The statistical sample: every case, or Saltelli's A and B (independent draws of the joint
  // distribution; the AB_i cases repeat A's values but one).
  std::vector<const CaseResult*> sample;
  for (std::size_t i = 0; i < by_index.size(); ++i) {
    if (by_index[i] != nullptr && i % per_row < 2) sample.push_back(by_index[i]);
  }
  UncertaintyReport report;
  report.confidence = options.confidence;
  report.quantile_levels = options.quantiles;
  report.cases = sample.size();
  report.failed = static_cast<std::size_t>(
      std::count_if(sample.begin(), sample.end(), [](const auto* c) { return !succeeded(*c); }));
  report.failed_share = wilson(report.failed, report.cases, options.confidence);

  auto describe = [&](const std::string& name, auto value_of) {
    QuantityStatistics q{.name = name};
    std::vector<double> values;
    for (const CaseResult* c : sample) {
      const double v = succeeded(*c) ? value_of(*c) : kNaN;
      if (std::isfinite(v)) values.push_back(v);
    }
    q.count = values.size();
    q.missing = sample.size() - values.size();
    q.mean = mean_estimate(values, options.confidence);
    q.sd = sd_estimate(values, options.confidence);
    for (const double p : options.quantiles) {
      q.quantiles.push_back(quantile_estimate(values, p, options.confidence));
    }
    report.quantities.push_back(std::move(q));
  };
  for (std::size_t o = 0; o < study.outputs.size(); ++o) {
    describe(study.outputs[o].column, [o](const CaseResult& c) { return c.outputs[o]; });
  }
  for (std::size_t m = 0; m < study.constraints.size(); ++m) {
    describe("margin:" + study.constraints[m], [m](const CaseResult& c) { return c.margins[m]; });
  }

  std::size_t all_hold = 0;
  std::vector<std::size_t> holds(study.constraints.size(), 0);
  for (const CaseResult* c : sample) {
    if (!succeeded(*c)) continue;
    bool all = true;
    for (std::size_t m = 0; m < holds.size(); ++m) {
      holds[m] += c->holds[m] == 1 ? 1 : 0;
      all = all && c->holds[m] == 1;
    }
    all_hold += all ? 1 : 0;
  }
  for (std::size_t m = 0; m < holds.size(); ++m) {
    report.probabilities.push_back(
        {study.constraints[m], wilson(holds[m], report.cases, options.confidence), report.failed});
  }
  report.probabilities.push_back(
      {"all", wilson(all_hold, report.cases, options.confidence), report.failed});

  // The first column of each input: the value its first name took.
  std::vector<std::size_t> first_column(k, 0);
  for (std::size_t i = 1; i < k; ++i) {
    first_column[i] = first_column[i - 1] + study.inputs[i - 1].names.size();
  }
  for (std::size_t m = 0; m < study.constraints.size(); ++m) {
    std::vector<RankCorrelation> rows;
    for (std::size_t i = 0; i < k; ++i) {
      std::vector<double> x, y;
      for (const CaseResult* c : sample) {
        if (succeeded(*c) && std::isfinite(c->margins[m])) {
          x.push_back(c->inputs[first_column[i]]);
          y.push_back(c->margins[m]);
        }
      }
      rows.push_back({study.constraints[m], study.inputs[i].names.front(), x.size(),
                      constant(y) ? kNoEstimate : spearman(x, y, options.confidence)});
    }
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
      const double ra = std::isfinite(a.rho.value) ? std::abs(a.rho.value) : -1.0;
      const double rb = std::isfinite(b.rho.value) ? std::abs(b.rho.value) : -1.0;
      return ra > rb;
    });
    report.correlations.insert(report.correlations.end(), rows.begin(), rows.end());
  }

  if (!study.saltelli) return report;
  for (std::size_t m = 0; m < study.constraints.size(); ++m) {
    std::vector<double> f_a, f_b, f_ab;
    std::size_t dropped = 0;
    for (std::uint64_t row = 0; row < study.samples; ++row) {
      bool usable = true;
      for (std::size_t b = 0; b < per_row; ++b) {
        const CaseResult* c = by_index[row * per_row + b];
        usable = usable && c != nullptr && succeeded(*c) && std::isfinite(c->margins[m]);
      }
      if (!usable) {
        ++dropped;
        continue;
      }
      f_a.push_back(by_index[row * per_row]->margins[m]);
      f_b.push_back(by_index[row * per_row + 1]->margins[m]);
      for (std::size_t i = 0; i < k; ++i)
        f_ab.push_back(by_index[row * per_row + 2 + i]->margins[m]);
    }
    std::vector<double> all = f_a;
    all.insert(all.end(), f_b.begin(), f_b.end());
    const SobolEstimates indices = constant(all)
                                       ? SobolEstimates{std::vector<Estimate>(k, kNoEstimate),
                                                        std::vector<Estimate>(k, kNoEstimate)}
                                       : sobol_indices(f_a, f_b, f_ab, k, options.confidence,
                                                       options.bootstrap_samples, study.seed + m);
    std::vector<SobolIndex> rows;
    for (std::size_t i = 0; i < k; ++i) {
      rows.push_back({study.constraints[m], study.inputs[i].names.front(), f_a.size(), dropped,
                      indices.first_order[i], indices.total[i]});
    }
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
      const double ta = std::isfinite(a.total.value) ? a.total.value : -1.0;
      const double tb = std::isfinite(b.total.value) ? b.total.value : -1.0;
      return ta > tb;
    });
    report.sobol.insert(report.sobol.end(), rows.begin(), rows.end());
  }
  return report;
}

namespace {

const std::vector<std::string> kReportTables = {"statistics", "quantiles", "probabilities",
                                                "rank_correlations", "sobol_indices"};

std::vector<Recorder::Cell> cells(const Estimate& e) { return {e.value, e.lower, e.upper}; }

void append(std::vector<Recorder::Cell>& row, const Estimate& e) {
  const auto more = cells(e);
  row.insert(row.end(), more.begin(), more.end());
}

}  // namespace

void drop_report(Recorder& recorder) {
  for (const auto& table : kReportTables) recorder.drop_table(table);
}

void write_report(Recorder& recorder, const UncertaintyReport& report) {
  using Row = std::vector<Recorder::Cell>;
  auto count = [](std::size_t n) { return static_cast<std::int64_t>(n); };
  std::vector<Row> statistics, quantiles, probabilities, correlations, sobol;
  for (const auto& q : report.quantities) {
    Row row{q.name, count(q.count), count(q.missing)};
    append(row, q.mean);
    append(row, q.sd);
    statistics.push_back(std::move(row));
    for (std::size_t i = 0; i < q.quantiles.size(); ++i) {
      Row level{q.name, report.quantile_levels[i]};
      append(level, q.quantiles[i]);
      quantiles.push_back(std::move(level));
    }
  }
  for (const auto& p : report.probabilities) {
    Row row{p.constraint, count(p.holds.successes), count(p.holds.trials), count(p.failed)};
    append(row, p.holds.probability);
    row.emplace_back(report.confidence);
    probabilities.push_back(std::move(row));
  }
  std::int64_t rank = 0;  // of an input within its constraint, from 1
  for (std::size_t i = 0; i < report.correlations.size(); ++i) {
    const auto& r = report.correlations[i];
    const bool first = i == 0 || report.correlations[i - 1].constraint != r.constraint;
    rank = first ? 1 : rank + 1;
    Row row{r.constraint, r.input, rank, count(r.count)};
    append(row, r.rho);
    correlations.push_back(std::move(row));
  }
  for (std::size_t i = 0; i < report.sobol.size(); ++i) {
    const auto& s = report.sobol[i];
    const bool first = i == 0 || report.sobol[i - 1].constraint != s.constraint;
    rank = first ? 1 : rank + 1;
    Row row{s.constraint, s.input, rank, count(s.rows), count(s.dropped_rows)};
    append(row, s.first_order);
    append(row, s.total);
    sobol.push_back(std::move(row));
  }
  recorder.write_table("statistics",
                       {"quantity", "count", "missing", "mean", "mean_lower", "mean_upper", "sd",
                        "sd_lower", "sd_upper"},
                       statistics);
  recorder.write_table("quantiles", {"quantity", "level", "value", "lower", "upper"}, quantiles);
  recorder.write_table("probabilities",
                       {"constraint", "successes", "trials", "failed", "probability", "lower",
                        "upper", "confidence"},
                       probabilities);
  recorder.write_table("rank_correlations",
                       {"constraint", "input", "rank", "count", "rho", "lower", "upper"},
                       correlations);
  if (!sobol.empty()) {
    recorder.write_table("sobol_indices",
                         {"constraint", "input", "rank", "rows", "dropped_rows", "first_order",
                          "first_lower", "first_upper", "total", "total_lower", "total_upper"},
                         sobol);
  }
  recorder.set_metadata("statistics_cases", std::to_string(report.cases));
  recorder.set_metadata("statistics_failed", std::to_string(report.failed));
  recorder.set_metadata("statistics_confidence", format_number(report.confidence));
}

std::string summary_text(const UncertaintyReport& report) {
  const std::string level = percent(report.confidence);
  std::string text = "uncertainty: " + std::to_string(report.cases) + " samples, " +
                     std::to_string(report.failed) + " failed (" +
                     percent(report.failed_share.probability.value) + "); a failed case counts " +
                     "as a requirement not shown to hold\n";
  text += "probability that each requirement holds, " + level + " Wilson interval; " +
          "inputs by |Spearman rho| of its margin:\n";
  std::size_t width = 12;
  for (const auto& p : report.probabilities) width = std::max(width, p.constraint.size());
  for (const auto& p : report.probabilities) {
    const auto& e = p.holds.probability;
    std::string line = "  " + p.constraint + std::string(width - p.constraint.size(), ' ') + "  " +
                       number(e.value) + " [" + number(e.lower) + ", " + number(e.upper) + "]";
    int shown = 0;
    for (const auto& r : report.correlations) {
      if (r.constraint != p.constraint || !std::isfinite(r.rho.value) || shown == 3) continue;
      line += (shown++ == 0 ? "   " : ", ") + r.input + " " + number(r.rho.value);
    }
    text += line + "\n";
  }
  if (!report.sobol.empty()) {
    text += "Sobol indices of each margin (first-order S, total ST), inputs by ST:\n";
    std::string current;
    int shown = 0;
    for (const auto& s : report.sobol) {
      if (s.constraint != current) {
        current = s.constraint;
        shown = 0;
        text += "  " + current + " (" + std::to_string(s.rows) + " rows, " +
                std::to_string(s.dropped_rows) + " left out):";
      }
      if (!std::isfinite(s.total.value)) {
        if (shown++ == 0) text += " the margin does not vary";
      } else if (shown++ < 3) {
        text +=
            " " + s.input + " S " + number(s.first_order.value) + " ST " + number(s.total.value);
      }
      if (&s == &report.sobol.back() || (&s + 1)->constraint != current) text += "\n";
    }
  }
  text += "outputs and margins over the converged cases: mean, sd, quantiles\n";
  for (const auto& q : report.quantities) {
    text += "  " + q.name + ": mean " + number(q.mean.value) + ", sd " + number(q.sd.value);
    for (const auto& e : q.quantiles) text += ", " + number(e.value);
    if (q.missing > 0) text += " (" + std::to_string(q.missing) + " without a value)";
    text += "\n";
  }
  return text;
}

}  // namespace tandem::sweep
