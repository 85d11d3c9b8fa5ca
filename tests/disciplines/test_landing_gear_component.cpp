// The landing-gear component (paper VI): the Wigeon eval example, infeasible designs, bad input,
// `tandem eval landing_gear` and the default wing pivot.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/gear/gear_component.hpp"
#include "disciplines/gear/gear_placement.hpp"
#include "tests/support/gear_fixtures.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::gear;
using tandem::testing::gear_fixtures::kDeg;

namespace {

struct Evaluated {
  std::map<std::string, double> outputs;
  std::map<std::string, bool> holds;
};

Evaluated evaluate(const nlohmann::json& section) {
  const Problem problem = assemble_single(discipline(), ConfigDocument::from_json(section, "test"));
  std::vector<double> values = problem.start;
  problem.model->run(values);
  Evaluated result;
  for (const auto& variable : problem.model->variables()) {
    result.outputs[variable.spec.name] = values[variable.start];
  }
  for (const auto& c : problem.model->evaluate_constraints(values)) result.holds[c.name] = c.holds;
  return result;
}

nlohmann::json wigeon_section() { return testing::wigeon::eval_example("landing_gear"); }

}  // namespace

TEST_CASE("the component on the Wigeon eval example", "[gear][component]") {
  const Evaluated e = evaluate(wigeon_section());
  // Height: reproduces the paper's 0.9278 m BY CALIBRATION of wing_chord_behind_pivot_fraction
  // (the paper does not publish r_rot, wigeon.md section 2), so this pins the calibration.
  // The fraction is given to 7 decimals: +-5e-8 x the root chord is 8e-8 m.
  CHECK(e.outputs.at("gear.height_m") == Approx(0.9278).margin(1e-7));
  CHECK(e.outputs.at("gear.height_driver") == 1.0);
  // Track: Eq 83 at z_cg = 0.6575 m and that height, paper VI: 2.220 m (3 decimals printed).
  CHECK(e.outputs.at("gear.track_width_m") == Approx(2.220).margin(0.0005));
  CHECK(e.outputs.at("gear.track_width_m") ==
        Approx(2.0 * (0.6575 + e.outputs.at("gear.height_m")) / std::tan(55.0 * kDeg))
            .epsilon(1e-14));
  CHECK(e.outputs.at("gear.track_driver") == 1.0);
  // Paper VI: 0.4200 m outboard of the fuselage (z_cg rounded: 1e-4).
  CHECK(e.outputs.at("gear.outboard_m") == Approx(0.4200).margin(1e-4));
  CHECK(e.outputs.at("gear.turnover_angle_rad") == Approx(55.0 * kDeg).epsilon(1e-14));
  CHECK(e.outputs.at("gear.placement_feasible") == 1.0);
  for (const auto& [name, holds] : e.holds) {
    INFO(name);
    CHECK(holds);
  }
  // Mass item: 0.04 MTOM (wigeon.md section 1) at the design code's x = 3.875 m.
  CHECK(e.outputs.at("gear.mass_kg") == Approx(0.04 * testing::wigeon::kMtom_kg).epsilon(1e-15));
  CHECK(e.outputs.at("gear.x_m") == Approx(3.875).epsilon(1e-7));
  CHECK(e.outputs.at("gear.nose_mass_kg") + e.outputs.at("gear.main_mass_kg") ==
        Approx(e.outputs.at("gear.mass_kg")).epsilon(1e-15));
  CHECK(e.outputs.at("gear.z_m") == Approx(-0.5 * 0.9278).margin(1e-7));
  // The other criteria have room. Outer front rotor (y 4.1 m, hub 0.3 - 4.1 tan 0.5 deg), 2.98996
  // m outboard of the tipping line: (R + dy sin 5 deg) / cos 5 deg - z_hub = 0.502219 m (hand
  // calculation to 6 decimals); tail strike 2.588879 tan 15 deg = 0.693688 m; nose share at the
  // aft CG 2.151 / 3.4.
  CHECK(e.outputs.at("gear.rotor_clearance_height_m") == Approx(0.502219).margin(1e-6));
  CHECK(e.outputs.at("gear.tail_strike_height_m") == Approx(0.693688).margin(1e-6));
  CHECK(e.outputs.at("gear.nose_load_fraction_min") == Approx(2.151 / 3.4).epsilon(1e-14));
}

