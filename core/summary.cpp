#include "core/summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem {

namespace {

using NumberText = std::string (*)(double);

// Four significant digits: enough to read, short enough for a table (the JSON has them all).
std::string brief_number(double value) {
  if (!std::isfinite(value)) return format_number(value);
  if (value == 0.0) return "0";  // also -0
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

NumberText number_text(SummaryDetail detail) {
  return detail == SummaryDetail::brief ? brief_number : format_number;
}

std::string padded(std::string text, std::size_t width) {
  if (text.size() < width) text.append(width - text.size(), ' ');
  return text;
}

std::string values_text(const VariableInfo& info, std::span<const double> values,
                        NumberText number) {
  std::string text;
  for (std::size_t k = 0; k < info.spec.size; ++k) {
    text += (k ? ", " : "") + number(values[info.start + k]);
  }
  return text;
}

// The end of a constraint its margin is measured against: the nearer one when both are set.
struct ActiveBound {
  const char* relation = "";
  double value = std::numeric_limits<double>::quiet_NaN();
};

ActiveBound active_bound(const ConstraintResult& c) {
  const bool has_lower = std::isfinite(c.lower);
  const bool has_upper = std::isfinite(c.upper);
  if (has_lower && (!has_upper || c.value - c.lower <= c.upper - c.value)) return {">=", c.lower};
  if (has_upper) return {"<=", c.upper};
  return {};
}

// A relaxation factor below the current one, to suggest.
std::string lower_relaxation(const FixedPointOptions& options, double example) {
  const double suggestion = options.relaxation > example ? example : 0.5 * options.relaxation;
  return "lower solver.relaxation (now " + format_number(options.relaxation) + "; for example " +
         format_number(suggestion) + ")";
}

// What to change, given the settings that produced the result (never a setting already made).
std::string hint(const FixedPointResult& solve, const FixedPointOptions& options) {
  switch (solve.status) {
    case SolveStatus::max_iterations:
      return "raise solver.max_iterations (now " + std::to_string(options.max_iterations) + ")" +
             (options.aitken || options.anderson ? ", or " + lower_relaxation(options, 0.5)
                                                 : ", or set solver.aitken = true");
    case SolveStatus::stalled:
      if (options.anderson) {
        return lower_relaxation(options, 0.5) + ", or lower solver.anderson_depth (now " +
               std::to_string(options.anderson_depth) + ")";
      }
      return lower_relaxation(options, 0.5) +
             (options.aitken
                  ? ", or lower solver.aitken_max (now " + format_number(options.aitken_max) + ")"
                  : " or set solver.aitken = true");
    case SolveStatus::diverged:
    case SolveStatus::non_finite:
      return lower_relaxation(options, 0.3) +
             ", and check the starting values in solver.initial_values";
    case SolveStatus::analysis_failed:
      return "check the inputs of " + solve.failed_component;
    case SolveStatus::converged:
      return "";
  }
  return "";
}

// "constraints: 32 hold (5 sized), 1 violated: wing.static_stability".
std::string constraint_count_line(const RunResult& run) {
  if (!run.constraints_evaluated()) return "constraints: not evaluated (the run failed first)\n";
  if (run.constraints.empty()) return "constraints: none\n";
  std::size_t holding = 0, sized = 0;
  std::string violated;
  for (const auto& c : run.constraints) {
    if (c.holds) ++holding;
    if (c.active_by_sizing) ++sized;
    if (!c.holds) violated += (violated.empty() ? "" : ", ") + c.name;
  }
  const std::size_t violated_count = run.constraints.size() - holding;
  return "constraints: " + std::to_string(holding) + " hold (" + std::to_string(sized) +
         " sized), " +
         (violated_count == 0 ? "none violated"
                              : std::to_string(violated_count) + " violated: " + violated) +
         "\n";
}

std::string status_text(const Problem& problem, const RunResult& run) {
  std::string text = problem.name + ": " + to_string(run.solve.status) + " after " +
                     std::to_string(run.solve.iterations) + " iteration" +
                     (run.solve.iterations == 1 ? "" : "s");
  if (!run.solve.residual_history.empty()) {
    text += " (last change " + format_number(run.solve.residual_history.back()) + ")";
  }
  text += "\n";
  if (!run.solve.converged()) {
    if (!run.solve.message.empty()) text += "  failure: " + run.solve.message + "\n";
    if (!run.solve.worst_variable.empty()) {
      text += "  slowest variable: " + run.solve.worst_variable + " (from " +
              run.solve.worst_component + "), last change " +
              format_number(run.solve.worst_change) + "\n";
    }
    text += "  hint: " + hint(run.solve, problem.options) + "\n";
  }
  return text + constraint_count_line(run);
}

std::string not_assessed_text(const Problem& problem) {
  std::string text;
  if (!problem.document) return text;  // a problem built in code, not from a config
  for (const auto& entry : not_assessed_of(*problem.document)) {
    text += "not assessed: " + entry.discipline + ": " + entry.reason + "\n";
  }
  return text;
}

std::string design_variables_text(const Model& model, std::span<const double> values,
                                  std::span<const std::string> named, SummaryDetail detail) {
  std::string text =
      "\nDesign variables (parameters flagged key, or named by the optimization section)\n";
  std::size_t listed = 0;
  for (const std::size_t v : model.parameters()) {
    const VariableInfo& info = model.variables()[v];
    if (!info.spec.key && std::find(named.begin(), named.end(), info.spec.name) == named.end()) {
      continue;
    }
    ++listed;
    text += "  " + padded(info.spec.name, 34) + " " +
            padded(values_text(info, values, number_text(detail)), 14) + " " + info.spec.unit +
            "  " + info.spec.description + "\n";
  }
  if (listed == 0) text += "  none\n";
  return text;
}

bool listed_in_brief(const ConstraintResult& c) {
  return !c.holds || c.active_by_sizing || scaled_margin(c) < kBindingScaledMargin;
}

// A table row: status, name, value, bound, margin, scaled margin, unit; the number columns are
// wider at full precision.
std::string table_row(const std::string& status, const std::string& name,
                      const std::array<std::string, 4>& numbers, const std::string& unit,
                      SummaryDetail detail) {
  const std::size_t width = detail == SummaryDetail::brief ? 10 : 15;
  std::string row = "  " + padded(status, 8) + " " + padded(name, 38);
  for (const auto& number : numbers) row += " " + padded(number, width);
  return row + " " + unit + "\n";
}

std::string constraint_row(const ConstraintResult& c, SummaryDetail detail) {
  const NumberText number = number_text(detail);
  const ActiveBound bound = active_bound(c);
  const std::string bound_text =
      *bound.relation ? std::string(bound.relation) + " " + number(bound.value) : "";
  const char* status = !c.holds ? "VIOLATED" : c.active_by_sizing ? "sized" : "ok";
  return table_row(status, c.name,
                   {number(c.value), bound_text, number(c.margin), brief_number(scaled_margin(c))},
                   c.unit, detail);
}

std::string constraints_text(const RunResult& run, SummaryDetail detail) {
  if (run.constraints.empty()) return "";
  std::string text =
      "\nConstraints, binding first (scaled: margin / |bound|, or the margin when the bound is "
      "0)\n";
  text += table_row("status", "constraint", {"value", "bound", "margin", "scaled"}, "unit", detail);
  std::size_t shown = 0;
  const auto ordered = constraints_by_margin(run.constraints);
  for (const ConstraintResult* c : ordered) {
    if (detail == SummaryDetail::brief && !listed_in_brief(*c)) continue;
    text += constraint_row(*c, detail);
    ++shown;
  }
  if (shown < ordered.size()) {
    text += "  (" + std::to_string(ordered.size() - shown) + " more hold with a scaled margin of " +
            brief_number(kBindingScaledMargin) + " or more; --all lists them)\n";
  }
  return text;
}

// Whether some constraint of the model checks the variable.
bool is_checked(const RunResult& run, const std::string& name) {
  return std::any_of(run.constraints.begin(), run.constraints.end(),
                     [&](const ConstraintResult& c) { return c.variable == name; });
}

// One line per component: its key outputs that a constraint checks, then the others in the
// order it declares them, as many as fit in kBriefWidth columns (at least one).
std::string brief_outputs_text(const Problem& problem, const RunResult& run) {
  const Model& model = *problem.model;
  std::string text =
      "\nKey outputs, a line per discipline (checked ones first, as many as fit; --all prints "
      "every output)\n";
  for (std::size_t c = 0; c < model.components().size(); ++c) {
    std::vector<const VariableInfo*> keys;
    for (const auto& info : model.variables()) {
      if (info.spec.key && info.producer == c) keys.push_back(&info);
    }
    if (keys.empty()) continue;
    std::stable_partition(keys.begin(), keys.end(), [&](const VariableInfo* info) {
      return is_checked(run, info->spec.name);
    });
    const auto more = [&](std::size_t shown) {
      return shown < keys.size() ? " (+" + std::to_string(keys.size() - shown) + ")" : "";
    };
    std::string line =
        "  " + keys[0]->spec.name + " " + values_text(*keys[0], run.values, brief_number);
    std::size_t shown = 1;
    for (; shown < keys.size(); ++shown) {
      const std::string entry =
          ", " + keys[shown]->spec.name + " " + values_text(*keys[shown], run.values, brief_number);
      if (line.size() + entry.size() + more(shown + 1).size() > kBriefWidth) break;
      line += entry;
    }
    line += more(shown);
    text += line + "\n";
  }
  return text;
}

// Every variable that `group_of` assigns to a component, under that component's name, at full
// precision with its unit and description.
template <typename GroupOf>
std::string variables_by_component(const Model& model, std::span<const double> values,
                                   GroupOf group_of) {
  std::string text;
  for (std::size_t c = 0; c < model.components().size(); ++c) {
    std::string lines;
    for (const auto& info : model.variables()) {
      if (group_of(info) != c) continue;
      lines += "    " + padded(info.spec.name, 44) + " " +
               padded(values_text(info, values, format_number), 16) + " " +
               padded(info.spec.unit, 6) + " " + info.spec.description + "\n";
    }
    if (!lines.empty()) text += "  " + model.components()[c]->name() + "\n" + lines;
  }
  return text;
}

// Every output by the component that produces it, then every parameter by the first component
// that reads it: each entry of the result JSON's "outputs".
std::string all_variables_text(const Model& model, std::span<const double> values) {
  const auto producer = [](const VariableInfo& info) { return info.producer; };
  const auto reader_of_parameter = [](const VariableInfo& info) {
    return info.producer ? std::nullopt : info.first_consumer;
  };
  return "\nOutputs by discipline\n" + variables_by_component(model, values, producer) +
         "\nParameters by the discipline that reads them first\n" +
         variables_by_component(model, values, reader_of_parameter);
}

}  // namespace

double scaled_margin(const ConstraintResult& constraint) {
  const double bound = active_bound(constraint).value;
  if (!std::isfinite(bound) || bound == 0.0) return constraint.margin;
  return constraint.margin / std::abs(bound);
}

std::vector<const ConstraintResult*> constraints_by_margin(
    std::span<const ConstraintResult> constraints) {
  std::vector<const ConstraintResult*> ordered;
  for (const auto& c : constraints) ordered.push_back(&c);
  // A margin that could not be computed (NaN) counts as the most violated.
  const auto key = [](const ConstraintResult* c) {
    const double scaled = scaled_margin(*c);
    return std::pair{c->holds,
                     std::isnan(scaled) ? -std::numeric_limits<double>::infinity() : scaled};
  };
  std::stable_sort(
      ordered.begin(), ordered.end(),
      [&](const ConstraintResult* a, const ConstraintResult* b) { return key(a) < key(b); });
  return ordered;
}

std::vector<NotAssessed> read_not_assessed(const Registry& registry, const ConfigNode& root) {
  if (!root.has(kNotAssessedSection)) return {};
  const ConfigNode section = root.object(kNotAssessedSection);
  std::vector<NotAssessed> entries;
  for (const auto& [key, value] : section.json().items()) {
    if (is_note_key(key)) continue;
    const std::string pointer = section.pointer_of(key);
    // "<discipline>.<part>": one requirement of an assessed discipline that its model cannot
    // judge for this aircraft; "<discipline>": a whole discipline left out.
    const std::size_t dot = key.find('.');
    const bool part = dot != std::string::npos;
    const std::string discipline = key.substr(0, dot);
    if (registry.find(discipline) == nullptr) {
      throw InputError(pointer, "unknown discipline \"" + discipline + "\"" +
                                    did_you_mean(discipline, registry.names()) +
                                    " (tandem list shows them all)");
    }
    if (part && (dot + 1 == key.size() || !root.has(discipline))) {
      throw InputError(pointer, "\"" + key + "\" names a part of the discipline \"" + discipline +
                                    "\", whose section the config must then have");
    }
    if (!part && root.has(key)) {
      throw InputError(pointer, "the config has a \"" + key +
                                    "\" section, so the discipline is assessed: remove it "
                                    "from not_assessed or remove the section");
    }
    const std::string reason = section.string(key);
    if (reason.find_first_not_of(" \t\n") == std::string::npos) {
      throw InputError(pointer, "give the reason why \"" + key + "\" is not assessed");
    }
    entries.push_back({key, reason});
  }
  section.mark_read();
  return entries;
}

std::vector<NotAssessed> not_assessed_of(const ConfigDocument& document) {
  const auto section = document.json().find(kNotAssessedSection);
  if (section == document.json().end() || !section->is_object()) return {};
  std::vector<NotAssessed> entries;
  for (const auto& [key, value] : section->items()) {
    if (!is_note_key(key) && value.is_string()) entries.push_back({key, value.get<std::string>()});
  }
  return entries;
}

std::string summary_text(const Problem& problem, const RunResult& run, SummaryDetail detail,
                         std::span<const std::string> design_variables) {
  std::string text = status_text(problem, run);
  text += not_assessed_text(problem);
  text += design_variables_text(*problem.model, run.values, design_variables, detail);
  text += constraints_text(run, detail);
  text += detail == SummaryDetail::brief ? brief_outputs_text(problem, run)
                                         : all_variables_text(*problem.model, run.values);
  return text;
}

}  // namespace tandem
