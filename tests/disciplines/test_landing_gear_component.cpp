// The landing-gear component (paper VI): the Wigeon eval example, infeasible designs, bad input,
// `tandem eval landing_gear` and the default wing pivot; skids (our extension): a case checked
// by hand, the wheel criteria that do not apply, and bad input.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "core/constraint.hpp"
#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/gear/gear_component.hpp"
#include "disciplines/gear/gear_placement.hpp"
#include "tests/support/config_doc_tables.hpp"
#include "tests/support/gear_fixtures.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::gear;
using tandem::testing::gear_fixtures::kDeg;

namespace {

struct Evaluated {
  std::map<std::string, double> outputs;
  std::map<std::string, bool> holds;
  std::map<std::string, ConstraintResult> constraints;
};

Evaluated evaluate(const nlohmann::json& section) {
  const Problem problem = assemble_single(discipline(), ConfigDocument::from_json(section, "test"));
  std::vector<double> values = problem.start;
  problem.model->run(values);
  Evaluated result;
  for (const auto& variable : problem.model->variables()) {
    result.outputs[variable.spec.name] = values[variable.start];
  }
  for (const auto& c : problem.model->evaluate_constraints(values)) {
    result.holds[c.name] = c.holds;
    result.constraints[c.name] = c;
  }
  return result;
}

nlohmann::json wigeon_section() { return testing::wigeon::eval_example("landing_gear"); }

// A skid gear simple enough to check by hand. Angles at their defaults: turn-over 55 deg, wing
// and rotor clearance 5 deg, tip-back and tip-forward 15 deg, wing extra clearance 0.1 m.
nlohmann::json skid_section() {
  return {{"type", "skids"},
          {"skid_front_x_m", 1.0},
          {"skid_rear_x_m", 4.0},
          {"max_track_width_m", 3.0},
          {"fuselage_width_m", 1.0},
          {"fuselage_length_m", 6.0},
          {"tail_strike_z_m", 0.3},
          {"wing_pivot_y_m", 0.5},
          {"wing_chord_behind_pivot_fraction", 0.5},
          {"rotor_radius_m", 0.6},
          {"front_rotors", {{{"y_m", 1.5}}}},
          {"rear_rotors", {{{"y_m", 1.5}}}},
          {"mtom_fraction", 0.02},
          {"coupled",
           {{"cg.x_fwd_m", 2.0},
            {"cg.x_aft_m", 2.5},
            {"cg.z_m", 0.6},
            {"mass.mtom_kg", 700.0},
            {"wing.front_root_chord_m", 0.8},
            {"wing.front_z_m", 0.3},
            {"wing.rear_z_m", 1.5},
            {"wing.front_dihedral_deg", 0.0},
            {"wing.rear_dihedral_deg", 0.0},
            {"wing.front_x_ac_m", 0.5},
            {"wing.rear_x_ac_m", 5.0}}}};
}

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

TEST_CASE("skids: a placement checked by hand", "[gear][skids]") {
  // By hand (s = sin 5 deg, c = cos 5 deg, t = tan 5 deg, T = tan 55 deg):
  // - the rotor disc (hub z 0.3 m, y 1.5 m, R 0.6 m) rolls 5 deg about the starboard skid,
  //   w = half track; outboard of the skid it needs h = (R + (1.5 - w) s) / c - 0.3;
  // - turn-over about the skid (Eq 83 with d = w): w = (z_cg + h) / T, z_cg = 0.6 m.
  //   Together, linear: h = (A - 0.6 t / T) / (1 + t / T) with A = (0.6 + 1.5 s) / c - 0.3
  //   = 0.4335249; h = 0.3738656709 m, w = 0.6819080840 m, track 1.363816168 m, the disc 0.818 m
  //   outboard of the skid (so the rolled attitude governs), skid 0.1819080840 m outboard of the
  //   fuselage side (0.5 m).
  // - the others need less: rotated wing, lowest point 0.3 - 0.1 - 0.5 x 0.8 = -0.2 m, inboard
  //   of the skid: h >= 0.2 m; tail strike (6 - 4) tan 15 deg - 0.3 = 0.2358983849 m.
  // - tip-back about the rear end (x 4): atan((h + 0.3) / 2) = 0.3249866005 rad (18.62 deg), the
  //   required CG angle (larger than 15 deg); CG angle atan((4 - 2.5) / (0.6 + h)) =
  //   0.9949529028 rad; tip-forward about the front end (x 1): atan((2 - 1) / (0.6 + h)) =
  //   0.7986375659 rad against 15 deg = 0.2617993878 rad.
  // - mass 0.02 x 700 = 14 kg at mid-contact x = 2.5 m, z = -h / 2.
  // The hand values are rounded to 10 significant digits, so they are compared at 1e-9
  // relative; the solve itself is a double-precision root (test_landing_gear.cpp).
  constexpr double kHand = 1e-9;
  const Evaluated e = evaluate(skid_section());
  const auto& out = e.outputs;
  CHECK(out.at("gear.height_m") == Approx(0.3738656709).epsilon(kHand));
  CHECK(out.at("gear.track_width_m") == Approx(1.363816168).epsilon(kHand));
  CHECK(out.at("gear.outboard_m") == Approx(0.1819080840).epsilon(kHand));
  CHECK(out.at("gear.height_driver") == 2.0);  // rotor clearance
  CHECK(out.at("gear.track_driver") == 1.0);   // turn-over
  CHECK(out.at("gear.turnover_angle_rad") == Approx(55.0 * kDeg).epsilon(1e-14));
  CHECK(out.at("gear.wing_clearance_height_m") == Approx(0.2).epsilon(1e-14));
  CHECK(out.at("gear.tail_strike_height_m") == Approx(0.2358983849).epsilon(kHand));
  CHECK(out.at("gear.tip_back_angle_rad") == Approx(0.3249866005).epsilon(kHand));
  CHECK(out.at("gear.required_cg_angle_rad") == Approx(0.3249866005).epsilon(kHand));
  CHECK(out.at("gear.cg_angle_from_vertical_rad") == Approx(0.9949529028).epsilon(kHand));
  CHECK(out.at("gear.front_cg_angle_from_vertical_rad") == Approx(0.7986375659).epsilon(kHand));
  CHECK(out.at("gear.required_front_cg_angle_rad") == Approx(0.2617993878).epsilon(kHand));
  CHECK(out.at("gear.mass_kg") == Approx(14.0).epsilon(1e-15));
  CHECK(out.at("gear.x_m") == 2.5);
  CHECK(out.at("gear.z_m") == -0.5 * out.at("gear.height_m"));
  CHECK(out.at("gear.placement_feasible") == 1.0);

  // Every skid criterion is a constraint; the two that size the gear hold with margin 0.
  for (const char* name :
       {"gear.turnover", "gear.wing_clearance", "gear.rotor_clearance", "gear.tail_strike",
        "gear.tip_back", "gear.tip_forward", "gear.max_track_width", "gear.placement_feasible"}) {
    INFO(name);
    REQUIRE(e.constraints.contains(name));
    CHECK(e.constraints.at(name).holds);
  }
  CHECK(e.constraints.at("gear.turnover").margin == 0.0);
  CHECK(e.constraints.at("gear.rotor_clearance").margin == 0.0);
  CHECK(e.constraints.at("gear.tip_forward").margin ==
        Approx(0.7986375659 - 0.2617993878).epsilon(kHand));
  CHECK(e.constraints.at("gear.max_track_width").margin ==
        Approx(3.0 - 1.363816168).epsilon(kHand));
}

TEST_CASE("skids: the wheel criteria that do not apply are neither computed nor constrained",
          "[gear][skids]") {
  const Evaluated e = evaluate(skid_section());
  for (const char* name :
       {"gear.nose_load_fraction_min", "gear.nose_load_fraction_max", "gear.main_load_fraction_min",
        "gear.nose_track_width_m", "gear.widest_track_width_m", "gear.nose_outboard_m",
        "gear.nose_mass_kg", "gear.main_mass_kg", "gear.nose_x_m", "gear.main_x_m",
        "gear.min_nose_load_fraction", "gear.min_main_load_fraction", "gear.nose_track_ratio",
        "gear.nose_mass_fraction"}) {
    INFO(name);
    CHECK_FALSE(e.outputs.contains(name));
  }
  CHECK_FALSE(e.constraints.contains("gear.nose_load"));
  CHECK_FALSE(e.constraints.contains("gear.main_load"));
  // The component's description names them.
  const Problem problem =
      assemble_single(discipline(), ConfigDocument::from_json(skid_section(), "test"));
  const std::string description = problem.model->components().front()->description();
  CHECK_THAT(description,
             Catch::Contains("not applicable to skids") && Catch::Contains("load fractions"));
}

TEST_CASE("skids: bad input names the key, the value, the unit and the range", "[gear][skids]") {
  const auto message = [](const nlohmann::json& section) {
    return testing::error_of([&] { (void)evaluate(section); });
  };
  nlohmann::json section = skid_section();
  section["skid_front_x_m"] = 4.5;
  CHECK_THAT(message(section),
             Catch::Contains("skid_front_x_m") &&
                 Catch::Contains("skid_front_x_m = 4.5 m: the front end of the skid contact must "
                                 "lie ahead of its rear end (skid_rear_x_m = 4 m), allowed (-inf, "
                                 "4 m)"));

  section = skid_section();
  section["fuselage_length_m"] = 3.5;
  CHECK_THAT(message(section), Catch::Contains("fuselage_length_m = 3.5 m: the fuselage must end "
                                               "behind the rear end of the skids (skid_rear_x_m = "
                                               "4 m), allowed (4 m, inf)"));

  section = skid_section();
  section["coupled"]["cg.x_fwd_m"] = 0.9;
  CHECK_THAT(message(section),
             Catch::Contains("cg.x_fwd_m = 0.9 m lies outside the skid contact: the CG envelope "
                             "must lie between the front and rear ends of the skid contact, "
                             "allowed (1 m, 4 m)"));

  section = skid_section();
  section["min_tip_forward_angle_deg"] = 95.0;
  CHECK_THAT(message(section), Catch::Contains("min_tip_forward_angle_deg") &&
                                   Catch::Contains("95") && Catch::Contains("deg") &&
                                   Catch::Contains("(0, 90)"));

  section = skid_section();
  section["nose_wheel_x_m"] = 1.0;
  CHECK_THAT(message(section),
             Catch::Contains("/nose_wheel_x_m") &&
                 Catch::Contains("nose_wheel_x_m describes wheels, but type is \"skids\": not "
                                 "applicable to skids"));
  section = skid_section();
  section["min_nose_load_fraction"] = 0.08;
  CHECK_THAT(message(section), Catch::Contains("min_nose_load_fraction describes wheels"));

  section = skid_section();
  section["type"] = "sled";
  CHECK_THAT(message(section),
             Catch::Contains("type") && Catch::Contains("sled") && Catch::Contains("skids"));

  // A skid key on a wheeled gear.
  section = skid_section();
  section.erase("type");
  CHECK_THAT(message(section),
             Catch::Contains("skid_front_x_m applies to \"type\": \"skids\" only"));
}

TEST_CASE("skids: docs/config.md documents every skid key with its default and range",
          "[gear][skids][docs]") {
  // test_config_docs checks the Wigeon's (wheeled) gear; this checks the keys of the skids.
  std::map<std::string, std::string> prose;
  const auto& rows = testing::doc_sections(prose)["landing_gear"];
  const Problem problem =
      assemble_single(discipline(), ConfigDocument::from_json(skid_section(), "test"));
  std::size_t checked = 0;
  for (const auto& spec : problem.model->components().front()->inputs()) {
    if (spec.config_key.empty()) continue;
    const std::string key = spec.config_key.substr(0, spec.config_key.find('/'));
    INFO(key);
    const testing::DocRow* row = testing::find_row(rows, key);
    REQUIRE(row != nullptr);
    ++checked;
    const auto documented_default = testing::leading_number(testing::cell(*row, {"default"}));
    if (spec.default_value && documented_default) {
      CHECK(testing::same_number(*documented_default, *spec.default_value));
    }
    CHECK(spec.default_value.has_value() == documented_default.has_value());
    const auto range = testing::documented_range(testing::cell(*row, {"allowed"}));
    if (range) CHECK(testing::same_bounds(*range, spec.bounds));
  }
  CHECK(checked >= 3);
  CHECK(testing::find_row(rows, "type") != nullptr);
}
