#include "optimizers/config_reader.hpp"

#include <algorithm>
#include <limits>
#include <variant>
#include <vector>

#include "core/errors.hpp"
#include "core/parameters.hpp"
#include "optimizers/noise_tolerances.hpp"
#include "optimizers/spec_checks.hpp"

namespace tandem {

namespace {

// The section's keys: the structure and choices read below, and every kBackendOptions key
// (finite_difference beside finite_difference_step).
std::vector<std::string> section_keys() {
  std::vector<std::string> keys = {"backend",
                                   "algorithm",
                                   "objective",
                                   "sense",
                                   "design_variables",
                                   "constraints",
                                   "discipline_constraints",
                                   "starts",
                                   "start_seed",
                                   kCheckedAtOptimumKey};
  for (const auto& option : kBackendOptions) {
    keys.emplace_back(option.name);
    if (option.name == "finite_difference_step") keys.emplace_back("finite_difference");
  }
  return keys;
}

const std::vector<std::string> kDesignVariableKeys = {"name", "lower", "upper", "initial"};
const std::vector<std::string> kConstraintKeys = {"name", "variable", "lower", "upper"};

// The section is read by this driver, not by assemble_problem: check its keys here.
void check_keys(const ConfigNode& node, const std::vector<std::string>& known) {
  if (!node.json().is_object()) {
    throw InputError(node.pointer(), "expected an object, got " + describe_json_type(node.json()));
  }
  for (const auto& [key, value] : node.json().items()) {
    if (is_note_key(key) || std::find(known.begin(), known.end(), key) != known.end()) continue;
    throw InputError(node.pointer_of(key),
                     "unknown key \"" + key + "\"" + did_you_mean(key, known));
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

// The tolerances a section leaves out follow from the model's noise, the fixed-point tolerance
// (noise_tolerances.hpp): no stopping test below what a converged design resolves, no
// finite-difference step that turns convergence noise into slope.
void derive_from_noise(const ConfigNode& section, const Problem& problem, BackendOptions& options) {
  const double eps =
      std::max(problem.options.relative_tolerance, problem.options.absolute_tolerance);
  if (!(eps > 0.0)) return;
  const NoiseTolerances derived = noise_tolerances(eps, options.finite_difference);
  options.model_noise = eps;
  const auto derive = [&](const char* key, double BackendOptions::*member, double value) {
    if (section.has(key)) return;
    options.*member = value;
    options.derived_from_noise.emplace_back(key);
  };
  derive("x_relative_tolerance", &BackendOptions::x_relative_tolerance,
         derived.x_relative_tolerance);
  derive("f_relative_tolerance", &BackendOptions::f_relative_tolerance,
         derived.f_relative_tolerance);
  derive("optimality_tolerance", &BackendOptions::optimality_tolerance,
         derived.optimality_tolerance);
  derive("finite_difference_step", &BackendOptions::finite_difference_step,
         derived.finite_difference_step);
  // The derivative's error at the step in use: eps / h of noise plus h^p of truncation, with the
  // slope's scale as the unit (the textbook estimate, noise_tolerances.hpp).
  const double h = options.finite_difference_step;
  options.gradient_error_estimate =
      options.finite_difference == FiniteDifference::central ? eps / h + h * h : eps / h + h;
}

}  // namespace

OptimizationConfig read_optimization_config(const ConfigNode& section, const Problem& problem) {
  check_keys(section, section_keys());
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
  config.multi_start.starts = static_cast<std::size_t>(section.integer("starts", 1, kMaxStarts, 1));
  config.multi_start.seed = static_cast<std::uint64_t>(
      section.integer("start_seed", 0, std::numeric_limits<int>::max(), 1));

  for (const BackendOption& option : kBackendOptions) {
    std::visit(
        [&](auto member) {
          read_option(section, option.name, "-", option.bounds, options.*member);
        },
        option.member);
  }
  options.finite_difference =
      section.choice("finite_difference", {"forward", "central"},
                     std::string(to_string(defaults.finite_difference))) == "forward"
          ? FiniteDifference::forward
          : FiniteDifference::central;
  derive_from_noise(section, problem, options);
  require(section.pointer(), check_backend_options(options));
  return config;
}

}  // namespace tandem
