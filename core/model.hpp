#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/component.hpp"
#include "core/constraint.hpp"

namespace tandem {

// A variable of an assembled model: where it lives in the value vector and who produces it.
struct VariableInfo {
  VariableSpec spec = {};
  std::size_t start = 0;
  // Index of the producing component; absent for a parameter (an input nobody produces).
  std::optional<std::size_t> producer = std::nullopt;
  // The first component that reads it (its spec gives a parameter's config key and bounds).
  std::optional<std::size_t> first_consumer = std::nullopt;
};

class Model;

// What each iterated component of a model last read and wrote, kept by a solver between the
// passes of one run (so per thread, never in a component): Model::run skips a component whose
// inputs are bit for bit those of its last call and writes back the outputs it made then (the
// solver may have relaxed them since). A component is a pure function, so the values are those
// a call would give.
class PassMemo {
 public:
  explicit PassMemo(const Model& model);

  // How many component evaluations the memo has spared so far.
  [[nodiscard]] std::size_t skipped() const { return skipped_; }

 private:
  friend class Model;
  struct Entry {
    bool valid = false;
    std::vector<double> inputs;  // the values of Model::memo_slots_ at the last call
    std::vector<double> outputs;
  };
  std::vector<Entry> entries_;
  std::size_t skipped_ = 0;
};

// Components assembled in execution order. Every name is resolved to an index once, here; an
// evaluation does no string look-ups. An output produced twice, or one name declared with two
// sizes or two units, is rejected. The model holds no values: callers own value vectors (one per
// thread).
class Model {
 public:
  // The first `loop_size` components are iterated to the fixed point; the rest are
  // post-convergence analyses that run once on the converged design (default: all iterate).
  explicit Model(std::vector<std::unique_ptr<Component>> components,
                 std::optional<std::size_t> loop_size = std::nullopt);

  [[nodiscard]] std::span<const std::unique_ptr<Component>> components() const {
    return components_;
  }
  [[nodiscard]] std::span<const VariableInfo> variables() const { return variables_; }
  [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const;
  [[nodiscard]] const VariableInfo& variable(std::string_view name) const;  // throws if absent
  [[nodiscard]] std::size_t value_count() const { return value_count_; }
  // A value vector of the right size, every entry NaN (unset).
  [[nodiscard]] std::vector<double> make_values() const;

  // Inputs that no component produces: the config must give them.
  [[nodiscard]] std::span<const std::size_t> parameters() const { return parameters_; }
  // Outputs read by a component that runs before (or is) their producer: the fixed-point unknowns.
  [[nodiscard]] std::span<const std::size_t> coupling() const { return coupling_; }

  // Runs every iterated component once, in order (one Gauss-Seidel pass).
  void run(std::span<double> values) const;
  // The same pass, sparing the components whose inputs have not changed since `memo` saw them.
  void run(std::span<double> values, PassMemo& memo) const;
  // Runs the post-convergence analyses once.
  void run_post(std::span<double> values) const;
  [[nodiscard]] std::size_t loop_size() const { return loop_size_; }
  void run_component(std::size_t index, std::span<double> values) const;

  [[nodiscard]] std::vector<ConstraintResult> evaluate_constraints(
      std::span<const double> values) const;

 private:
  friend class PassMemo;
  struct ResolvedLimit {
    double constant;
    std::optional<std::size_t> variable;
  };
  struct ResolvedConstraint {
    const ConstraintSpec* spec;
    std::size_t variable;
    ResolvedLimit lower;
    ResolvedLimit upper;
  };

  // Every scalar an iterated component reads and writes, in order: what a PassMemo keeps.
  struct MemoSlots {
    std::vector<std::size_t> inputs;
    std::vector<const Bounds*> input_bounds;  // each input scalar's range, from the reader's spec
    std::vector<std::size_t> outputs;
  };

  std::size_t declare(const VariableSpec& spec, const std::string& component);
  // Sizes an input of size kSizeOfProducer; refuses a unit that differs from its producer's (or
  // another reader's) and a config key that restates a quantity another component owns.
  void resolve_input(std::size_t component, std::size_t input);
  ResolvedLimit resolve(const Limit& limit, bool is_lower) const;

  std::vector<std::unique_ptr<Component>> components_;
  std::vector<VariableInfo> variables_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<Binding> bindings_;
  std::vector<MemoSlots> memo_slots_;  // one per iterated component, made at assembly
  std::vector<std::size_t> parameters_;
  std::vector<std::size_t> coupling_;
  std::vector<ResolvedConstraint> constraints_;
  std::size_t value_count_ = 0;
  std::size_t loop_size_ = 0;
};

}  // namespace tandem
