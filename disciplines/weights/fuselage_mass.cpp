#include "disciplines/weights/fuselage_mass.hpp"

#include <cmath>
#include <numbers>

#include "disciplines/weights/units.hpp"

namespace tandem::weights {

double roskam_cessna_fuselage_mass_kg(const FuselageMassInput& fuselage) {
  const double weight_lb = fuselage.take_off_mass_kg * kPoundsPerKilogram;
  const double length_ft = fuselage.length_m * kFeetPerMetre;
  const double perimeter_ft = fuselage.max_perimeter_m * kFeetPerMetre;
  const double high_wing_lb = 14.86 * std::pow(weight_lb, 0.144) *
                              std::pow(length_ft / perimeter_ft, 0.778) *
                              std::pow(length_ft, 0.383) * std::pow(fuselage.occupants, 0.455);
  const double low_wing_lb = 0.04682 * std::pow(weight_lb, 0.692) * std::pow(perimeter_ft, 0.379) *
                             std::pow(length_ft, 0.590);
  return 0.5 * (high_wing_lb + low_wing_lb) / kPoundsPerKilogram;
}

double elliptic_perimeter_m(double width_m, double height_m) {
  const double a = 0.5 * width_m;
  const double b = 0.5 * height_m;
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  return std::numbers::pi * (a + b) * (1.0 + 3.0 * h / (10.0 + std::sqrt(4.0 - 3.0 * h)));
}

}  // namespace tandem::weights
