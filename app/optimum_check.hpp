#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/problem.hpp"
#include "core/registry.hpp"
#include "optimizers/optimizer.hpp"

// Disciplines checked at the optimum instead of inside the optimisation (issue 22): a discipline
// whose outputs are noisy in the design variables, such as cruise_control, which tunes its gains
// with an inner optimiser, stays out of the finite-difference gradients. The optimiser runs on the
// config without their sections; the returned design is then converged once with them (the gains
// re-tuned there) and their requirements are reported beside the optimum.
namespace tandem::app {

// The names in optimization/checked_at_optimum: registered disciplines whose sections the config
// has. Empty when the key is absent. Throws InputError naming the element.
[[nodiscard]] std::vector<std::string> read_checked_at_optimum(const Registry& registry,
                                                               const ConfigNode& root);

// The config without those sections, as the optimiser sees it.
[[nodiscard]] std::shared_ptr<ConfigDocument> without_sections(
    const ConfigDocument& document, const std::vector<std::string>& sections);

struct OptimumCheck {
  std::vector<std::string> disciplines;
  RunResult run;                              // the full config at the optimum
  std::vector<ConstraintResult> constraints;  // those the optimisation did not impose
  [[nodiscard]] bool holds() const;
};

// Converges `full` at the optimiser's design and keeps the constraints it has beyond those the
// optimisation imposed (OptimizationResult::constraint_names).
[[nodiscard]] OptimumCheck check_at_optimum(const Problem& full, const OptimizationSpec& spec,
                                            const OptimizationResult& result,
                                            std::vector<std::string> disciplines);

[[nodiscard]] nlohmann::json optimum_check_json(const OptimumCheck& check);
[[nodiscard]] std::string optimum_check_text(const OptimumCheck& check);

}  // namespace tandem::app
