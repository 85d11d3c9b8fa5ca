#include "core/problem.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem {

namespace {

// Every option of kSolverOptions, by its type: a whole number, a number or a boolean.
FixedPointOptions read_options(const ConfigNode& solver) {
  FixedPointOptions options;
  for (const SolverOption& option : kSolverOptions) {
    std::visit(
        [&](auto member) {
          read_option(solver, option.name, option.unit, option.bounds, options.*member);
        },
        option.member);
  }
  if (const std::string problem = options.validate(); !problem.empty()) {
    throw InputError(solver.pointer(), problem);
  }
  return options;
}

// The range a starting value must lie in: the variable's own, narrowed by the range of every
// component that reads it (a mass produced without bounds is still read as positive).
Bounds starting_bounds(const Model& model, const VariableInfo& info) {
  Bounds bounds = info.spec.bounds;
  for (const auto& component : model.components()) {
    for (const auto& input : component->inputs()) {
      if (input.name != info.spec.name) continue;
      const Bounds& b = input.bounds;
      if (b.lower > bounds.lower || (b.lower == bounds.lower && b.lower_open)) {
        bounds.lower = b.lower;
        bounds.lower_open = b.lower_open;
      }
      if (b.upper < bounds.upper || (b.upper == bounds.upper && b.upper_open)) {
        bounds.upper = b.upper;
        bounds.upper_open = b.upper_open;
      }
    }
  }
  return bounds;
}

void set_starting_values(const Model& model, const ConfigNode* initial,
                         const nlohmann::json* warm_start, std::vector<double>& values) {
  for (const std::size_t v : model.coupling()) {
    const VariableInfo& info = model.variables()[v];
    const Bounds bounds = starting_bounds(model, info);
    if (info.spec.default_value) {
      for (std::size_t k = 0; k < info.spec.size; ++k)
        values[info.start + k] = *info.spec.default_value;
    }
    // A starting value is checked like any input: a finite number within the variable's bounds
    // (a negative mass would otherwise fail in whichever discipline reads it first).
    if (initial != nullptr && initial->has(info.spec.name)) {
      if (info.spec.size == 1) {
        values[info.start] = initial->number(info.spec.name, info.spec.unit, bounds);
      } else {
        const auto given = initial->numbers(info.spec.name, info.spec.unit, bounds, info.spec.size);
        std::copy(given.begin(), given.end(), values.begin() + static_cast<long>(info.start));
      }
    }
    if (warm_start != nullptr && warm_start->contains(info.spec.name)) {
      const auto& given = (*warm_start)[info.spec.name];
      const std::string pointer = "--warm-start: /outputs/" + pointer_token(info.spec.name);
      if (info.spec.size > 1 && (!given.is_array() || given.size() != info.spec.size)) {
        throw InputError(pointer, "expected " + std::to_string(info.spec.size) + " numbers for " +
                                      info.spec.name + ", got " + describe_json_type(given));
      }
      for (std::size_t k = 0; k < info.spec.size; ++k) {
        const auto& element = info.spec.size == 1 ? given : given.at(k);
        const std::string where = info.spec.size == 1 ? pointer : pointer + "/" + std::to_string(k);
        const bool number = element.is_number();
        const double value = number ? element.get<double>() : 0.0;
        if (!number || !std::isfinite(value) || !bounds.contains(value)) {
          throw InputError(where,
                           "the starting value of " + info.spec.name + " must be a number in " +
                               bounds.describe() + " " + info.spec.unit + ", got " +
                               (number ? format_number(value) : describe_json_type(element)));
        }
        values[info.start + k] = value;
      }
    }
    if (std::isnan(values[info.start])) {
      throw InputError("/solver/initial_values/" + info.spec.name,
                       "the coupling variable " + info.spec.name + " [" + info.spec.unit +
                           "] needs a starting value: give it in solver.initial_values");
    }
  }
}

// A top-level key that is no discipline but close to one whose section is missing: a renamed or
// misspelt section, which otherwise shows only as some input nobody provides.
std::string misspelt_section_hint(const Registry& registry, const ConfigNode& root) {
  for (const auto& [key, value] : root.json().items()) {
    if (registry.find(key) != nullptr || !value.is_object()) continue;
    const std::string suggestion = closest_match(key, registry.names());
    if (!suggestion.empty() && !root.has(suggestion)) {
      return "; the config has a section \"" + key + "\" that is no discipline: did you mean \"" +
             suggestion + "\"?";
    }
  }
  return "";
}

}  // namespace

