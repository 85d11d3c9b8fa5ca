// The hover controllability component (paper section IV): the Wigeon design point, thrust sizing,
// the wing spans and the explicit layout, bad sections, the hexacopter, the rotor positions.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/hover/acai.hpp"
#include "disciplines/hover/hover_component.hpp"
#include "tests/support/hover_fixtures.hpp"

using namespace tandem;
using namespace tandem::hover;
using namespace tandem::testing::hover_fixtures;

namespace {

// The Wigeon section with the other disciplines' values in its "coupled" object (paper
// Table 1, wigeon.md section 1; CG envelope 2.541-2.609 m of the calibrated config).
nlohmann::json wigeon_section() {
  nlohmann::json section = discipline().example;
  section["min_thrust_to_weight"] = 12.0 * kWigeonThrustN / (kWigeonMassKg * kG);
  section["coupled"] = {{"mass.mtom_kg", kWigeonMassKg},   {"cg.hover_x_fwd_m", 2.541},
                        {"cg.hover_x_aft_m", 2.609},       {"wing.front_x_ac_m", 0.5},
                        {"wing.rear_x_ac_m", 6.1},         {"wing.front_span_m", 8.209297},
                        {"wing.rear_span_m", 8.209297},    {"mass.ixx_kg_m2", 8223.42},
                        {"mass.iyy_kg_m2", 17849.35},      {"mass.izz_kg_m2", 32689.13},
                        {"wing.front_z_m", 0.3},           {"wing.rear_z_m", 1.705},
                        {"wing.front_dihedral_deg", -0.5}, {"wing.rear_dihedral_deg", -4.0}};
  return section;
}

struct Evaluated {
  Problem problem;
  std::vector<double> values;
  double operator[](const char* name) const { return values[problem.model->variable(name).start]; }
};

Evaluated evaluate_section(const nlohmann::json& section) {
  const DisciplineEntry entry = discipline();
  Evaluated e{assemble_single(entry, ConfigDocument::from_json(section, "test")), {}};
  e.values = e.problem.start;
  e.problem.model->run(e.values);
  return e;
}

}  // namespace

TEST_CASE("Hover component at the Wigeon design point", "[hover][component]") {
  const Evaluated e = evaluate_section(wigeon_section());
  // Floor = the installed thrust, so 3745 N per rotor (paper Table 1) and the reference mass.
  CHECK(e["hover.max_thrust_per_rotor_n"] == Approx(kWigeonThrustN).epsilon(1e-12));
  CHECK(e["hover.thrust_to_weight"] == Approx(1.642452).epsilon(1e-6));
  CHECK(e["hover.front_rotor_mass_kg"] == Approx(41.883).epsilon(1e-12));
  CHECK(e["hover.rear_rotor_mass_kg"] == Approx(41.883).epsilon(1e-12));
  // Nominal: the worse CG extreme is the forward one (independent Python value above).
  CHECK(e["hover.acai_nominal"] == Approx(699.6643749689274).epsilon(1e-10));
  CHECK(e["hover.worst_single_failure_acai"] == Approx(238.26).margin(0.01));
  CHECK(e["hover.worst_failure_rotor"] == 2.0);  // front inner port; ties go to the lower index
  CHECK(e["hover.worst_failure_cg_x_m"] == 2.541);
  // Every single failure (Fig 26): the smallest is the worst, and a rotor's mirror image across
  // the symmetry plane (front 0-5 and rear 6-11, y from port to starboard) fails alike.
  const auto by_rotor =
      e.values.begin() +
      static_cast<long>(e.problem.model->variable("hover.single_failure_acai").start);
  // (Mirror-image ties agree to rounding; the worst case keeps the first found.)
  CHECK(*std::min_element(by_rotor, by_rotor + 12) ==
        Approx(e["hover.worst_single_failure_acai"]).epsilon(1e-12));
  CHECK(by_rotor[2] == e["hover.worst_single_failure_acai"]);
  for (int i = 0; i < 6; ++i) {
    CHECK(by_rotor[i] == Approx(by_rotor[5 - i]).epsilon(1e-12));
    CHECK(by_rotor[6 + i] == Approx(by_rotor[11 - i]).epsilon(1e-12));
    CHECK(by_rotor[i] < e["hover.acai_nominal"]);
  }
  CHECK(e["hover.controllability_rank"] == 8.0);
  CHECK(e["hover.controllable"] == 1.0);
  // The controllability requirement alone is lower than the installed thrust (threshold 1).
  CHECK(e["hover.required_thrust_to_weight"] < e["hover.thrust_to_weight"]);
  CHECK(e["hover.required_thrust_to_weight"] > 1.0);
  const auto ys =
      e.values.begin() + static_cast<long>(e.problem.model->variable("hover.rotor_y_m").start);
  CHECK(ys[0] == Approx(-4.1).epsilon(1e-12));
  CHECK(ys[11] == Approx(4.1).epsilon(1e-12));
  const auto constraints = e.problem.model->evaluate_constraints(e.values);
  REQUIRE(constraints.size() == 1);
  CHECK(constraints[0].holds);
  CHECK(constraints[0].margin == Approx(238.26 - 1.0).margin(0.01));
}

