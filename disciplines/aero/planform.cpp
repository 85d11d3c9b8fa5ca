#include "disciplines/aero/planform.hpp"

#include <cassert>
#include <cmath>

namespace tandem::aero {

Planform trapezoidal_planform(double area_m2, double aspect_ratio, double taper,
                              double sweep_quarter_chord_rad) {
  return trapezoidal_planform(area_m2, aspect_ratio, taper,
                              planform_angles(aspect_ratio, taper, sweep_quarter_chord_rad));
}

PlanformAngles planform_angles(double aspect_ratio, double taper, double sweep_quarter_chord_rad) {
  return {.sweep_quarter_chord_rad = sweep_quarter_chord_rad,
          .tan_sweep_leading_edge =
              std::tan(sweep_at_rad(sweep_quarter_chord_rad, 0.25, 0.0, aspect_ratio, taper))};
}

Planform trapezoidal_planform(double area_m2, double aspect_ratio, double taper,
                              const PlanformAngles& angles) {
  assert(area_m2 > 0.0 && aspect_ratio > 0.0 && taper > 0.0 && taper <= 1.0);
  const double span_m = std::sqrt(area_m2 * aspect_ratio);
  const double root_chord_m = 2.0 * area_m2 / (span_m * (1.0 + taper));
  const double y_mac_m = span_m / 6.0 * (1.0 + 2.0 * taper) / (1.0 + taper);
  return {.area_m2 = area_m2,
          .aspect_ratio = aspect_ratio,
          .taper = taper,
          .sweep_quarter_chord_rad = angles.sweep_quarter_chord_rad,
          .span_m = span_m,
          .root_chord_m = root_chord_m,
          .tip_chord_m = taper * root_chord_m,
          .mac_m = 2.0 / 3.0 * root_chord_m * (1.0 + taper + taper * taper) / (1.0 + taper),
          .y_mac_m = y_mac_m,
          .x_lemac_m = y_mac_m * angles.tan_sweep_leading_edge};
}

double sweep_at_rad(double known_sweep_rad, double known_chord_fraction,
                    double wanted_chord_fraction, double aspect_ratio, double taper) {
  const double tan_wanted = std::tan(known_sweep_rad) -
                            4.0 / aspect_ratio * (wanted_chord_fraction - known_chord_fraction) *
                                (1.0 - taper) / (1.0 + taper);
  return std::atan(tan_wanted);
}

}  // namespace tandem::aero
