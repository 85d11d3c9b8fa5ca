#pragma once

// Post-optimality (the result types are in optimizer.hpp): which requirements bind at the
// optimum and what relaxing each would buy.
#include <optional>
#include <string>
#include <vector>

#include "core/constraint.hpp"
#include "core/problem.hpp"
#include "optimizers/optimizer.hpp"

namespace tandem {

class Evaluator;

// A constraint row with margin at most this (in the row's unit, relative to max(1, |bound|)),
// or the constraint tolerance when that is larger, counts as active; a design variable within
// this fraction of its range from a bound is on it.
inline constexpr double kActiveRowTolerance = 1e-6;
inline constexpr double kActiveBoundTolerance = 1e-6;

// The active set at `design` (the converged optimum, the evaluator's last point), its
// multipliers (the backend's when given, else estimated from finite-difference gradients), and
// the bounds that bind. The gradients take up to 2n convergences beyond the evaluation budget
// (none when the backend's last gradient was taken at the optimum); the evaluator logs them as
// sensitivity evaluations after the backend's log was taken.
[[nodiscard]] PostOptimality analyse_optimum(const Problem& problem, const OptimizationSpec& spec,
                                             Evaluator& evaluator,
                                             const std::vector<double>& design,
                                             const std::vector<ConstraintResult>& constraints,
                                             const std::optional<BackendMultipliers>& backend);

// "kg / m", "kg" (per a dimensionless bound), "1 / m", "-".
[[nodiscard]] std::string multiplier_unit(const std::string& objective_unit,
                                          const std::string& bound_unit);

}  // namespace tandem
