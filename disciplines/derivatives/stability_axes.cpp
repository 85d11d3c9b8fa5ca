#include "disciplines/derivatives/stability_axes.hpp"

#include <cmath>

namespace tandem::derivatives {

PlaneInertia stability_axis_inertia(const PlaneInertia& body, double alpha_rad) {
  const double c2 = std::cos(alpha_rad) * std::cos(alpha_rad);
  const double s2 = std::sin(alpha_rad) * std::sin(alpha_rad);
  const double sin_2a = std::sin(2.0 * alpha_rad);
  return {.ixx_kg_m2 = body.ixx_kg_m2 * c2 + body.izz_kg_m2 * s2 - body.ixz_kg_m2 * sin_2a,
          .izz_kg_m2 = body.ixx_kg_m2 * s2 + body.izz_kg_m2 * c2 + body.ixz_kg_m2 * sin_2a,
          .ixz_kg_m2 = 0.5 * (body.ixx_kg_m2 - body.izz_kg_m2) * sin_2a +
                       body.ixz_kg_m2 * std::cos(2.0 * alpha_rad)};
}

}  // namespace tandem::derivatives
