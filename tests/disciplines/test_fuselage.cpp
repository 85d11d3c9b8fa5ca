// The fuselage discipline and Roskam's class-II fuselage law, against the check values of
// shared/reference/wigeon.md section 5.2 (printed to 0.01 kg: 1e-4 relative).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/fuselage/fuselage_component.hpp"
#include "disciplines/weights/fuselage_mass.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::testing::wigeon;

namespace {

struct Evaluated {
  Problem problem;
  std::vector<double> values;
  double operator[](const char* name) const { return values[problem.model->variable(name).start]; }
};

Evaluated evaluate(const nlohmann::json& section) {
  Evaluated e{assemble_single(fuselage::discipline(), ConfigDocument::from_json(section, "test")),
              {}};
  e.values = e.problem.start;
  e.problem.model->run(e.values);
  return e;
}

}  // namespace

TEST_CASE("Roskam/Cessna fuselage law: reference 5.2 check values", "[fuselage][weights]") {
  // The design code's inputs: 3024.80 kg, p_max 17 m (its top-view perimeter), l_f 7.348879 m,
  // 5 occupants: 185.04 kg (high-wing 87.78, low-wing 282.31).
  weights::FuselageMassInput code{.take_off_mass_kg = kContingencyMass_kg,
                                  .length_m = kFuselageLength_m,
                                  .max_perimeter_m = 17.0,
                                  .occupants = 5};
  CHECK(weights::roskam_cessna_fuselage_mass_kg(code) == Approx(185.04).epsilon(1e-4));
  code.take_off_mass_kg = kTable5Mass_kg;
  CHECK(weights::roskam_cessna_fuselage_mass_kg(code) == Approx(176.99).epsilon(1e-4));
  // Roskam's p_max, the cross-section perimeter of the 1.38 x 1.705 m ellipse (4.859 m).
  CHECK(weights::elliptic_perimeter_m(kFuselageWidth_m, kFuselageHeight_m) ==
        Approx(4.859).epsilon(1e-4));
  code.take_off_mass_kg = kContingencyMass_kg;
  code.max_perimeter_m = weights::elliptic_perimeter_m(kFuselageWidth_m, kFuselageHeight_m);
  CHECK(weights::roskam_cessna_fuselage_mass_kg(code) == Approx(204.09).epsilon(1e-4));
}

TEST_CASE("Elliptic perimeter: a circle and a flat ellipse", "[fuselage]") {
  CHECK(weights::elliptic_perimeter_m(2.0, 2.0) == Approx(2.0 * std::numbers::pi).epsilon(1e-15));
  // a = 2, b = 1: 9.688448220547675 (complete elliptic integral of the second kind).
  CHECK(weights::elliptic_perimeter_m(4.0, 2.0) == Approx(9.688448220547675).epsilon(1e-9));
}

TEST_CASE("Fuselage discipline: geometry, mass centre and the mass law", "[fuselage]") {
  nlohmann::json section = fuselage::discipline().example;
  section["coupled"] = {{"mass.mtom_kg", kContingencyMass_kg}};
  const Evaluated e = evaluate(section);
  CHECK(e["fuselage.mass_kg"] == Approx(204.09).epsilon(1e-4));
  CHECK(e["fuselage.x_cg_m"] == Approx(0.4 * kFuselageLength_m).epsilon(1e-15));
  CHECK(e["fuselage.z_cg_m"] == Approx(0.5 * kFuselageHeight_m).epsilon(1e-15));
  SECTION("the design code's p_max") {
    section["max_perimeter_m"] = 17.0;
    CHECK(evaluate(section)["fuselage.mass_kg"] == Approx(185.04).epsilon(1e-4));
  }
  SECTION("a heavier aircraft has a heavier fuselage") {
    section["coupled"]["mass.mtom_kg"] = 3500.0;
    CHECK(evaluate(section)["fuselage.mass_kg"] > e["fuselage.mass_kg"]);
  }
  SECTION("a given mass") {
    section["mass_law"] = "given";
    section.erase("occupants");
    section["mass_kg"] = 185.04;
    section.erase("coupled");
    CHECK(evaluate(section)["fuselage.mass_kg"] == 185.04);
  }
  SECTION("bad input names the key, the unit and the range") {
    section["width_m"] = -1.0;
    CHECK_THAT(testing::error_of([&] { evaluate(section); }),
               Catch::Contains("/width_m") && Catch::Contains("(0, inf)"));
  }
}
