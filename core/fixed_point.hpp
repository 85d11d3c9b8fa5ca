#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/model.hpp"

namespace tandem {

// Options of the Gauss-Seidel fixed-point iteration on a model's coupling variables.
struct FixedPointOptions {
  std::size_t max_iterations = 100;
  // Converged when every coupling variable changes by at most
  // absolute_tolerance + relative_tolerance * |value| in one iteration.
  double absolute_tolerance = 1e-10;
  double relative_tolerance = 1e-10;
  // Fixed relaxation factor (1 = plain Gauss-Seidel), or the first factor with Aitken.
  double relaxation = 1.0;
  bool aitken = false;
  // Aitken's factor is clamped to [aitken_min, aitken_max], as OpenMDAO's NonlinearBlockGS.
  double aitken_min = 0.1;
  double aitken_max = 2.0;
  // Stalled: the (relative) residual norm has not fallen below (1 - stall_tolerance) x its best
  // value for stall_limit consecutive iterations. 0 disables the test.
  std::size_t stall_limit = 20;
  double stall_tolerance = 1e-3;
  // Diverged: the residual norm exceeds divergence_factor x the first one.
  double divergence_factor = 1e8;

  // Empty when valid; otherwise what is wrong, naming the option.
  [[nodiscard]] std::string validate() const;
};

enum class SolveStatus {
  converged,
  max_iterations,
  stalled,
  diverged,
  non_finite,
  analysis_failed
};

[[nodiscard]] const char* to_string(SolveStatus status);

struct FixedPointResult {
  SolveStatus status = SolveStatus::max_iterations;
  std::size_t iterations = 0;
  // 2-norm of the relative change of the coupling variables in each iteration: each variable's
  // change over its starting magnitude (at least absolute_tolerance / relative_tolerance, or 1
  // when relative_tolerance is 0), so the figure is the same whatever units the variables have.
  std::vector<double> residual_history;
  // The coupling variable with the largest scaled change in the last iteration, its change, and
  // its producer; empty when the model has no coupling.
  std::string worst_variable;
  double worst_change = 0.0;
  std::string worst_component;
  // For analysis_failed: the component that threw and its message.
  std::string failed_component;
  std::string message;

  [[nodiscard]] bool converged() const { return status == SolveStatus::converged; }
};

// Iterates the model to a fixed point. `values` holds the parameters and the starting values of
// the coupling variables; on return it holds the last iterate (all outputs consistent with the
// coupling values of the last pass). Non-convergence is a status, never an exception; an
// AnalysisError inside a component becomes status analysis_failed.
[[nodiscard]] FixedPointResult solve_fixed_point(const Model& model, std::span<double> values,
                                                 const FixedPointOptions& options);

}  // namespace tandem
