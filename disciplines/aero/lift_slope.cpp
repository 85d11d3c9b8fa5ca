#include "disciplines/aero/lift_slope.hpp"

#include <cassert>
#include <cmath>

namespace tandem::aero {

double prandtl_glauert_beta(double mach) {
  assert(mach >= 0.0 && mach < 1.0);
  return std::sqrt(1.0 - mach * mach);
}

double lift_slope_per_rad(double airfoil_lift_slope_per_rad, double aspect_ratio, double beta,
                          double efficiency, double sweep_half_chord_rad) {
  const double tan_sweep = std::tan(sweep_half_chord_rad);
  const double term = aspect_ratio * beta / efficiency;
  return airfoil_lift_slope_per_rad * aspect_ratio /
         (2.0 + std::sqrt(4.0 + term * term * (1.0 + tan_sweep * tan_sweep / (beta * beta))));
}

}  // namespace tandem::aero
