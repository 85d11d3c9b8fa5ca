#pragma once

#include <array>
#include <functional>
#include <optional>

#include "core/component.hpp"
#include "core/config.hpp"

// How each wing's mass follows the design (shared/reference/wigeon.md section 5.1): the wing
// placement's "mass_law", its parameters, and the mass of one wing at the MTOM of the iterate.
namespace tandem::wing {

enum class WingMassLaw { areal, given, roskam_cessna, raymer_general_aviation, afdd };

struct WingMassLawIds {
  WingMassLaw law = WingMassLaw::areal;
  InputId areal_mass, load_factor, thickness;
  std::array<std::optional<InputId>, 2> given_mass;  // front, rear (mass_law given)
};

// Declares a parameter of the wing placement (its Component::parameter).
using DeclareParameter = std::function<InputId(VariableSpec)>;

// Reads "mass_law" (default areal) and declares the parameters that law needs.
[[nodiscard]] WingMassLawIds declare_wing_mass_law(const ConfigNode& section,
                                                   const DeclareParameter& parameter);

// The numbers of one wing and of the iterate that a law reads.
struct WingMassState {
  double take_off_mass_kg = 0.0;
  double area_m2 = 0.0;
  double aspect_ratio = 0.0;
  double taper = 0.0;
  double sweep_quarter_chord_rad = 0.0;
  double dynamic_pressure_pa = 0.0;  // read by raymer_general_aviation only
};

// The mass of the front (side 0) or rear (side 1) wing by the configured law.
[[nodiscard]] double wing_mass_by_law_kg(const WingMassLawIds& ids, const Inputs& in,
                                         std::size_t side, const WingMassState& wing);

}  // namespace tandem::wing
