#include "core/component.hpp"

#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem {

Component::Component(std::string name, std::string description, std::string config_section,
                     std::string variable_prefix)
    : name_(std::move(name)),
      description_(std::move(description)),
      config_section_(std::move(config_section)),
      variable_prefix_(std::move(variable_prefix)) {}

InputId Component::add_input(VariableSpec spec) {
  inputs_.push_back(std::move(spec));
  return {inputs_.size() - 1};
}

InputId Component::parameter(const std::string& key, std::string unit, std::string description,
                             Bounds bounds, std::optional<double> fallback, std::size_t size) {
  if (variable_prefix_.empty()) {
    throw std::logic_error(name_ + ": parameter(\"" + key + "\") needs a variable prefix");
  }
  return add_input({.name = variable_prefix_ + key,
                    .unit = std::move(unit),
                    .description = std::move(description),
                    .size = size,
                    .bounds = bounds,
                    .config_key = key,
                    .default_value = fallback});
}

InputId Component::parameter(VariableSpec spec) {
  if (spec.name.empty() || spec.config_key.empty()) {
    throw std::logic_error(name_ + ": a named parameter needs its name and its config key");
  }
  return add_input(std::move(spec));
}

InputId Component::owned_input(VariableSpec spec, bool given) {
  if (spec.owner.empty()) spec.owner = spec.name;
  if (!given) spec.config_key.clear();
  return add_input(std::move(spec));
}

InputId Component::coupled(std::string name, std::string unit, std::string description,
                           Bounds bounds, std::optional<double> fallback) {
  return add_input({.name = std::move(name),
                    .unit = std::move(unit),
                    .description = std::move(description),
                    .bounds = bounds,
                    .default_value = fallback});
}

OutputId Component::add_output(VariableSpec spec) {
  outputs_.push_back(std::move(spec));
  return {outputs_.size() - 1};
}

OutputId Component::output(std::string name, std::string unit, std::string description, bool key,
                           std::size_t size) {
  return add_output({.name = std::move(name),
                     .unit = std::move(unit),
                     .description = std::move(description),
                     .size = size,
                     .key = key});
}

void Component::add_constraint(ConstraintSpec spec) { constraints_.push_back(std::move(spec)); }

void Component::fail(const std::string& message) const { throw AnalysisError(name_, message); }

namespace {

[[noreturn]] void throw_out_of_range(const Component& component, const VariableSpec& spec,
                                     std::size_t element, double value) {
  const std::string index = spec.size > 1 ? "[" + std::to_string(element) + "]" : "";
  throw AnalysisError(component.name(), "input " + spec.name + index + " = " +
                                            format_number(value) + " " + spec.unit +
                                            " is outside " + spec.bounds.describe());
}

}  // namespace

void Component::compute(std::span<double> values, const Binding& binding) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    const VariableSpec& spec = inputs_[i];
    const double* read = values.data() + binding.input_start[i];
    for (std::size_t k = 0; k < spec.size; ++k) {
      if (!spec.bounds.contains(read[k])) throw_out_of_range(*this, spec, k, read[k]);
    }
  }
  compute_with_checked_inputs(values, binding);
}

void Component::compute_with_checked_inputs(std::span<double> values,
                                            const Binding& binding) const {
  const Inputs in(values, binding, inputs_);
  Outputs out(values, binding, outputs_);
  do_compute(in, out);
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    const auto produced = values.subspan(binding.output_start[i], outputs_[i].size);
    for (std::size_t k = 0; k < produced.size(); ++k) {
      if (std::isfinite(produced[k])) continue;
      throw AnalysisError(name_, "output " + outputs_[i].name + " is not finite (" +
                                     format_number(produced[k]) + ")");
    }
  }
}

}  // namespace tandem
