#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/problem.hpp"
#include "optimizers/multi_start.hpp"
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

// A multi-start's runs (start, optimum, objective, success, termination) and its distinct
// optima, best first (multi_start_report.cpp).
[[nodiscard]] nlohmann::json multi_start_json(const MultiStartOptions& options,
                                              const MultiStartResult& result);
[[nodiscard]] std::string multi_start_text(const MultiStartOptions& options,
                                           const MultiStartResult& result);

}  // namespace tandem
