#include "disciplines/aero/drag.hpp"

#include <numbers>

namespace tandem::aero {

double induced_drag_coefficient(double lift_coefficient, double aspect_ratio,
                                double oswald_factor) {
  return lift_coefficient * lift_coefficient / (std::numbers::pi * aspect_ratio * oswald_factor);
}

double wing_drag_coefficient(double zero_lift_drag_coefficient, double lift_coefficient,
                             double aspect_ratio, double oswald_factor) {
  return zero_lift_drag_coefficient +
         induced_drag_coefficient(lift_coefficient, aspect_ratio, oswald_factor);
}

double drag_slope_per_rad(double lift_slope_per_rad, double lift_coefficient, double aspect_ratio,
                          double oswald_factor) {
  return 2.0 * lift_slope_per_rad * lift_coefficient /
         (std::numbers::pi * aspect_ratio * oswald_factor);
}

}  // namespace tandem::aero
