#include "core/model.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>

#include "core/errors.hpp"

namespace tandem {

namespace {

// Every scalar slot of the variables starting at `starts` with the sizes of `specs`.
std::vector<std::size_t> scalar_slots(std::span<const std::size_t> starts,
                                      std::span<const VariableSpec> specs) {
  std::vector<std::size_t> slots;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    for (std::size_t k = 0; k < specs[i].size; ++k) slots.push_back(starts[i] + k);
  }
  return slots;
}

}  // namespace

Model::Model(std::vector<std::unique_ptr<Component>> components,
             std::optional<std::size_t> loop_size)
    : components_(std::move(components)),
      loop_size_(std::min(loop_size.value_or(components_.size()), components_.size())) {
  // Outputs first, so that a component may read what a later one produces (feedback).
  for (std::size_t c = 0; c < components_.size(); ++c) {
    for (const auto& spec : components_[c]->outputs()) {
      const std::size_t v = declare(spec, components_[c]->name());
      if (variables_[v].producer) {
        throw InputError("", "output " + spec.name + " is produced by both " +
                                 components_[*variables_[v].producer]->name() + " and " +
                                 components_[c]->name());
      }
      variables_[v].producer = c;
      variables_[v].spec = spec;
    }
  }
  bindings_.resize(components_.size());
  for (std::size_t c = 0; c < components_.size(); ++c) {
    Binding& binding = bindings_[c];
    for (std::size_t i = 0; i < components_[c]->inputs().size(); ++i) {
      resolve_input(c, i);
      const VariableSpec& spec = components_[c]->inputs()[i];
      const std::size_t v = declare(spec, components_[c]->name());
      VariableInfo& info = variables_[v];
      if (!info.first_consumer) {
        info.first_consumer = c;
        if (!info.producer) info.spec = spec;
      }
      if (info.producer && c < loop_size_ && *info.producer >= loop_size_) {
        throw InputError("", components_[c]->name() + " reads " + spec.name + ", which only the " +
                                 "post-convergence analysis " +
                                 components_[*info.producer]->name() + " produces");
      }
      if (info.producer && *info.producer >= c && c < loop_size_ &&
          std::find(coupling_.begin(), coupling_.end(), v) == coupling_.end()) {
        coupling_.push_back(v);
      }
      binding.input_start.push_back(v);  // variable index for now; start below
    }
    for (const auto& spec : components_[c]->outputs())
      binding.output_start.push_back(*find(spec.name));
  }
  for (std::size_t v = 0; v < variables_.size(); ++v) {
    variables_[v].start = value_count_;
    value_count_ += variables_[v].spec.size;
    if (!variables_[v].producer) parameters_.push_back(v);
  }
  for (auto& binding : bindings_) {
    for (auto& s : binding.input_start) s = variables_[s].start;
    for (auto& s : binding.output_start) s = variables_[s].start;
  }
  for (std::size_t c = 0; c < loop_size_; ++c) {
    MemoSlots slots;
    slots.inputs = scalar_slots(bindings_[c].input_start, components_[c]->inputs());
    slots.outputs = scalar_slots(bindings_[c].output_start, components_[c]->outputs());
    for (const VariableSpec& spec : components_[c]->inputs()) {
      slots.input_bounds.insert(slots.input_bounds.end(), spec.size, &spec.bounds);
    }
    memo_slots_.push_back(std::move(slots));
  }
  for (const auto& component : components_) {
    for (const auto& spec : component->constraints()) {
      const auto v = find(spec.variable);
      if (!v) {
        throw InputError("", "constraint " + spec.name + " of " + component->name() +
                                 " names an unknown variable " + spec.variable);
      }
      constraints_.push_back({&spec, *v, resolve(spec.lower, true), resolve(spec.upper, false)});
    }
  }
}

void Model::resolve_input(std::size_t c, std::size_t i) {
  Component& component = *components_[c];
  const VariableSpec& spec = component.inputs()[i];
  const auto found = find(spec.name);
  const VariableInfo* producer =
      found && variables_[*found].producer ? &variables_[*found] : nullptr;
  if (spec.size == kSizeOfProducer) {
    if (producer == nullptr) {
      throw InputError("", component.name() + " reads " + spec.name +
                               ", whose size comes from its producer, but no discipline of the "
                               "model produces it");
    }
    component.resolve_input_size(i, producer->spec.size);
  }
  if (producer != nullptr && producer->spec.unit != spec.unit) {
    throw InputError("", component.name() + " reads " + spec.name + " in [" + spec.unit +
                             "], but " + components_[*producer->producer]->name() +
                             " produces it in [" + producer->spec.unit + "]");
  }
  if (found && !producer && variables_[*found].first_consumer &&
      variables_[*found].spec.unit != spec.unit) {
    throw InputError("", component.name() + " reads " + spec.name + " in [" + spec.unit +
                             "], but " + components_[*variables_[*found].first_consumer]->name() +
                             " reads it in [" + variables_[*found].spec.unit + "]");
  }
  if (!spec.owner.empty() && !spec.config_key.empty()) {
    // The owner produces the quantity, or (a part described by its own config section) is the
    // component that reads it first from its own key.
    const auto owner = find(spec.owner);
    std::optional<std::size_t> by;
    if (owner && variables_[*owner].producer) {
      by = variables_[*owner].producer;
    } else if (owner && variables_[*owner].first_consumer &&
               *variables_[*owner].first_consumer != c &&
               !variables_[*owner].spec.config_key.empty()) {
      by = variables_[*owner].first_consumer;
    }
    if (by) {
      throw InputError("/" + component.config_section() + "/" + spec.config_key,
                       "restates " + spec.owner + ", which " + components_[*by]->name() +
                           " owns in this model: remove the key, and " + component.name() +
                           " reads the owner's value");
    }
  }
}

