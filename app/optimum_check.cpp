#include "app/optimum_check.hpp"

#include <algorithm>

#include "core/errors.hpp"
#include "core/result.hpp"
#include "core/text.hpp"
#include "optimizers/config_reader.hpp"

namespace tandem::app {

std::vector<std::string> read_checked_at_optimum(const Registry& registry, const ConfigNode& root) {
  std::vector<std::string> names;
  if (!root.has("optimization")) return names;
  const ConfigNode section = root.object("optimization");
  if (!section.has(kCheckedAtOptimumKey)) return names;
  for (const ConfigNode& element : section.array(kCheckedAtOptimumKey, 1)) {
    if (!element.json().is_string()) {
      throw InputError(element.pointer(),
                       "expected a discipline name, got " + describe_json_type(element.json()));
    }
    const std::string name = element.json().get<std::string>();
    if (registry.find(name) == nullptr) {
      throw InputError(element.pointer(), "unknown discipline \"" + name + "\"" +
                                              did_you_mean(name, registry.names()));
    }
    if (!root.has(name)) {
      throw InputError(element.pointer(),
                       "the config has no \"" + name + "\" section to check at the optimum");
    }
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      throw InputError(element.pointer(), "\"" + name + "\" is named twice");
    }
    element.mark_read();
    names.push_back(name);
  }
  return names;
}

std::shared_ptr<ConfigDocument> without_sections(const ConfigDocument& document,
                                                 const std::vector<std::string>& sections) {
  nlohmann::json json = document.json();
  for (const auto& name : sections) json.erase(name);
  return ConfigDocument::from_json(std::move(json), document.source());
}

bool OptimumCheck::holds() const {
  return run.solve.converged() && std::all_of(constraints.begin(), constraints.end(),
                                              [](const ConstraintResult& c) { return c.holds; });
}

OptimumCheck check_at_optimum(const Problem& full, const OptimizationSpec& spec,
                              const OptimizationResult& result,
                              std::vector<std::string> disciplines) {
  std::vector<double> values = full.start;
  for (std::size_t i = 0; i < spec.design_variables.size(); ++i) {
    values[full.model->variable(spec.design_variables[i].name).start] = result.design[i];
  }
  OptimumCheck check{
      .disciplines = std::move(disciplines), .run = converge(full, values), .constraints = {}};
  const auto& imposed = result.constraint_names;
  for (const ConstraintResult& c : check.run.constraints) {
    if (std::find(imposed.begin(), imposed.end(), c.name) == imposed.end()) {
      check.constraints.push_back(c);
    }
  }
  return check;
}

nlohmann::json optimum_check_json(const OptimumCheck& check) {
  return {{"disciplines", check.disciplines},
          {"note",
           "converged once at the returned design with these disciplines (outside the "
           "optimisation); their constraints were not imposed during it"},
          {"status", to_string(check.run.solve.status)},
          {"holds", check.holds()},
          {"constraints", constraints_json(check.constraints)}};
}

std::string optimum_check_text(const OptimumCheck& check) {
  std::string names;
  for (const auto& name : check.disciplines) names += (names.empty() ? "" : ", ") + name;
  std::string text = "\nChecked at the optimum, outside the optimisation (" + names +
                     "): " + to_string(check.run.solve.status) + "\n";
  for (const ConstraintResult& c : check.constraints) {
    text += "  " + std::string(c.holds ? "ok       " : "VIOLATED ") + c.name + "  margin " +
            format_number(c.margin) + (c.unit == "-" ? "" : " " + c.unit) + "\n";
  }
  return text;
}

}  // namespace tandem::app
