// Class-II mass laws of the wing and the vertical tail, against the check values of
// shared/reference/wigeon.md sections 5.1 and 5.2 (each re-evaluated there from the published
// English-unit formulas). The reference prints 4-5 significant digits, so the tolerances are
// 1e-4 relative; 5e-4 to 1e-3 for the values its tables print to 0.1 kg (the table was evaluated at
// slightly different inputs: 98.55 against the printed 98.6).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "disciplines/weights/tail_mass.hpp"
#include "disciplines/weights/wing_mass.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem::weights;
using namespace tandem::testing::wigeon;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// One Wigeon wing (reference section 1 and 5.1) at the take-off mass `mtom_kg`.
WingMassInput wigeon_wing(double mtom_kg, double aspect_ratio = kWingAspectRatio) {
  return {.take_off_mass_kg = mtom_kg,
          .area_m2 = kWingArea_m2,
          .aspect_ratio = aspect_ratio,
          .ultimate_load_factor = 4.8,
          .thickness_to_chord = 0.17,
          .taper = kWingTaper,
          .sweep_quarter_chord_rad = 0.0,
          .dynamic_pressure_pa = 2896.3};
}

}  // namespace

TEST_CASE("Roskam/Cessna wing law in kilograms: reference 5.1 check values", "[weights]") {
  // 3024.80 kg (the design code's contingency MTOM): 141.514 kg (the code's 311.985 "kg" is lb).
  CHECK(roskam_cessna_wing_mass_kg(wigeon_wing(kContingencyMass_kg)) ==
        Approx(141.514).epsilon(1e-4));
  CHECK(roskam_cessna_wing_mass_kg(wigeon_wing(kContingencyMass_kg)) * 2.20462 ==
        Approx(311.985).epsilon(1e-4));
  CHECK(roskam_cessna_wing_mass_kg(wigeon_wing(kTable5Mass_kg)) == Approx(137.121).epsilon(1e-4));
  // The aspect-ratio row of the reference's table at 2793.79 kg (printed to 0.1 kg).
  CHECK(roskam_cessna_wing_mass_kg(wigeon_wing(kTable5Mass_kg, 5.0)) == Approx(81.0).epsilon(1e-3));
  CHECK(roskam_cessna_wing_mass_kg(wigeon_wing(kTable5Mass_kg, 9.0)) ==
        Approx(221.6).epsilon(5e-4));
}

TEST_CASE("Raymer general-aviation wing law: reference 5.1 check values", "[weights]") {
  CHECK(raymer_general_aviation_wing_mass_kg(wigeon_wing(kTable5Mass_kg)) ==
        Approx(83.29).epsilon(1e-4));
  CHECK(raymer_general_aviation_wing_mass_kg(wigeon_wing(kTable5Mass_kg, 9.0)) ==
        Approx(98.6).epsilon(1e-3));
}

TEST_CASE("AFDD wing law: reference 5.1 check values", "[weights]") {
  CHECK(afdd_wing_mass_kg(wigeon_wing(kTable5Mass_kg)) == Approx(102.38).epsilon(1e-4));
  CHECK(afdd_wing_mass_kg(wigeon_wing(kTable5Mass_kg, 9.0)) == Approx(117.8).epsilon(1e-3));
}

TEST_CASE("Wing laws grow with aspect ratio and take-off mass", "[weights]") {
  for (const auto law :
       {roskam_cessna_wing_mass_kg, raymer_general_aviation_wing_mass_kg, afdd_wing_mass_kg}) {
    CHECK(law(wigeon_wing(kTable5Mass_kg, 9.0)) > law(wigeon_wing(kTable5Mass_kg, 6.8)));
    CHECK(law(wigeon_wing(3000.0)) > law(wigeon_wing(2500.0)));
  }
}

TEST_CASE("Roskam/Cessna vertical-tail law: reference 5.2 check values", "[weights]") {
  // The Wigeon tail: S_v 1.61397 m2, AR_v 1.4, root chord 1.53386 m at t/c 0.12, quarter-chord
  // sweep 41.11158 deg (the design code's conversion with the wing's taper).
  VerticalTailMassInput tail{.take_off_mass_kg = kContingencyMass_kg,
                             .area_m2 = 1.61397,
                             .aspect_ratio = 1.4,
                             .root_thickness_m = 1.53386 * 0.12,
                             .sweep_quarter_chord_rad = 41.11158 * kDeg};
  CHECK(roskam_cessna_vertical_tail_mass_kg(tail) == Approx(13.65).epsilon(5e-4));
  tail.take_off_mass_kg = kTable5Mass_kg;
  CHECK(roskam_cessna_vertical_tail_mass_kg(tail) == Approx(13.05).epsilon(5e-4));
  tail.sweep_quarter_chord_rad = 42.78 * kDeg;  // the tail's own taper 0.4
  CHECK(roskam_cessna_vertical_tail_mass_kg(tail) == Approx(13.35).epsilon(5e-4));
}
