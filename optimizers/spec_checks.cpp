#include "optimizers/spec_checks.hpp"

#include <cmath>
#include <variant>
#include <vector>

#include "core/config.hpp"
#include "core/text.hpp"
#include "optimizers/config_reader.hpp"

namespace tandem {

namespace {

enum class Role { parameter, output, any };

std::vector<std::string> names_of(const Model& model, Role role) {
  std::vector<std::string> names;
  for (const auto& info : model.variables()) {
    const bool produced = info.producer.has_value();
    if (role == Role::any || (role == Role::output) == produced) names.push_back(info.spec.name);
  }
  return names;
}

std::string unknown(const Model& model, const std::string& what, const std::string& name,
                    Role role) {
  const auto candidates = names_of(model, role);
  return what + " \"" + name + "\" is not a variable of the model" + did_you_mean(name, candidates);
}

std::string not_scalar(const std::string& what, const VariableInfo& info) {
  return what + " " + info.spec.name + " has " + std::to_string(info.spec.size) +
         " elements; only a scalar can be used";
}

std::string describe_value(const VariableInfo& info, double value) {
  return format_number(value) + (info.spec.unit == "-" ? "" : " " + info.spec.unit);
}

}  // namespace

std::string check_design_variable_name(const Model& model, const std::string& name) {
  const auto v = model.find(name);
  if (!v) return unknown(model, "design variable", name, Role::parameter);
  const VariableInfo& info = model.variables()[*v];
  if (info.producer) {
    return "design variable " + name + " is an output of " +
           model.components()[*info.producer]->name() +
           ", not an input; a design variable must be a parameter of the model (a config input)";
  }
  if (info.spec.size != 1) return not_scalar("design variable", info);
  return {};
}

std::string check_design_variable_unique(const std::vector<DesignVariable>& variables,
                                         std::size_t index) {
  for (std::size_t i = 0; i < index; ++i) {
    if (variables[i].name == variables[index].name) {
      return "design variable " + variables[index].name + " is given twice (elements " +
             std::to_string(i) + " and " + std::to_string(index) + ")";
    }
  }
  return {};
}

std::string check_design_variable_bounds(const Model& model, const DesignVariable& variable) {
  const VariableInfo& info = model.variable(variable.name);
  if (!std::isfinite(variable.lower) || !std::isfinite(variable.upper) ||
      !(variable.lower < variable.upper)) {
    return "design variable " + variable.name + " needs finite bounds with lower < upper, got [" +
           format_number(variable.lower) + ", " + format_number(variable.upper) + "]";
  }
  for (const double end : {variable.lower, variable.upper}) {
    if (!info.spec.bounds.contains(end)) {
      return "design variable " + variable.name + ": the bound " + describe_value(info, end) +
             " is outside its allowed range " + info.spec.bounds.describe();
    }
  }
  if (!(variable.initial >= variable.lower && variable.initial <= variable.upper)) {
    return "design variable " + variable.name + ": the initial value " +
           describe_value(info, variable.initial) + " is outside its bounds [" +
           format_number(variable.lower) + ", " + format_number(variable.upper) + "]";
  }
  return {};
}

std::string check_objective_name(const Model& model, const std::string& name) {
  const auto v = model.find(name);
  if (!v) return unknown(model, "objective", name, Role::output);
  const VariableInfo& info = model.variables()[*v];
  if (!info.producer) {
    return "objective " + name +
           " is a parameter (an input nobody produces); the objective must be an output";
  }
  if (info.spec.size != 1) return not_scalar("objective", info);
  return {};
}

std::string check_constraint_variable(const Model& model, const std::string& name) {
  const auto v = model.find(name);
  if (!v) return unknown(model, "constraint variable", name, Role::any);
  const VariableInfo& info = model.variables()[*v];
  if (info.spec.size != 1) return not_scalar("constraint variable", info);
  return {};
}

std::string check_constraint_bounds(const OutputConstraint& constraint) {
  if (std::isnan(constraint.lower) || std::isnan(constraint.upper)) {
    return "constraint " + constraint.name + " has a NaN bound";
  }
  if (!std::isfinite(constraint.lower) && !std::isfinite(constraint.upper)) {
    return "constraint " + constraint.name + " on " + constraint.variable +
           " needs a finite lower or upper bound";
  }
  if (!(constraint.lower <= constraint.upper)) {
    return "constraint " + constraint.name + ": lower " + format_number(constraint.lower) +
           " is above upper " + format_number(constraint.upper);
  }
  return {};
}

std::string check_backend_options(const BackendOptions& options) {
  // The ranges the config reader checks (kBackendOptions), for options set in code as well.
  for (const BackendOption& option : kBackendOptions) {
    const double value = std::visit(
        [&](auto member) { return static_cast<double>(options.*member); }, option.member);
    if (!option.bounds.contains(value)) {
      return std::string(option.name) + " = " + format_number(value) + " is outside " +
             option.bounds.describe();
    }
  }
  return {};
}

}  // namespace tandem