TEST_CASE("Hover component sizes the thrust when the floor is low", "[hover][component]") {
  nlohmann::json section = wigeon_section();
  section["min_thrust_to_weight"] = 1.0;
  section["acai_threshold"] = 100.0;
  const Evaluated e = evaluate_section(section);
  CHECK(e["hover.max_thrust_per_rotor_n"] == Approx(3491.049361867507).epsilon(1e-9));
  CHECK(e["hover.worst_single_failure_acai"] == Approx(100.0).epsilon(1e-9));
  CHECK(e["hover.thrust_to_weight"] == Approx(e["hover.required_thrust_to_weight"]));
  CHECK(e["hover.front_rotor_mass_kg"] ==
        Approx(41.883 * 3491.049361867507 / 3745.0).epsilon(1e-9));
  SECTION("a ceiling below the requirement: the constraint is violated, not an error") {
    section["max_thrust_to_weight"] = 1.5;
    const Evaluated capped = evaluate_section(section);
    CHECK(capped["hover.thrust_to_weight"] == 1.5);
    CHECK(capped["hover.required_thrust_to_weight"] == 1.5);
    const auto constraints = capped.problem.model->evaluate_constraints(capped.values);
    CHECK_FALSE(constraints[0].holds);
    CHECK(constraints[0].margin < 0.0);
  }
  SECTION("pairs of failures are reported when asked for, and size the thrust") {
    section["failures"] = "single_and_pairs";
    const Evaluated p = evaluate_section(section);
    CHECK(p["hover.worst_pair_failure_acai"] == Approx(100.0).epsilon(1e-9));
    CHECK(p["hover.worst_single_failure_acai"] > 100.0);
    CHECK(p["hover.max_thrust_per_rotor_n"] > 3491.05);
  }
}

TEST_CASE("Hover component follows the wing spans and the explicit layout", "[hover][component]") {
  nlohmann::json section = wigeon_section();
  section["coupled"]["wing.front_span_m"] = 7.0;
  const Evaluated e = evaluate_section(section);
  const auto ys =
      e.values.begin() + static_cast<long>(e.problem.model->variable("hover.rotor_y_m").start);
  CHECK(ys[0] == Approx(-(3.5 - 0.0046485)).epsilon(1e-12));
  CHECK(ys[6] == Approx(-4.1).epsilon(1e-12));
  SECTION("a span too short for the inner rotor is an analysis error naming the wing") {
    section["coupled"]["wing.front_span_m"] = 1.5;
    CHECK_THROWS_WITH(evaluate_section(section), Catch::Contains("front wing"));
  }
  SECTION("an explicit list of the same rotors gives the same result") {
    nlohmann::json list = wigeon_section();
    for (const char* key :
         {"front_rotors_per_half_wing", "rear_rotors_per_half_wing", "spin", "inner_y_m",
          "tip_inset_m", "rotor_forward_offset_m", "rotor_up_offset_m", "tilt_deg"}) {
      list.erase(key);
    }
    list["coupled"].erase("wing.front_x_ac_m");
    list["coupled"].erase("wing.rear_x_ac_m");
    list["coupled"].erase("wing.front_span_m");
    list["coupled"].erase("wing.rear_span_m");
    for (const char* key :
         {"wing.front_z_m", "wing.rear_z_m", "wing.front_dihedral_deg", "wing.rear_dihedral_deg"}) {
      list["coupled"].erase(key);
    }
    list["layout"] = "explicit";
    list["rotors"] = nlohmann::json::array();
    for (const auto& r : wigeon_rotors()) {
      list["rotors"].push_back({{"x_m", r.x_m}, {"y_m", r.y_m}, {"spin", r.spin}});
    }
    const Evaluated x = evaluate_section(list);
    CHECK(x["hover.acai_nominal"] == Approx(699.6643749689274).epsilon(1e-10));
  }
}

