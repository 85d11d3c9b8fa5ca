#pragma once

#include <cmath>
#include <limits>
#include <string>

namespace tandem {

// The allowed range of a number. Each end is open (strict) or closed; an infinite end is no limit.
struct Bounds {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = false;
  bool upper_open = false;

  // Inline: every component call checks each of its input scalars.
  [[nodiscard]] bool contains(double value) const {
    const bool above_lower = lower_open ? value > lower : value >= lower;
    const bool below_upper = upper_open ? value < upper : value <= upper;
    return above_lower && below_upper && std::isfinite(value);
  }
  [[nodiscard]] bool unbounded() const;
  // "(0, inf)", "[0, 1]", "any finite value".
  [[nodiscard]] std::string describe() const;
};

[[nodiscard]] Bounds any_value();
[[nodiscard]] Bounds positive();            // (0, inf)
[[nodiscard]] Bounds non_negative();        // [0, inf)
[[nodiscard]] Bounds unit_interval();       // [0, 1]
[[nodiscard]] Bounds open_unit_interval();  // (0, 1)
[[nodiscard]] Bounds closed(double lower, double upper);
[[nodiscard]] Bounds open(double lower, double upper);
[[nodiscard]] Bounds at_least(double lower);
[[nodiscard]] Bounds above(double lower);

}  // namespace tandem
