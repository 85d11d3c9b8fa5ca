#pragma once

// Multi-start: the optimiser run from N Latin-hypercube starts over the design variables'
// bounds, every run recorded, and the distinct optima they end at. A gradient-free local
// optimiser finds the optimum of the basin it starts in; the starts show whether there is more
// than one.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/problem.hpp"
#include "optimizers/optimizer.hpp"

namespace tandem {

// Two optima are one when every design variable differs by at most this fraction of its range
// (well above the stopping tolerance x_relative_tolerance, 1e-6 or tighter, and far below the
// distance between genuinely different local optima).
inline constexpr double kDistinctOptimumTolerance = 1e-3;

struct MultiStartOptions {
  std::size_t starts = 1;
  std::uint64_t seed = 1;  // of the Latin hypercube
};

struct DistinctOptimum {
  std::vector<double> design;
  double objective = 0.0;
  bool success = false;           // of the best run that found it
  std::vector<std::size_t> runs;  // indices into MultiStartResult::runs
};

struct MultiStartResult {
  std::vector<std::vector<double>> starts;  // the initial design of each run
  std::vector<OptimizationResult> runs;     // one per start
  // Ordered best first: successful optima by objective (in the spec's sense), then the others.
  std::vector<DistinctOptimum> optima;
  std::size_t best = 0;  // the run reported as the result (the first run of optima[0])
};

// The Latin-hypercube starts (McKay, Beckman & Conover 1979), scaled onto the bounds.
[[nodiscard]] std::vector<std::vector<double>> latin_hypercube_starts(
    const OptimizationSpec& spec, const MultiStartOptions& options);

// Runs `optimizer` once per start, each a fresh run with the start as its initial design.
[[nodiscard]] MultiStartResult optimize_from_starts(const Optimizer& optimizer,
                                                    const Problem& problem,
                                                    const OptimizationSpec& spec,
                                                    const MultiStartOptions& options);

// Groups the runs' optima (the spec gives the bounds and the sense).
[[nodiscard]] std::vector<DistinctOptimum> distinct_optima(
    const OptimizationSpec& spec, const std::vector<OptimizationResult>& runs);

}  // namespace tandem
