#include "disciplines/weights/wing_mass.hpp"

#include <cmath>

#include "disciplines/weights/units.hpp"

namespace tandem::weights {

namespace {

// The weight (lb) this wing carries: half the take-off weight.
double carried_weight_lb(const WingMassInput& wing) {
  return 0.5 * wing.take_off_mass_kg * kPoundsPerKilogram;
}

}  // namespace

double roskam_cessna_wing_mass_kg(const WingMassInput& wing) {
  const double area_ft2 = wing.area_m2 * kSquareFeetPerSquareMetre;
  const double mass_lb = 0.04674 * std::pow(carried_weight_lb(wing), 0.397) *
                         std::pow(area_ft2, 0.360) * std::pow(wing.ultimate_load_factor, 0.397) *
                         std::pow(wing.aspect_ratio, 1.712);
  return mass_lb / kPoundsPerKilogram;
}

double raymer_general_aviation_wing_mass_kg(const WingMassInput& wing) {
  const double area_ft2 = wing.area_m2 * kSquareFeetPerSquareMetre;
  const double q_psf = wing.dynamic_pressure_pa * kPoundsPerSquareFootPerPascal;
  const double cos_sweep = std::cos(wing.sweep_quarter_chord_rad);
  const double mass_lb = 0.036 * std::pow(area_ft2, 0.758) *
                         std::pow(wing.aspect_ratio / (cos_sweep * cos_sweep), 0.6) *
                         std::pow(q_psf, 0.006) * std::pow(wing.taper, 0.04) *
                         std::pow(100.0 * wing.thickness_to_chord / cos_sweep, -0.3) *
                         std::pow(wing.ultimate_load_factor * carried_weight_lb(wing), 0.49);
  return mass_lb / kPoundsPerKilogram;
}

double afdd_wing_mass_kg(const WingMassInput& wing) {
  const double area_ft2 = wing.area_m2 * kSquareFeetPerSquareMetre;
  const double mass_lb = 5.6641 * std::pow(carried_weight_lb(wing) / 1000.0, 0.847) *
                         std::pow(wing.ultimate_load_factor, 0.4) * std::pow(area_ft2, 0.21) *
                         std::pow(wing.aspect_ratio, 0.5) /
                         std::pow(wing.thickness_to_chord, 0.0936);
  return mass_lb / kPoundsPerKilogram;
}

}  // namespace tandem::weights
