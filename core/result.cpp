#include "core/result.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/summary.hpp"

namespace tandem {

nlohmann::json number_json(double value) {
  if (std::isfinite(value)) return value;
  return nullptr;  // JSON has no NaN or infinity
}

nlohmann::json numbers_json(std::span<const double> values) {
  nlohmann::json array = nlohmann::json::array();
  for (const double v : values) array.push_back(number_json(v));
  return array;
}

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
  // Only when the config has the section, so that other results stay as they were.
  if (problem.document && problem.document->json().contains(kNotAssessedSection)) {
    nlohmann::json reasons = nlohmann::json::object();
    for (const auto& entry : not_assessed_of(*problem.document)) {
      reasons[entry.discipline] = entry.reason;
    }
    result["not_assessed"] = reasons;
  }
  return result;
}

}  // namespace tandem