std::size_t Model::declare(const VariableSpec& spec, const std::string& component) {
  if (const auto found = find(spec.name)) {
    if (variables_[*found].spec.size != spec.size) {
      throw InputError("", component + " declares " + spec.name + " with size " +
                               std::to_string(spec.size) + ", elsewhere it has size " +
                               std::to_string(variables_[*found].spec.size));
    }
    return *found;
  }
  variables_.push_back({.spec = spec});
  index_.emplace(spec.name, variables_.size() - 1);
  return variables_.size() - 1;
}

Model::ResolvedLimit Model::resolve(const Limit& limit, bool is_lower) const {
  const double none =
      is_lower ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  if (!limit.variable.empty()) {
    const auto v = find(limit.variable);
    if (!v) throw InputError("", "constraint limit names an unknown variable " + limit.variable);
    return {none, v};
  }
  return {limit.is_set() ? limit.value : none, std::nullopt};
}

std::optional<std::size_t> Model::find(std::string_view name) const {
  const auto it = index_.find(std::string(name));
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

const VariableInfo& Model::variable(std::string_view name) const {
  const auto v = find(name);
  if (!v) throw InputError("", "the model has no variable " + std::string(name));
  return variables_[*v];
}

std::vector<double> Model::make_values() const {
  return std::vector<double>(value_count_, std::numeric_limits<double>::quiet_NaN());
}

void Model::run(std::span<double> values) const {
  for (std::size_t c = 0; c < loop_size_; ++c) components_[c]->compute(values, bindings_[c]);
}

namespace {

// What a memoised pass finds in a component's inputs against their values at its last call.
struct InputChange {
  bool unchanged = true;       // bit for bit (-0 is not 0 to a component: atan2, copysign)
  bool changed_within = true;  // every changed scalar is within its range
};

// Copies the slots' values into `saved`; checks the range of the changed ones only.
InputChange save_inputs(std::span<const double> values, std::span<const std::size_t> slots,
                        std::span<const Bounds* const> bounds, std::span<double> saved) {
  InputChange change;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const double value = values[slots[i]];
    if (std::bit_cast<std::uint64_t>(value) != std::bit_cast<std::uint64_t>(saved[i])) {
      change.unchanged = false;
      change.changed_within = change.changed_within && bounds[i]->contains(value);
    }
    saved[i] = value;
  }
  return change;
}

}  // namespace

PassMemo::PassMemo(const Model& model) : entries_(model.loop_size()) {
  for (std::size_t c = 0; c < entries_.size(); ++c) {
    entries_[c].inputs.resize(model.memo_slots_[c].inputs.size());
    entries_[c].outputs.resize(model.memo_slots_[c].outputs.size());
  }
}

void Model::run(std::span<double> values, PassMemo& memo) const {
  for (std::size_t c = 0; c < loop_size_; ++c) {
    PassMemo::Entry& entry = memo.entries_[c];
    const MemoSlots& slots = memo_slots_[c];
    const InputChange change = save_inputs(values, slots.inputs, slots.input_bounds, entry.inputs);
    if (entry.valid && change.unchanged) {
      for (std::size_t i = 0; i < slots.outputs.size(); ++i) {
        values[slots.outputs[i]] = entry.outputs[i];
      }
      ++memo.skipped_;
      continue;
    }
    // After a successful call every input scalar has passed its check; a bit-identical one
    // passes again. Otherwise, or when a changed one is out of range, the full checks run (and
    // throw their message).
    const bool checked = entry.valid && change.changed_within;
    entry.valid = false;
    if (checked) {
      components_[c]->compute_with_checked_inputs(values, bindings_[c]);
    } else {
      components_[c]->compute(values, bindings_[c]);
    }
    for (std::size_t i = 0; i < slots.outputs.size(); ++i) {
      entry.outputs[i] = values[slots.outputs[i]];
    }
    entry.valid = true;
  }
}

void Model::run_post(std::span<double> values) const {
  for (std::size_t c = loop_size_; c < components_.size(); ++c) {
    components_[c]->compute(values, bindings_[c]);
  }
}

void Model::run_component(std::size_t index, std::span<double> values) const {
  components_[index]->compute(values, bindings_[index]);
}

std::vector<ConstraintResult> Model::evaluate_constraints(std::span<const double> values) const {
  std::vector<ConstraintResult> results;
  results.reserve(constraints_.size());
  const auto value_of = [&](const ResolvedLimit& l) {
    return l.variable ? values[variables_[*l.variable].start] : l.constant;
  };
  for (const auto& c : constraints_) {
    const VariableInfo& info = variables_[c.variable];
    results.push_back(evaluate_constraint(*c.spec, info.spec.unit, values[info.start],
                                          value_of(c.lower), value_of(c.upper)));
  }
  return results;
}

}  // namespace tandem
