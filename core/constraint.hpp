#pragma once

#include <limits>
#include <string>

namespace tandem {

// One end of a constraint: a constant, or the current value of a named variable (for example a
// required static margin that is itself a config input). Unset when neither is given.
struct Limit {
  Limit() = default;
  explicit Limit(double constant) : value(constant) {}
  explicit Limit(std::string name) : variable(std::move(name)) {}

  double value = std::numeric_limits<double>::quiet_NaN();
  std::string variable;

  [[nodiscard]] bool is_set() const;
};

[[nodiscard]] Limit limit(double value);
[[nodiscard]] Limit limit(std::string variable);

// A requirement on a named output: lower <= value <= upper (either end may be unset).
struct ConstraintSpec {
  std::string name = {};
  std::string variable = {};
  std::string description = {};
  Limit lower = {};
  Limit upper = {};
  // A sizing rule of the component meets this requirement exactly whenever the requirement is
  // the one that sizes the part (the tail area, the gear height): there a margin of 0 is
  // "active by sizing", not a design on the edge of failing.
  bool sized = false;
};

// A constraint evaluated at a point. margin > 0 holds with room, = 0 on the boundary, < 0
// violated; in the variable's unit (the smaller of the two margins when both ends are set).
struct ConstraintResult {
  std::string name = {};
  std::string variable = {};
  std::string unit = {};
  std::string description = {};
  double value = 0.0;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double margin = 0.0;
  bool holds = false;
  // A sized constraint that holds with a margin of 0 (to 1e-9 of its value): the requirement
  // that sized the part in this run.
  bool active_by_sizing = false;
};

[[nodiscard]] ConstraintResult evaluate_constraint(const ConstraintSpec& spec, std::string unit,
                                                   double value, double lower, double upper);

}  // namespace tandem
