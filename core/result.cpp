#include "core/result.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/text.hpp"

namespace tandem {

namespace {

nlohmann::json number_json(double value) {
  if (std::isfinite(value)) return value;
  return nullptr;  // JSON has no NaN or infinity
}

std::string padded(std::string text, std::size_t width) {
  if (text.size() < width) text.append(width - text.size(), ' ');
  return text;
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
             (options.aitken ? ", or " + lower_relaxation(options, 0.5)
                             : ", or set solver.aitken = true");
    case SolveStatus::stalled:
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

}  // namespace

nlohmann::json outputs_json(const Model& model, std::span<const double> values) {
  nlohmann::json outputs = nlohmann::json::object();
  for (const auto& info : model.variables()) {
    if (info.spec.size == 1) {
      outputs[info.spec.name] = number_json(values[info.start]);
    } else {
      nlohmann::json array = nlohmann::json::array();
      for (std::size_t k = 0; k < info.spec.size; ++k)
        array.push_back(number_json(values[info.start + k]));
      outputs[info.spec.name] = array;
    }
  }
  return outputs;
}

nlohmann::json constraints_json(const std::vector<ConstraintResult>& constraints) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& c : constraints) {
    list.push_back({{"name", c.name},
                    {"variable", c.variable},
                    {"unit", c.unit},
                    {"description", c.description},
                    {"value", number_json(c.value)},
                    {"lower", number_json(c.lower)},
                    {"upper", number_json(c.upper)},
                    {"margin", number_json(c.margin)},
                    {"holds", c.holds},
                    {"active_by_sizing", c.active_by_sizing}});
  }
  return list;
}

std::string config_hash(const Problem& problem) {
  if (!problem.document) return "";             // a problem built in code, not from a config
  std::uint64_t hash = 1469598103934665603ULL;  // FNV-1a 64-bit
  for (const char c : problem.document->json().dump()) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

nlohmann::json result_json(const Problem& problem, const RunResult& run) {
  nlohmann::json result;
  result["name"] = problem.name;
  result["status"] = to_string(run.solve.status);
  result["iterations"] = run.solve.iterations;
  result["residual_history"] = nlohmann::json::array();
  for (const double r : run.solve.residual_history)
    result["residual_history"].push_back(number_json(r));
  result["slowest_variable"] = run.solve.worst_variable;
  result["slowest_variable_change"] = number_json(run.solve.worst_change);
  result["slowest_variable_component"] = run.solve.worst_component;
  if (!run.solve.message.empty()) {
    result["failed_component"] = run.solve.failed_component;
    result["message"] = run.solve.message;
  }
  if (const std::string hash = config_hash(problem); !hash.empty()) result["config_hash"] = hash;
  // Unknown (null) when the constraints could not be evaluated: never "true" of an empty list.
  result["all_constraints_hold"] =
      run.constraints_evaluated() ? nlohmann::json(run.all_constraints_hold()) : nlohmann::json();
  result["constraints"] = constraints_json(run.constraints);
  result["outputs"] = outputs_json(*problem.model, run.values);
  return result;
}

std::string summary_text(const Problem& problem, const RunResult& run) {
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
  text += "\nKey outputs\n";
  for (const auto& info : problem.model->variables()) {
    if (!info.spec.key || !info.producer) continue;
    std::string value;
    for (std::size_t k = 0; k < info.spec.size; ++k) {
      value += (k ? ", " : "") + format_number(run.values[info.start + k]);
    }
    text += "  " + padded(info.spec.name, 34) + " " + padded(value, 14) + " " + info.spec.unit +
            "  " + info.spec.description + "\n";
  }
  if (!run.constraints.empty()) {
    text += "\nConstraints (margin > 0 holds)\n";
    for (const auto& c : run.constraints) {
      char line[256];
      std::snprintf(line, sizeof line, "  %-4s %-36s value %-12s margin %-12s %s\n",
                    c.active_by_sizing ? "size"
                    : c.holds          ? "ok"
                                       : "FAIL",
                    c.name.c_str(), format_number(c.value).c_str(), format_number(c.margin).c_str(),
                    c.unit.c_str());
      text += line;
    }
  }
  return text;
}

}  // namespace tandem
