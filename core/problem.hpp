#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/fixed_point.hpp"
#include "core/model.hpp"
#include "core/parameters.hpp"
#include "core/registry.hpp"

namespace tandem {

// One config assembled once: the model, the solver options and the value vector holding every
// parameter and every coupling variable's starting value. Drivers copy `start` per case and change
// numbers in it; they never re-parse or re-assemble.
struct Problem {
  std::shared_ptr<ConfigDocument> document;
  std::unique_ptr<Model> model;
  FixedPointOptions options;
  std::vector<double> start;
  std::string name;
};

// Builds every registered discipline whose section the config has (in registry order), binds the
// parameters, reads "solver" (options and "initial_values"), checks for unknown keys. Starting
// values come from "solver.initial_values", else the producer's declared default; `warm_start`
// (a previous result's "outputs") overrides both. Throws InputError.
// `driver_sections` name top-level sections that a driver reads itself after assembly (for
// example "optimization"); they are left out of the unknown-key check here, and the driver calls
// `document->check_unknown_keys()` once it has read them.
[[nodiscard]] Problem assemble_problem(const Registry& registry,
                                       std::shared_ptr<ConfigDocument> document,
                                       const nlohmann::json* warm_start = nullptr,
                                       const std::vector<std::string>& driver_sections = {});

// One component on its own, from a document that is its config section (`tandem eval`).
[[nodiscard]] Problem assemble_single(const DisciplineEntry& entry,
                                      std::shared_ptr<ConfigDocument> document);

struct RunResult {
  FixedPointResult solve;
  std::vector<ConstraintResult> constraints;
  std::vector<double> values;

  // False when the run failed before its constraints were evaluated (analysis_failed): an empty
  // list is then no evidence that they hold.
  [[nodiscard]] bool constraints_evaluated() const {
    return solve.status != SolveStatus::analysis_failed;
  }
  [[nodiscard]] bool all_constraints_hold() const;
};

// Converges the problem from `values` (usually a copy of problem.start).
[[nodiscard]] RunResult converge(const Problem& problem, std::vector<double> values);

// Sets a scalar parameter by name; throws InputError for an unknown name or a value out of range.
void set_parameter(const Problem& problem, std::vector<double>& values, const std::string& name,
                   double value);

}  // namespace tandem
