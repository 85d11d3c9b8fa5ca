#include "disciplines/wing/wing_mass_law.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "disciplines/weights/wing_mass.hpp"
#include "disciplines/wing/wing_placement.hpp"

namespace tandem::wing {

namespace {

const std::vector<std::string> kWingMassLaws = {"areal", "given", "roskam_cessna",
                                                "raymer_general_aviation", "afdd"};

VariableSpec wing_parameter(const std::string& key, std::string unit, std::string description,
                            Bounds bounds) {
  return {.name = "wing." + key,
          .unit = std::move(unit),
          .description = std::move(description),
          .bounds = bounds,
          .config_key = key};
}

}  // namespace

WingMassLawIds declare_wing_mass_law(const ConfigNode& section, const DeclareParameter& parameter) {
  WingMassLawIds ids;
  const std::string law = section.choice("mass_law", kWingMassLaws, "areal");
  ids.law = static_cast<WingMassLaw>(std::find(kWingMassLaws.begin(), kWingMassLaws.end(), law) -
                                     kWingMassLaws.begin());
  switch (ids.law) {
    case WingMassLaw::areal:
      ids.areal_mass = parameter(wing_parameter("areal_mass_kg_m2", "kg/m2",
                                                "wing mass per unit wing area", non_negative()));
      return ids;
    case WingMassLaw::given:
      for (std::size_t side = 0; side < 2; ++side) {
        const std::string name = side == 0 ? "front" : "rear";
        ids.given_mass[side] =
            parameter({.name = "wing." + name + "_given_mass_kg",
                       .unit = "kg",
                       .description = "given mass of the " + name + " wing (mass_law given)",
                       .bounds = non_negative(),
                       .config_key = name + "_mass_kg"});
      }
      return ids;
    case WingMassLaw::raymer_general_aviation:
    case WingMassLaw::afdd:
      ids.thickness = parameter(wing_parameter(
          "thickness_to_chord", "-", "thickness-to-chord ratio of the wing section (mass law)",
          open(0.0, 1.0)));
      [[fallthrough]];
    case WingMassLaw::roskam_cessna:
      ids.load_factor =
          parameter(wing_parameter("ultimate_load_factor", "-",
                                   "ultimate load factor n_ult of the wing mass law", positive()));
      return ids;
  }
  return ids;
}

double wing_mass_by_law_kg(const WingMassLawIds& ids, const Inputs& in, std::size_t side,
                           const WingMassState& wing) {
  if (ids.law == WingMassLaw::areal) return wing_mass_kg(wing.area_m2, in[ids.areal_mass]);
  if (ids.law == WingMassLaw::given) return in[*ids.given_mass[side]];
  const weights::WingMassInput law{
      .take_off_mass_kg = wing.take_off_mass_kg,
      .area_m2 = wing.area_m2,
      .aspect_ratio = wing.aspect_ratio,
      .ultimate_load_factor = in[ids.load_factor],
      .thickness_to_chord = ids.law == WingMassLaw::roskam_cessna ? 0.0 : in[ids.thickness],
      .taper = wing.taper,
      .sweep_quarter_chord_rad = wing.sweep_quarter_chord_rad,
      .dynamic_pressure_pa = wing.dynamic_pressure_pa};
  switch (ids.law) {
    case WingMassLaw::roskam_cessna:
      return weights::roskam_cessna_wing_mass_kg(law);
    case WingMassLaw::raymer_general_aviation:
      return weights::raymer_general_aviation_wing_mass_kg(law);
    default:
      return weights::afdd_wing_mass_kg(law);
  }
}

}  // namespace tandem::wing
