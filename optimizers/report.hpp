#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/problem.hpp"
#include "optimizers/optimizer.hpp"

namespace tandem {

// The result document of an optimisation: backend, success, termination reason, the optimum
// (design variables, objective), every imposed constraint there, every evaluation (design
// vector, kind, status, objective, constraint margins, feasibility), and the full converged
// result at the optimum (core's result_json) under "result".
[[nodiscard]] nlohmann::json optimization_json(const Problem& problem, const OptimizationSpec& spec,
                                               const OptimizationResult& result);

// One screen for a person: backend and termination, objective (initial and optimum), design
// variables with their bounds, then core's summary of the converged optimum.
[[nodiscard]] std::string optimization_summary(const Problem& problem, const OptimizationSpec& spec,
                                               const OptimizationResult& result);

}  // namespace tandem
