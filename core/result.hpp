#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/problem.hpp"

namespace tandem {

// A number as JSON, null when it is not finite (JSON has no NaN or infinity); an array of them.
[[nodiscard]] nlohmann::json number_json(double value);
[[nodiscard]] nlohmann::json numbers_json(std::span<const double> values);

// Every output by name (scalars as numbers, vectors as arrays).
[[nodiscard]] nlohmann::json outputs_json(const Model& model, std::span<const double> values);
[[nodiscard]] nlohmann::json constraints_json(const std::vector<ConstraintResult>& constraints);

// The identity of the config a result came from: FNV-1a 64-bit of the assembled config document
// (its "extends" chain resolved), as 16 hex digits; empty for a problem built without a config.
// A warm start compares it with its own.
[[nodiscard]] std::string config_hash(const Problem& problem);

// The result document of a run: config_hash, status, iterations, residual history, the slowest
// variable, every output by name, every constraint with value, bounds, margin and whether it holds
// ("all_constraints_hold" is null when the constraints could not be evaluated).
[[nodiscard]] nlohmann::json result_json(const Problem& problem, const RunResult& run);

}  // namespace tandem