TEST_CASE("Hover component rejects bad sections", "[hover][component][errors]") {
  nlohmann::json section = wigeon_section();
  SECTION("unknown layout") {
    section["layout"] = "quad";
    CHECK_THROWS_WITH(evaluate_section(section), Catch::Contains("/layout"));
  }
  SECTION("too many rotors per half wing") {
    section["front_rotors_per_half_wing"] = 9;
    CHECK_THROWS_WITH(evaluate_section(section), Catch::Contains("/front_rotors_per_half_wing"));
  }
  SECTION("negative threshold") {
    section["acai_threshold"] = -1.0;
    CHECK_THROWS_WITH(evaluate_section(section), Catch::Contains("/acai_threshold"));
  }
  SECTION("missing k_mu") {
    section.erase("torque_coefficient_m");
    CHECK_THROWS_WITH(evaluate_section(section), Catch::Contains("/torque_coefficient_m"));
  }
  SECTION("floor above ceiling") {
    section["min_thrust_to_weight"] = 5.0;
    CHECK_THROWS_AS(evaluate_section(section), AnalysisError);
  }
  SECTION("explicit rotor with a bad spin") {
    section = {{"layout", "explicit"},
               {"torque_coefficient_m", 0.1},
               {"acai_threshold", 1.0},
               {"rotor_group_reference_mass_kg", 41.883},
               {"rotor_group_reference_thrust_n", 3745.0},
               {"rotors",
                {{{"x_m", 0}, {"y_m", 1}, {"spin", 1}},
                 {{"x_m", 0}, {"y_m", -1}, {"spin", -1}},
                 {{"x_m", 1}, {"y_m", 0}, {"spin", 0}},
                 {{"x_m", -1}, {"y_m", 0}, {"spin", -1}}}}};
    CHECK_THROWS_WITH(evaluate_section(section), Catch::Contains("/rotors/2/spin"));
  }
}

TEST_CASE("The component reports the hexacopter's ACAI, rank and every single failure",
          "[hover][eval]") {
  const Evaluated e = evaluate_section(hexacopter_section());
  CHECK(e["hover.max_thrust_per_rotor_n"] == Approx(6.125).epsilon(1e-14));
  CHECK(e["hover.acai_nominal"] == Approx(1.4861).margin(5e-5));  // Du et al. 2015
  CHECK(e["hover.controllable"] == 1.0);
  CHECK(e["hover.controllability_rank"] == kControllableRank);
  const auto& singles = e.problem.model->variable("hover.single_failure_acai");
  REQUIRE(singles.spec.size == 6);
  // Du et al.: the hexacopter is not controllable after any single failure (ACAI 0).
  for (std::size_t k = 0; k < 6; ++k)
    CHECK(e.values[singles.start + k] == Approx(0.0).margin(1e-12));
  CHECK(e["hover.worst_single_failure_acai"] == Approx(0.0).margin(1e-12));
}

TEST_CASE("The hover layout owns every rotor's position in hover and in cruise",
          "[hover][component]") {
  // The Wigeon's tilt wing (configs/wigeon.json): hubs 0.516287 m ahead of the aerodynamic centre
  // in cruise (the design code's x_ac - MAC/4 - 0.2 m), turned 90 deg up for hover.
  nlohmann::json section = wigeon_section();
  section["rotor_forward_offset_m"] = 0.516287;
  const Evaluated e = evaluate_section(section);
  // Outermost front starboard rotor: y = 4.1 m on a -0.5 deg dihedral line from z = 0.3 m.
  const double pivot_z = 0.3 + 4.1 * std::tan(-0.5 * std::numbers::pi / 180.0);
  CHECK(e["hover.rotor.front_starboard_3.y_m"] == Approx(4.1).epsilon(1e-12));
  CHECK(e["hover.rotor.front_starboard_3.x_m"] == Approx(0.5).epsilon(1e-15));
  CHECK(e["hover.rotor.front_starboard_3.z_m"] == Approx(pivot_z + 0.516287).epsilon(1e-12));
  CHECK(e["hover.rotor.front_starboard_3.cruise_x_m"] == Approx(0.5 - 0.516287).epsilon(1e-12));
  CHECK(e["hover.rotor.front_starboard_3.cruise_z_m"] == Approx(pivot_z).epsilon(1e-12));
  CHECK(e["hover.rotor.rear_port_1.y_m"] == Approx(-1.0).epsilon(1e-12));
  CHECK(e["hover.rotor.rear_port_1.cruise_x_m"] == Approx(6.1 - 0.516287).epsilon(1e-12));
  // The ACAI sees the hover positions, which are the paper's (x_ac): unchanged by the offset.
  CHECK(e["hover.acai_nominal"] == Approx(699.6643749689274).epsilon(1e-10));
  // The vectors hold the same numbers in layout order (index 5: front starboard outermost).
  const auto cruise_x =
      e.values.begin() +
      static_cast<long>(e.problem.model->variable("hover.rotor_cruise_x_m").start);
  CHECK(cruise_x[5] == e["hover.rotor.front_starboard_3.cruise_x_m"]);
}
