#include "core/constraint.hpp"

#include <algorithm>
#include <cmath>

namespace tandem {

bool Limit::is_set() const { return !variable.empty() || !std::isnan(value); }

Limit limit(double value) { return Limit(value); }
Limit limit(std::string variable) { return Limit(std::move(variable)); }

ConstraintResult evaluate_constraint(const ConstraintSpec& spec, std::string unit, double value,
                                     double lower, double upper) {
  const double margin = std::min(value - lower, upper - value);
  const bool holds = std::isfinite(value) && margin >= 0.0;
  constexpr double kSizedTolerance = 1e-9;
  return {.name = spec.name,
          .variable = spec.variable,
          .unit = std::move(unit),
          .description = spec.description,
          .value = value,
          .lower = lower,
          .upper = upper,
          .margin = margin,
          .holds = holds,
          .active_by_sizing = spec.sized && holds && margin <= kSizedTolerance * std::abs(value)};
}

}  // namespace tandem
