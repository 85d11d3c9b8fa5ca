#include <algorithm>
#include <cmath>
#include <limits>

#include "optimizers/sweep/statistics.hpp"

namespace tandem::sweep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool succeeded(const CaseResult& c) { return c.status == "converged" || c.status == "evaluated"; }

}  // namespace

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
                      is_constant(y) ? kNoEstimate : spearman(x, y, options.confidence)});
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
    const SobolEstimates indices = is_constant(all)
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

}  // namespace tandem::sweep