TEST_CASE("the component: infeasible designs are violated constraints", "[gear][component]") {
  SECTION("track width beyond the maximum") {
    nlohmann::json section = wigeon_section();
    section["max_track_width_m"] = 2.0;
    const Evaluated e = evaluate(section);
    CHECK(e.outputs.at("gear.placement_feasible") == 0.0);
    CHECK(e.outputs.at("gear.track_driver") == 3.0);
    CHECK_FALSE(e.holds.at("gear.turnover"));
    CHECK_FALSE(e.holds.at("gear.placement_feasible"));
    CHECK(e.holds.at("gear.max_track_width"));
  }
  SECTION("too little weight on the nose wheels") {
    nlohmann::json section = wigeon_section();
    section["min_nose_load_fraction"] = 0.7;
    const Evaluated e = evaluate(section);
    CHECK_FALSE(e.holds.at("gear.nose_load"));
    CHECK_FALSE(e.holds.at("gear.placement_feasible"));
  }
}

TEST_CASE("bad input is rejected naming the key", "[gear][input]") {
  const auto rejects = [](nlohmann::json section, const std::string& key) {
    INFO(key);
    CHECK_THROWS_WITH(evaluate(section), Catch::Contains(key));
    CHECK_THROWS_AS(evaluate(section), InputError);
  };
  nlohmann::json section = wigeon_section();
  section["nose_wheel_x_m"] = 5.0;
  rejects(section, "nose_wheel_x_m");
  section = wigeon_section();
  section["coupled"]["cg.x_aft_m"] = 4.9;
  rejects(section, "cg.x_aft_m");
  section = wigeon_section();
  section["coupled"]["cg.x_fwd_m"] = 1.2;
  rejects(section, "cg.x_fwd_m");
  section = wigeon_section();
  section["coupled"]["cg.x_fwd_m"] = 2.7;
  rejects(section, "cg.x_fwd_m");
  section = wigeon_section();
  section["fuselage_length_m"] = 4.0;
  rejects(section, "fuselage_length_m");
  for (const char* angle : {"max_turnover_angle_deg", "min_wing_clearance_angle_deg",
                            "min_rotor_clearance_angle_deg", "min_tip_back_angle_deg"}) {
    for (const double value : {0.0, 90.0, -5.0, 95.0}) {
      section = wigeon_section();
      section[angle] = value;
      rejects(section, angle);
    }
  }
  section = wigeon_section();
  section["wing_pivot_y_m"] = -0.1;
  rejects(section, "wing_pivot_y_m");
  section = wigeon_section();
  section["front_rotors"] = nlohmann::json::array();
  rejects(section, "front_rotors");
  section = wigeon_section();
  section["rear_rotors"][1]["y_m"] = "far";
  rejects(section, "rear_rotors/1/y_m");
  section = wigeon_section();
  section["rear_rotors"][2]["y_m"] = -4.1;
  rejects(section, "rear_rotors/2/y_m");
  section = wigeon_section();
  section["rear_rotors"][0]["z_m"] = 1.0;
  rejects(section, "rear_rotors/0/z_m");
  section = wigeon_section();
  section["coupled"]["cg.z_m"] = -0.1;
  rejects(section, "cg.z_m");
}

TEST_CASE("tandem eval landing_gear", "[gear][cli]") {
  const auto ok =
      testing::run_tandem("eval landing_gear " + testing::wigeon::eval_path("landing_gear"));
  CHECK(ok.exit_code == 0);
  CHECK_THAT(ok.out, Catch::Contains("gear.track_width_m"));

  nlohmann::json section = wigeon_section();
  section["max_track_width_m"] = 2.0;
  const auto infeasible =
      testing::run_tandem("eval landing_gear " + testing::write_temp(section.dump()));
  CHECK(infeasible.exit_code == 4);
  CHECK_THAT(infeasible.out, Catch::Contains("gear.placement_feasible"));

  section = wigeon_section();
  section["nose_wheel_x_m"] = 5.0;
  const auto bad = testing::run_tandem("eval landing_gear " + testing::write_temp(section.dump()));
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err + bad.out, Catch::Contains("nose_wheel_x_m"));
}

TEST_CASE("Without wing_pivot_y_m the pivot sits at the fuselage side", "[gear]") {
  // The default y_rot = fuselage width / 2: the Wigeon's 0.69 m (1.38 m fuselage) gives the same
  // gear as the explicit key.
  nlohmann::json section = wigeon_section();
  const Evaluated given = evaluate(section);
  section.erase("wing_pivot_y_m");
  const Evaluated by_width = evaluate(section);
  CHECK(by_width.outputs.at("gear.height_m") == given.outputs.at("gear.height_m"));
  CHECK(by_width.outputs.at("gear.track_width_m") == given.outputs.at("gear.track_width_m"));
}
