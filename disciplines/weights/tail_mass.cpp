#include "disciplines/weights/tail_mass.hpp"

#include <cmath>

#include "disciplines/weights/units.hpp"

namespace tandem::weights {

double roskam_cessna_vertical_tail_mass_kg(const VerticalTailMassInput& tail) {
  const double weight_lb = tail.take_off_mass_kg * kPoundsPerKilogram;
  const double area_ft2 = tail.area_m2 * kSquareFeetPerSquareMetre;
  const double root_thickness_ft = tail.root_thickness_m * kFeetPerMetre;
  const double mass_lb = 1.68 * std::pow(weight_lb, 0.567) * std::pow(area_ft2, 1.249) *
                         std::pow(tail.aspect_ratio, 0.482) /
                         (639.95 * std::pow(root_thickness_ft, 0.747) *
                          std::pow(std::cos(tail.sweep_quarter_chord_rad), 0.882));
  return mass_lb / kPoundsPerKilogram;
}

}  // namespace tandem::weights
