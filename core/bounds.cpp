#include "core/bounds.hpp"

#include <cmath>

#include "core/text.hpp"

namespace tandem {

bool Bounds::unbounded() const { return std::isinf(lower) && std::isinf(upper); }

std::string Bounds::describe() const {
  if (unbounded()) return "any finite value";
  const std::string left =
      std::isinf(lower) ? "(-inf" : (lower_open ? "(" : "[") + format_number(lower);
  const std::string right =
      std::isinf(upper) ? "inf)" : format_number(upper) + (upper_open ? ")" : "]");
  return left + ", " + right;
}

Bounds any_value() { return {}; }
Bounds positive() { return {.lower = 0.0, .lower_open = true}; }
Bounds non_negative() { return {.lower = 0.0}; }
Bounds unit_interval() { return {.lower = 0.0, .upper = 1.0}; }
Bounds open_unit_interval() {
  return {.lower = 0.0, .upper = 1.0, .lower_open = true, .upper_open = true};
}
Bounds closed(double lower, double upper) { return {.lower = lower, .upper = upper}; }
Bounds open(double lower, double upper) {
  return {.lower = lower, .upper = upper, .lower_open = true, .upper_open = true};
}
Bounds at_least(double lower) { return {.lower = lower}; }
Bounds above(double lower) { return {.lower = lower, .lower_open = true}; }

}  // namespace tandem
