#include "disciplines/dynamics/stability_conditions.hpp"

#include <cmath>

namespace tandem::dynamics {

SymmetricConditions symmetric_conditions(const std::array<double, 5>& p, double reference_time_s) {
  const double a3 = p[1] / p[0], a2 = p[2] / p[0], a1 = p[3] / p[0], a0 = p[4] / p[0];
  const double t = reference_time_s;
  // Every term of Delta_3 scales as tau^6 under s -> s tau, and a0 as a2^2, so the ratios are
  // the same in any time unit; the absolute value keeps the sign of Delta_3.
  return {.hurwitz = (a3 * a2 * a1 - a1 * a1 - a3 * a3 * a0) / std::abs(a3 * a2 * a1),
          .constant = a0 / (a2 * a2),
          .square = a2 * t * t,
          .cubic = a3 * t};
}

AsymmetricConditions asymmetric_conditions(const std::array<double, 5>& p,
                                           double reference_time_s) {
  const double a = p[0], b = p[1], c = p[2], d = p[3], e = p[4];
  // Eq 65 over |B C D|: scale-free as Delta_3 above.
  return {.routh = (b * c * d - a * d * d - b * b * e) / std::abs(b * c * d),
          .roll = b / a * reference_time_s};
}

}  // namespace tandem::dynamics
