#include "optimizers/multi_start.hpp"

#include <algorithm>
#include <cmath>

#include "optimizers/sweep/sampling.hpp"

namespace tandem {

namespace {

bool same_optimum(const OptimizationSpec& spec, const std::vector<double>& a,
                  const std::vector<double>& b) {
  for (std::size_t i = 0; i < spec.design_variables.size(); ++i) {
    const DesignVariable& dv = spec.design_variables[i];
    if (std::abs(a[i] - b[i]) > kDistinctOptimumTolerance * (dv.upper - dv.lower)) return false;
  }
  return true;
}

// Better in the spec's sense: a successful run before a failed one, then the objective.
bool better(const OptimizationSpec& spec, const OptimizationResult& a,
            const OptimizationResult& b) {
  if (a.success != b.success) return a.success;
  if (std::isnan(b.objective)) return !std::isnan(a.objective);
  if (std::isnan(a.objective)) return false;
  return spec.sense == Sense::minimize ? a.objective < b.objective : a.objective > b.objective;
}

}  // namespace

std::vector<std::vector<double>> latin_hypercube_starts(const OptimizationSpec& spec,
                                                        const MultiStartOptions& options) {
  std::vector<double> lower, upper;
  for (const DesignVariable& dv : spec.design_variables) {
    lower.push_back(dv.lower);
    upper.push_back(dv.upper);
  }
  return sweep::scale(sweep::latin_hypercube(options.starts, lower.size(), options.seed), lower,
                      upper);
}

std::vector<DistinctOptimum> distinct_optima(const OptimizationSpec& spec,
                                             const std::vector<OptimizationResult>& runs) {
  // Runs in order of quality, so that each group's first run is its best.
  std::vector<std::size_t> order(runs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return better(spec, runs[a], runs[b]); });
  std::vector<DistinctOptimum> optima;
  for (const std::size_t k : order) {
    const OptimizationResult& run = runs[k];
    if (!run.optimum_converged()) continue;  // no optimum to group
    const auto found = std::find_if(optima.begin(), optima.end(), [&](const DistinctOptimum& o) {
      return same_optimum(spec, o.design, run.design);
    });
    if (found != optima.end()) {
      found->runs.push_back(k);
    } else {
      optima.push_back(
          {.design = run.design, .objective = run.objective, .success = run.success, .runs = {k}});
    }
  }
  return optima;
}

MultiStartResult optimize_from_starts(const Optimizer& optimizer, const Problem& problem,
                                      const OptimizationSpec& spec,
                                      const MultiStartOptions& options) {
  MultiStartResult result;
  result.starts = latin_hypercube_starts(spec, options);
  for (const std::vector<double>& start : result.starts) {
    OptimizationSpec from_start = spec;
    for (std::size_t i = 0; i < start.size(); ++i)
      from_start.design_variables[i].initial = start[i];
    result.runs.push_back(optimizer.optimize(problem, from_start));
  }
  result.optima = distinct_optima(spec, result.runs);
  if (!result.optima.empty()) result.best = result.optima.front().runs.front();
  return result;
}

}  // namespace tandem
