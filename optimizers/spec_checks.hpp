#pragma once

// Checks of an optimisation spec against an assembled model. Each returns an empty string when
// the item fits the model, otherwise the reason in words (with the closest name for an unknown
// one); the config reader adds the JSON pointer, the evaluator throws it as it is.
#include <string>
#include <vector>

#include "core/model.hpp"
#include "optimizers/optimizer.hpp"

namespace tandem {

// A design variable must be a scalar parameter of the model (an input nobody produces).
[[nodiscard]] std::string check_design_variable_name(const Model& model, const std::string& name);
// The name of variables[index] is not used by an earlier design variable.
[[nodiscard]] std::string check_design_variable_unique(const std::vector<DesignVariable>& variables,
                                                       std::size_t index);
// Finite lower < upper inside the variable's allowed range, and lower <= initial <= upper.
[[nodiscard]] std::string check_design_variable_bounds(const Model& model,
                                                       const DesignVariable& variable);
// The objective must be a scalar output (produced by a component).
[[nodiscard]] std::string check_objective_name(const Model& model, const std::string& name);
// A constraint may name any scalar variable of the model.
[[nodiscard]] std::string check_constraint_variable(const Model& model, const std::string& name);
// At least one finite end, lower <= upper.
[[nodiscard]] std::string check_constraint_bounds(const OutputConstraint& constraint);
// Tolerances and counts in range; the algorithm is checked by the backend.
[[nodiscard]] std::string check_backend_options(const BackendOptions& options);

}  // namespace tandem
