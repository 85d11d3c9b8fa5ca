#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/constraint.hpp"
#include "core/variable.hpp"

namespace tandem {

// Where a component's variables live in a flat value vector: the start index of each input and
// each output, in declaration order. The Model computes one binding per component at assembly.
struct Binding {
  std::vector<std::size_t> input_start;
  std::vector<std::size_t> output_start;
};

// Read-only view of a component's inputs inside a value vector.
class Inputs {
 public:
  Inputs(std::span<const double> values, const Binding& binding,
         std::span<const VariableSpec> specs)
      : values_(values), binding_(binding), specs_(specs) {}
  [[nodiscard]] double operator[](InputId id) const {
    return values_[binding_.input_start[id.index]];
  }
  [[nodiscard]] std::span<const double> vector(InputId id) const {
    return values_.subspan(binding_.input_start[id.index], specs_[id.index].size);
  }

 private:
  std::span<const double> values_;
  const Binding& binding_;
  std::span<const VariableSpec> specs_;
};

// Writable view of a component's outputs inside a value vector.
class Outputs {
 public:
  Outputs(std::span<double> values, const Binding& binding, std::span<const VariableSpec> specs)
      : values_(values), binding_(binding), specs_(specs) {}
  [[nodiscard]] double& operator[](OutputId id) { return values_[binding_.output_start[id.index]]; }
  [[nodiscard]] std::span<double> vector(OutputId id) {
    return values_.subspan(binding_.output_start[id.index], specs_[id.index].size);
  }

 private:
  std::span<double> values_;
  const Binding& binding_;
  std::span<const VariableSpec> specs_;
};

// What a discipline says of itself, once, beside its component (its `kDiscipline`): the
// component's name and description and its registry entry's come from here.
struct DisciplineDeclaration {
  // Also its config section.
  const char* name;
  const char* description;
  // Names its parameters: parameter("x_m") declares "gear.x_m" for the prefix "gear.".
  const char* variable_prefix;
  // Where the Model runs it (paper section VII): disciplines run in increasing run_position.
  int run_position;
  // Runs once on the converged design instead of in every pass (derivatives, dynamics, control).
  bool post_convergence = false;
};

// A discipline of the model: declares its named inputs, outputs and constraints once (in its
// constructor), and computes outputs from inputs as a pure function, so components can run on
// many threads at once. Structure that does not change within a study (how many rotors, which
// mass items) is fixed when the component is constructed.
class Component {
 public:
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& description() const { return description_; }
  // The config section its config keys are relative to ("wing_placement").
  [[nodiscard]] const std::string& config_section() const { return config_section_; }
  [[nodiscard]] std::span<const VariableSpec> inputs() const { return inputs_; }
  [[nodiscard]] std::span<const VariableSpec> outputs() const { return outputs_; }
  [[nodiscard]] std::span<const ConstraintSpec> constraints() const { return constraints_; }

  // Checks every input for finiteness and range, runs the physics, checks every output for
  // finiteness. Throws AnalysisError naming the variable when a check fails.
  void compute(std::span<double> values, const Binding& binding) const;

 protected:
  // `variable_prefix` names the component's parameters: parameter("x_m") declares "gear.x_m"
  // for the prefix "gear.".
  Component(std::string name, std::string description, std::string config_section,
            std::string variable_prefix = {});
  // A discipline's component: its name is also its config section.
  explicit Component(const DisciplineDeclaration& declaration)
      : Component(declaration.name, declaration.description, declaration.name,
                  declaration.variable_prefix) {}
  InputId add_input(VariableSpec spec);
  // A parameter: an input the component's config section gives at `key` (a JSON pointer relative
  // to the section), named variable_prefix + key in the model. Without a fallback the key is
  // required.
  InputId parameter(const std::string& key, std::string unit, std::string description,
                    Bounds bounds, std::optional<double> fallback = std::nullopt,
                    std::size_t size = 1);
  // The same for a parameter whose model name is not variable_prefix + key (spec.name and
  // spec.config_key both given).
  InputId parameter(VariableSpec spec);
  // An input whose quantity another component owns (a fuselage dimension): with `given` (a
  // one-discipline eval that reproduces a published case), the value comes from spec.config_key,
  // and assembly refuses that key when the owner is in the model; otherwise it is read by name.
  InputId owned_input(VariableSpec spec, bool given);
  // An input another discipline produces (no config key).
  // `fallback`: the value when no component produces it and the section's "coupled" object does
  // not give it.
  InputId coupled(std::string name, std::string unit, std::string description, Bounds bounds = {},
                  std::optional<double> fallback = std::nullopt);
  OutputId add_output(VariableSpec spec);
  // An output by its name, unit and description; `key` shows it in the run summary.
  OutputId output(std::string name, std::string unit, std::string description, bool key = false,
                  std::size_t size = 1);
  // The same for an output named variable_prefix + quantity, as parameter() names its
  // parameters: prefixed_output("track_width_m", ...) declares "gear.track_width_m".
  OutputId prefixed_output(const std::string& quantity, std::string unit, std::string description,
                           bool key = false) {
    return output(variable_prefix_ + quantity, std::move(unit), std::move(description), key);
  }
  void add_constraint(ConstraintSpec spec);
  // For the physics: an AnalysisError carrying this component's name.
  [[noreturn]] void fail(const std::string& message) const;

 private:
  virtual void do_compute(const Inputs& in, Outputs& out) const = 0;
  // The Model gives an input of size kSizeOfProducer its producer's size at assembly.
  friend class Model;
  void resolve_input_size(std::size_t input, std::size_t size) { inputs_[input].size = size; }
  // compute() without its input checks, for the Model's memoised pass, which has checked every
  // input that changed since this component's last successful call (the others passed then).
  void compute_with_checked_inputs(std::span<double> values, const Binding& binding) const;

  std::string name_;
  std::string description_;
  std::string config_section_;
  std::string variable_prefix_;
  std::vector<VariableSpec> inputs_;
  std::vector<VariableSpec> outputs_;
  std::vector<ConstraintSpec> constraints_;
};

}  // namespace tandem
