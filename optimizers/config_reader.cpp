#include "optimizers/config_reader.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "core/errors.hpp"
#include "core/parameters.hpp"
#include "core/text.hpp"
#include "optimizers/spec_checks.hpp"

namespace tandem {

namespace {

const std::vector<std::string> kSectionKeys = {"backend",
                                               "algorithm",
                                               "objective",
                                               "sense",
                                               "design_variables",
                                               "constraints",
                                               "discipline_constraints",
                                               "max_evaluations",
                                               "x_relative_tolerance",
                                               "f_relative_tolerance",
                                               "optimality_tolerance",
                                               "constraint_tolerance",
                                               "finite_difference_step",
                                               "finite_difference",
                                               "limited_memory_history",
                                               "penalty_weight",
                                               "initial_step"};
const std::vector<std::string> kDesignVariableKeys = {"name", "lower", "upper", "initial"};
const std::vector<std::string> kConstraintKeys = {"name", "variable", "lower", "upper"};

// The section is read by this driver, not by assemble_problem: check its keys here.
void check_keys(const ConfigNode& node, const std::vector<std::string>& known) {
  if (!node.json().is_object()) {
    throw InputError(node.pointer(), "expected an object, got " + describe_json_type(node.json()));
  }
  for (const auto& [key, value] : node.json().items()) {
    if (is_note_key(key) || std::find(known.begin(), known.end(), key) != known.end()) continue;
    const std::string suggestion = closest_match(key, known);
    throw InputError(node.pointer_of(key),
                     "unknown key \"" + key + "\"" +
                         (suggestion.empty() ? "" : "; did you mean \"" + suggestion + "\"?"));
  }
}

void require(const std::string& pointer, const std::string& problem) {
  if (!problem.empty()) throw InputError(pointer, problem);
}

std::string design_variable_name(const ConfigNode& element, const Problem& problem) {
  const std::string given = element.string("name");
  if (given.empty() || given.front() != '/') return given;
  const std::string name = parameter_name_at(*problem.model, given, SectionLayout::nested);
  if (name.empty()) {
    throw InputError(element.pointer_of("name"),
                     "no parameter of the model is read from the config value at " + given);
  }
  return name;
}

DesignVariable read_design_variable(const ConfigNode& element, const Problem& problem) {
  check_keys(element, kDesignVariableKeys);
  DesignVariable dv;
  dv.name = design_variable_name(element, problem);
  require(element.pointer_of("name"), check_design_variable_name(*problem.model, dv.name));
  const VariableInfo& info = problem.model->variable(dv.name);
  dv.lower = element.number("lower", info.spec.unit, info.spec.bounds);
  dv.upper = element.number("upper", info.spec.unit, info.spec.bounds);
  if (element.has("initial")) {
    dv.initial = element.number("initial", info.spec.unit, closed(dv.lower, dv.upper));
  } else {
    dv.initial = problem.start[info.start];  // the config's value (or the input's default)
  }
  require(element.pointer(), check_design_variable_bounds(*problem.model, dv));
  return dv;
}

OutputConstraint read_constraint(const ConfigNode& element, const Problem& problem) {
  check_keys(element, kConstraintKeys);
  OutputConstraint oc;
  oc.variable = element.string("variable");
  require(element.pointer_of("variable"), check_constraint_variable(*problem.model, oc.variable));
  oc.name = element.string("name", oc.variable);
  const std::string& unit = problem.model->variable(oc.variable).spec.unit;
  oc.lower = element.number("lower", unit, any_value(), -std::numeric_limits<double>::infinity());
  oc.upper = element.number("upper", unit, any_value(), std::numeric_limits<double>::infinity());
  require(element.pointer(), check_constraint_bounds(oc));
  return oc;
}

}  // namespace

OptimizationConfig read_optimization_config(const ConfigNode& section, const Problem& problem) {
  check_keys(section, kSectionKeys);
  OptimizationConfig config;
  config.backend = section.choice("backend", optimizer_names(), "nlopt");
  OptimizationSpec& spec = config.spec;
  BackendOptions& options = spec.options;
  const BackendOptions defaults;
  options.algorithm =
      section.choice("algorithm", {"cobyla", "bobyqa", "nelder_mead"}, defaults.algorithm);

  spec.objective = section.string("objective");
  require(section.pointer_of("objective"), check_objective_name(*problem.model, spec.objective));
  spec.sense = section.choice("sense", {"minimize", "maximize"}, "minimize") == "maximize"
                   ? Sense::maximize
                   : Sense::minimize;

  const auto elements = section.array("design_variables", 1);
  for (std::size_t i = 0; i < elements.size(); ++i) {
    spec.design_variables.push_back(read_design_variable(elements[i], problem));
    require(elements[i].pointer_of("name"), check_design_variable_unique(spec.design_variables, i));
  }
  if (section.has("constraints")) {
    for (const auto& element : section.array("constraints")) {
      spec.constraints.push_back(read_constraint(element, problem));
    }
  }
  spec.discipline_constraints = section.boolean("discipline_constraints", true);

  options.max_evaluations = static_cast<std::size_t>(
      section.integer("max_evaluations", 1, 10000000, static_cast<long>(defaults.max_evaluations)));
  options.x_relative_tolerance =
      section.number("x_relative_tolerance", "-", non_negative(), defaults.x_relative_tolerance);
  options.f_relative_tolerance =
      section.number("f_relative_tolerance", "-", non_negative(), defaults.f_relative_tolerance);
  options.optimality_tolerance =
      section.number("optimality_tolerance", "-", positive(), defaults.optimality_tolerance);
  options.constraint_tolerance =
      section.number("constraint_tolerance", "-", positive(), defaults.constraint_tolerance);
  options.finite_difference_step = section.number(
      "finite_difference_step", "-", kFiniteDifferenceStepRange, defaults.finite_difference_step);
  options.finite_difference =
      section.choice("finite_difference", {"forward", "central"},
                     std::string(to_string(defaults.finite_difference))) == "forward"
          ? FiniteDifference::forward
          : FiniteDifference::central;
  options.limited_memory_history = static_cast<std::size_t>(section.integer(
      "limited_memory_history", 1, 1000, static_cast<long>(defaults.limited_memory_history)));
  options.initial_step = section.number(
      "initial_step", "-", {.lower = 0.0, .upper = 1.0, .lower_open = true}, defaults.initial_step);
  options.penalty_weight =
      section.number("penalty_weight", "-", positive(), defaults.penalty_weight);
  require(section.pointer(), check_backend_options(options));
  return config;
}

}  // namespace tandem