Problem assemble_problem(const Registry& registry, std::shared_ptr<ConfigDocument> document,
                         const nlohmann::json* warm_start,
                         const std::vector<std::string>& driver_sections) {
  const ConfigNode root = ConfigNode::root(document);

  Problem problem;
  problem.document = document;
  problem.name = root.string("name", "unnamed");
  std::vector<std::unique_ptr<Component>> components;
  std::optional<std::size_t> loop_size;
  for (const auto& entry : registry.entries()) {
    if (!root.has(entry.name)) continue;
    if (entry.post_convergence && !loop_size) loop_size = components.size();
    components.push_back(entry.make(root.object(entry.name)));
  }
  if (components.empty()) {
    document->check_unknown_keys();  // a misspelt section name gets its suggestion first
    std::string names;
    for (const auto& n : registry.names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("", "the config has no discipline section; expected one or more of " + names);
  }
  try {
    problem.model = std::make_unique<Model>(std::move(components), loop_size);
    problem.start = problem.model->make_values();
    bind_parameters(*problem.model, root, SectionLayout::nested, problem.start);
    const auto solver = root.optional_object("solver");
    problem.options = solver ? read_options(*solver) : FixedPointOptions{};
    const auto initial = solver ? solver->optional_object("initial_values") : std::nullopt;
    if (initial) {
      const auto& coupling = problem.model->coupling();
      for (const auto& [key, value] : initial->json().items()) {
        if (is_note_key(key)) continue;
        const auto v = problem.model->find(key);
        if (!v) throw InputError(initial->pointer_of(key), "unknown variable \"" + key + "\"");
        if (std::find(coupling.begin(), coupling.end(), *v) == coupling.end()) {
          throw InputError(initial->pointer_of(key),
                           key +
                               " is not a coupling variable (it is computed before any discipline "
                               "reads it), so it takes no starting value");
        }
      }
    }
    set_starting_values(*problem.model, initial ? &*initial : nullptr, warm_start, problem.start);
  } catch (const InputError& error) {
    const std::string hint = misspelt_section_hint(registry, root);
    if (hint.empty()) throw;
    const std::string text = error.what();
    const std::string message =
        error.path().empty() ? text : text.substr(std::min(text.size(), error.path().size() + 2));
    throw InputError(error.path(), message + hint);
  }
  try {
    document->check_unknown_keys(driver_sections);
  } catch (const InputError& error) {
    const std::string hint = misspelt_section_hint(registry, root);
    if (hint.empty()) throw;
    throw InputError("", error.what() + hint);
  }
  return problem;
}

Problem assemble_single(const DisciplineEntry& entry, std::shared_ptr<ConfigDocument> document) {
  const ConfigNode root = ConfigNode::root(document);
  Problem problem;
  problem.document = document;
  problem.name = entry.name;
  std::vector<std::unique_ptr<Component>> components;
  components.push_back(entry.make(root));
  problem.model = std::make_unique<Model>(std::move(components));
  problem.start = problem.model->make_values();
  bind_parameters(*problem.model, root, SectionLayout::root, problem.start);
  set_starting_values(*problem.model, nullptr, nullptr, problem.start);
  document->check_unknown_keys();
  return problem;
}

bool RunResult::all_constraints_hold() const {
  if (!constraints_evaluated()) return false;
  for (const auto& c : constraints) {
    if (!c.holds) return false;
  }
  return true;
}

RunResult converge(const Problem& problem, std::vector<double> values) {
  RunResult result;
  result.solve = solve_fixed_point(*problem.model, values, problem.options);
  if (result.solve.converged()) {
    try {
      problem.model->run_post(values);
    } catch (const AnalysisError& error) {
      result.solve.status = SolveStatus::analysis_failed;
      result.solve.failed_component = error.component();
      result.solve.message = error.what();
    }
  }
  if (result.solve.status != SolveStatus::analysis_failed) {
    result.constraints = problem.model->evaluate_constraints(values);
  }
  result.values = std::move(values);
  return result;
}

void set_parameter(const Problem& problem, std::vector<double>& values, const std::string& name,
                   double value) {
  const auto v = problem.model->find(name);
  if (!v || problem.model->variables()[*v].producer) {
    throw InputError("", "\"" + name + "\" is not an input of the model");
  }
  const VariableInfo& info = problem.model->variables()[*v];
  if (!info.spec.bounds.contains(value)) {
    throw InputError("", name + " = " + format_number(value) + " " + info.spec.unit +
                             " is outside the allowed range " + info.spec.bounds.describe());
  }
  values[info.start] = value;
}

}  // namespace tandem
