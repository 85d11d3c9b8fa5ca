#pragma once

// One discipline evaluated on its own section, as `tandem eval` does (assemble_single, then the
// component's compute): the values by name, the constraints, and the message of a refused input.
// Shared by the tail and control-surface tests.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/problem.hpp"

namespace tandem::testing {

struct Evaluated {
  Problem problem;
  std::vector<double> values;
  [[nodiscard]] double operator[](const std::string& name) const {
    return values[problem.model->variable(name).start];
  }
  [[nodiscard]] std::vector<ConstraintResult> constraints() const {
    return problem.model->evaluate_constraints(values);
  }
  [[nodiscard]] bool holds(const std::string& constraint) const {
    for (const auto& c : constraints()) {
      if (c.name == constraint) return c.holds;
    }
    FAIL("no constraint " << constraint);
    return false;
  }
  [[nodiscard]] double margin(const std::string& constraint) const {
    for (const auto& c : constraints()) {
      if (c.name == constraint) return c.margin;
    }
    FAIL("no constraint " << constraint);
    return 0.0;
  }
};

inline Evaluated evaluate(const DisciplineEntry& entry, const nlohmann::json& section) {
  Evaluated e{assemble_single(entry, ConfigDocument::from_json(section, "test")), {}};
  e.values = e.problem.start;
  e.problem.model->run(e.values);
  return e;
}

// The InputError's message ("<pointer>: <message>"), or "no error".
inline std::string input_error(const DisciplineEntry& entry, const nlohmann::json& section) {
  try {
    (void)evaluate(entry, section);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace tandem::testing
