#include "optimizers/sweep/study_optimization.hpp"

#include <algorithm>

#include "core/errors.hpp"
#include "core/summary.hpp"
#include "optimizers/config_reader.hpp"

namespace tandem::sweep {

namespace {

constexpr const char* kSection = "optimization";

}  // namespace

void assemble_optimization_run(const ConfigNode& root, const Registry& registry,
                               nlohmann::json& base, Study& study) {
  study.mode = RunMode::optimize;
  if (!(base.contains(kSection) && base[kSection].is_object())) {
    throw InputError(root.pointer_of("run"),
                     "\"optimize\" runs the base config's optimization "
                     "section at every case; the base config " +
                         study.base_path.string() + " has none");
  }
  // The study's own "optimization" keys replace the base's (a JSON merge patch, RFC 7386): the
  // backend or the budget of a trade study, without another config.
  if (const auto patch = root.optional_object(kSection)) {
    patch->mark_read();
    base[kSection].merge_patch(patch->json());
  }
  const nlohmann::json& section = base[kSection];
  if (section.contains(kCheckedAtOptimumKey) && section[kCheckedAtOptimumKey].is_array()) {
    std::string present;
    for (const auto& name : section[kCheckedAtOptimumKey]) {
      if (name.is_string() && base.contains(name.get<std::string>()))
        present += (present.empty() ? "\"" : ", \"") + name.get<std::string>() + "\"";
    }
    if (!present.empty()) {
      throw InputError(root.pointer_of("run"),
                       "the base config checks " + present +
                           " at the optimum (optimization.checked_at_optimum), which a study of "
                           "optimisations does not: leave it out with \"without\": [" +
                           present + "]");
    }
  }
  study.base_json = base;
  const auto resolved = ConfigDocument::from_json(base, study.base_path.string());
  (void)read_not_assessed(registry, ConfigNode::root(resolved));
  study.problem = std::make_shared<const Problem>(
      assemble_problem(registry, resolved, nullptr, {kSection, kNotAssessedSection}));
  resolved->check_unknown_keys({kSection});
  const ConfigNode node = ConfigNode::root(resolved).object(kSection);
  study.optimization =
      std::make_shared<const OptimizationConfig>(read_optimization_config(node, *study.problem));
  study.optimizer = make_optimizer(study.optimization->backend);
}

void check_inputs_are_not_design_variables(const Study& study) {
  const Model& model = *study.problem->model;
  for (const StudyInput& input : study.inputs) {
    for (const std::string& name : input.names) {
      const auto& variables = study.optimization->spec.design_variables;
      const bool moved = std::any_of(variables.begin(), variables.end(), [&](const auto& dv) {
        return model.variable(dv.name).start == model.variable(name).start;
      });
      if (moved) {
        throw InputError(input.pointer, "\"" + name +
                                            "\" is a design variable of the optimisation, which "
                                            "moves it; a study of optimisations varies what the "
                                            "optimisation holds fixed (a requirement, an input)");
      }
    }
  }
}

}  // namespace tandem::sweep
