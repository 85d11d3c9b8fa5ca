// Mass build-up discipline (paper section II), with the CG excursion after it where a test reads
// the CG (tests/disciplines/test_cg_excursion.cpp has that discipline's own tests).
#include <catch2/catch.hpp>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/mass/cg_excursion_component.hpp"
#include "disciplines/mass/mass_component.hpp"
#include "disciplines/mass/mass_properties.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::mass;

namespace {

// A converged mass-only problem from a config text.
struct Solved {
  Problem problem;
  RunResult run;
  double operator[](const char* name) const {
    return run.values[problem.model->variable(name).start];
  }
};

Solved solve_config(const std::string& text) {
  Registry registry;
  registry.add(mass_discipline());
  registry.add(cg_excursion_discipline());
  Problem problem = assemble_problem(registry, ConfigDocument::parse(text, "test"));
  RunResult run = converge(problem, problem.start);
  return {std::move(problem), std::move(run)};
}

Solved solve_file(const std::string& relative) {
  return solve_config(tandem::testing::read_file(tandem::testing::source_path(relative)));
}

// Two empty items, a battery, a pilot, two passenger rows and luggage: every number below is
// computed by hand.
const char* kSmallAircraft = R"({
  "mass": {
    "items": [
      {"name": "structure", "category": "empty", "mass_kg": 600, "x_m": 3, "y_m": 0, "z_m": 1},
      {"name": "wing", "category": "empty", "mass_kg": 200, "x_m": 5, "y_m": 0, "z_m": 2,
       "ixx_kg_m2": 100},
      {"name": "battery", "category": "battery", "mass_kg": 200, "x_m": 2, "y_m": 0, "z_m": 0.5},
      {"name": "pilot", "category": "pilot", "mass_kg": 100, "x_m": 1, "y_m": 0, "z_m": 1},
      {"name": "p1", "category": "passenger", "row": 1, "mass_kg": 100, "x_m": 2, "y_m": 0.5, "z_m": 1},
      {"name": "p2", "category": "passenger", "row": 2, "mass_kg": 100, "x_m": 4, "y_m": -0.5, "z_m": 1},
      {"name": "bags", "category": "luggage", "mass_kg": 50, "x_m": 6, "y_m": 0, "z_m": 0.5}
    ]
  },
  "cg_excursion": {}
})";

}  // namespace

TEST_CASE("Point-mass relations by hand", "[mass]") {
  const PointMass a{.mass_kg = 2.0, .x_m = 1.0, .y_m = 0.0, .z_m = 0.0};
  const PointMass b{.mass_kg = 1.0, .x_m = 4.0, .y_m = 3.0, .z_m = 1.0, .izz_kg_m2 = 5.0};
  const std::vector<PointMass> items{a, b};
  const MassState c = combine(items);
  CHECK(c.mass_kg == Approx(3.0));
  CHECK(c.x_m == Approx(2.0));
  CHECK(c.y_m == Approx(1.0));
  CHECK(c.z_m == Approx(1.0 / 3.0));
  const Inertia i = inertia_about(items, c);
  // Ixx = 2 (1 + 1/9) + 1 (4 + 4/9); Izz = 2 (1 + 1) + 1 (4 + 4) + 5; Ixz = 2 (-1)(-1/3) + 1
  // (2)(2/3)
  CHECK(i.ixx_kg_m2 == Approx(2.0 * (1.0 + 1.0 / 9.0) + (4.0 + 4.0 / 9.0)));
  CHECK(i.izz_kg_m2 == Approx(4.0 + 8.0 + 5.0));
  CHECK(i.ixz_kg_m2 == Approx(2.0 / 3.0 + 4.0 / 3.0));
  const MassState added = add(MassState{.mass_kg = 2.0, .x_m = 1.0}, b);
  CHECK(added.x_m == Approx(2.0));
  CHECK(total_mass_with_fractions(96.0, 0.04) == Approx(100.0));
}

TEST_CASE("Loading diagram and envelope of a small aircraft, by hand", "[mass]") {
  const Solved s = solve_config(kSmallAircraft);
  REQUIRE(s.run.solve.converged());
  CHECK(s["mass.oem_kg"] == Approx(800.0));
  CHECK(s["cg.x_oem_m"] == Approx((1800.0 + 1000.0) / 800.0));  // 3.5
  CHECK(s["mass.mtom_kg"] == Approx(1350.0));
  CHECK(s["mass.payload_kg"] == Approx(350.0));
  // Base (OEM + battery): 1000 kg at x = (1800 + 1000 + 400)/1000 = 3.2. Luggage: 1050 kg,
  // x = 3500/1050. Pilot: 1150 kg, 3600/1150. Front to back: row 1 (x 2): 1250 kg, 3800/1250;
  // row 2 (x 4): 1350 kg, 4200/1350. Back to front: row 2: 1250 kg, 4000/1250; row 1: 4200/1350.
  const auto& model = *s.problem.model;
  const auto diagram = [&](const char* name) {
    const auto& info = model.variable(name);
    return std::vector<double>(
        s.run.values.begin() + static_cast<long>(info.start),
        s.run.values.begin() + static_cast<long>(info.start + info.spec.size));
  };
  const auto ftb = diagram("cg.loading.front_to_back.x_m");
  REQUIRE(ftb.size() == 5);
  CHECK(ftb[0] == Approx(3.2));
  CHECK(ftb[1] == Approx(3500.0 / 1050.0));
  CHECK(ftb[2] == Approx(3600.0 / 1150.0));
  CHECK(ftb[3] == Approx(3800.0 / 1250.0));
  CHECK(ftb[4] == Approx(4200.0 / 1350.0));
  const auto btf = diagram("cg.loading.back_to_front.x_m");
  CHECK(btf[3] == Approx(4000.0 / 1250.0));
  CHECK(diagram("cg.loading.back_to_front.mass_kg")[4] == Approx(1350.0));
  // Envelope over the states after each step (the base state is not a flight state): forward
  // after row 1 front to back, aft after the luggage.
  CHECK(s["cg.x_fwd_m"] == Approx(3800.0 / 1250.0));
  CHECK(s["cg.x_aft_m"] == Approx(3500.0 / 1050.0));
  // Highest CG: base z = (600 + 400 + 100)/1000 = 1.1 is not a flight state; after luggage
  // (1100 + 25)/1050 = 1.0714 is the highest of the loaded states.
  CHECK(s["cg.z_m"] == Approx(1125.0 / 1050.0));
  // Inertia at MTOM (1350 kg, y 0, z 1425/1350): the point-mass sum about the CG, sum m (y^2 +
  // z^2) - M z_cg^2 = (50 + 1762.5) - 1425^2/1350 = 308.333 kg m2, plus the wing's own 100.
  CHECK(s["mass.ixx_kg_m2"] == Approx(1225.0 / 3.0).epsilon(1e-12));
}

TEST_CASE("CG margin widens the envelope on both sides", "[mass]") {
  std::string text = kSmallAircraft;
  text.insert(text.rfind("{}") + 1, R"("cg_margin_m": 0.05)");
  const Solved s = solve_config(text);
  CHECK(s["cg.x_fwd_m"] == Approx(3800.0 / 1250.0 - 0.05));
  CHECK(s["cg.x_aft_m"] == Approx(3500.0 / 1050.0 + 0.05));
}

TEST_CASE("Wigeon reference masses and design-code CG envelope", "[mass][wigeon]") {
  // wigeon.md section 1: the design-code positions add up to OEM about 1423 kg and MTOM about
  // 2784 kg (paper Table 1: 1428.9 / 2790.1 kg) and give a loading envelope of 2.162-2.395 m,
  // 2.112 m with nothing loaded. Tolerance 5e-4: the reference quotes 3-4 digits.
  const Solved s = solve_file("tests/data/wigeon_mass_design_code.json");
  REQUIRE(s.run.solve.converged());
  CHECK(s["mass.oem_kg"] == Approx(1423.0).epsilon(5e-4));
  CHECK(s["mass.mtom_kg"] == Approx(2784.0).epsilon(5e-4));
  CHECK(s["cg.x_fwd_m"] == Approx(2.162).epsilon(5e-4));
  CHECK(s["cg.x_aft_m"] == Approx(2.395).epsilon(5e-4));
  const auto& info = s.problem.model->variable("cg.loading.front_to_back.x_m");
  CHECK(s.run.values[info.start] == Approx(2.112).epsilon(5e-4));
  // Pinned at full precision (our value; the gear is 4 % of MTOM in closed form).
  CHECK(s["mass.mtom_kg"] == Approx(2784.1729166667).epsilon(1e-10));
}

TEST_CASE("Wigeon calibrated config reproduces the paper's CG envelope", "[mass][wigeon]") {
  // Paper section II: a 7 cm range; wigeon.md section 1 calibration gives 2.541-2.609 m.
  // Tolerance 5e-4 (3-4 digits quoted). The reference also quotes an MTOM CG of 2.609 m; our sum of
  // its masses gives 2.6053 m at MTOM, 2.6090 m being the back-row-first state (pinned, ours).
  const Solved s = solve_file("tests/data/wigeon_mass_calibrated.json");
  REQUIRE(s.run.solve.converged());
  CHECK(s["cg.x_fwd_m"] == Approx(tandem::testing::wigeon::kCgFwd_m).epsilon(5e-4));
  CHECK(s["cg.x_aft_m"] == Approx(tandem::testing::wigeon::kCgAft_m).epsilon(5e-4));
  CHECK(s["cg.x_mtom_m"] == Approx(2.6052708407).epsilon(1e-9));
  CHECK(s["cg.x_aft_m"] - s["cg.x_fwd_m"] == Approx(0.068).epsilon(0.05));
  CHECK(s["mass.oem_kg"] == Approx(1423.0).epsilon(5e-4));
}

TEST_CASE("Bad mass input is rejected with the key named", "[mass][bad_input]") {
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      (void)solve_config(text);
    } catch (const InputError& error) {
      return error.what();
    }
    return "no error";
  };
  CHECK_THAT(error_of(R"({"mass": {"items": []}})"),
             Catch::Contains("/mass/items") && Catch::Contains("at least 1 element"));
  CHECK_THAT(error_of(R"({"mass": {"items": [{"name": "a", "category": "empty", "mass_kg": -5,
             "x_m": 1, "y_m": 0, "z_m": 0}]}})"),
             Catch::Contains("/mass/items/0/mass_kg") && Catch::Contains("-5 kg") &&
                 Catch::Contains("[0, inf)"));
  CHECK_THAT(error_of(R"({"mass": {"items": [{"name": "a", "category": "empty", "mass_kg": "NaN",
             "x_m": 1, "y_m": 0, "z_m": 0}]}})"),
             Catch::Contains("/mass/items/0/mass_kg") && Catch::Contains("not a finite number"));
  CHECK_THAT(error_of(R"({"mass": {"items": [{"name": "a", "category": "empty", "mass_kg": 5,
             "x_m": 1, "y_m": 0}]}})"),
             Catch::Contains("/mass/items/0/z_m") && Catch::Contains("missing required key"));
  CHECK_THAT(error_of(R"({"mass": {"items": [{"name": "a", "category": "empty", "mass_kg": 5,
             "x_m": "far", "y_m": 0, "z_m": 0}]}})"),
             Catch::Contains("/mass/items/0/x_m") && Catch::Contains("expected a number"));
  CHECK_THAT(error_of(R"({"mass": {"items": [{"name": "a", "category": "empty", "mass_kgs": 5,
             "x_m": 1, "y_m": 0, "z_m": 0}]}})"),
             Catch::Contains("exactly one of mass_kg"));
  CHECK_THAT(error_of(R"({"mass": {"items": [{"name": "a", "category": "empty", "mass_kg": 5,
             "x_m": 1, "y_m": 0, "z_m": 0, "colour": "red"}]}})"),
             Catch::Contains("/mass/items/0/colour") && Catch::Contains("unknown key"));
  CHECK_THAT(error_of(R"({"mass": {"items": [{"name": "a", "category": "cargo", "mass_kg": 5,
             "x_m": 1, "y_m": 0, "z_m": 0}]}})"),
             Catch::Contains("/mass/items/0/category") && Catch::Contains("not one of"));
  CHECK_THAT(error_of(R"({"mass": {"items": [{"name": "a", "category": "empty", "mass_kg": 5,
             "x_m": 1, "y_m": 0, "z_m": 0}, {"name": "a", "category": "empty", "mass_kg": 5,
             "x_m": 1, "y_m": 0, "z_m": 0}]}})"),
             Catch::Contains("/mass/items/1/name") && Catch::Contains("used twice"));
  CHECK_THAT(error_of(R"({"mass": {"items": [{"name": "a", "category": "empty", "mass_kg": 5,
             "x_m": 1, "y_m": 0, "z_m": 0}], "cg_margin_m": 0.1}})"),
             Catch::Contains("/mass/cg_margin_m") &&
                 Catch::Contains("belongs to the \"cg_excursion\" section"));
  CHECK_THAT(error_of(R"({"mass": {"items": [{"name": "a", "category": "empty", "mass_kg": 5,
             "x_m": 1, "y_m": 0, "z_m": 0}], "loading_order": ["pilot"]}})"),
             Catch::Contains("/mass/loading_order") &&
                 Catch::Contains("belongs to the \"cg_excursion\" section"));
}

TEST_CASE("Mass fractions that reach 1 are an analysis failure, not garbage", "[mass]") {
  const Solved s = solve_config(R"({"mass": {"items": [
      {"name": "a", "category": "empty", "mass_kg": 5, "x_m": 1, "y_m": 0, "z_m": 0},
      {"name": "b", "category": "empty", "mtom_fraction": 0.6, "x_m": 1, "y_m": 0, "z_m": 0},
      {"name": "c", "category": "empty", "mtom_fraction": 0.5, "x_m": 1, "y_m": 0, "z_m": 0}]}})");
  CHECK(s.run.solve.status == SolveStatus::analysis_failed);
  CHECK_THAT(s.run.solve.message, Catch::Contains("add up to 1 or more"));
}

TEST_CASE("tandem eval mass and converge from the command line", "[mass][cli]") {
  using tandem::testing::run_tandem;
  using tandem::testing::write_temp;
  const std::string section = R"({"items": [
      {"name": "a", "category": "empty", "mass_kg": 10, "x_m": 1, "y_m": 0, "z_m": 0},
      {"name": "b", "category": "pilot", "mass_kg": 10, "x_m": 3, "y_m": 0, "z_m": 0},
      {"name": "c", "category": "empty", "mass_kg": 20, "x_m": 2, "y_m": 0, "z_m": 0,
       "cruise_x_m": 1}]})";
  const auto eval = run_tandem("eval mass " + write_temp(section));
  REQUIRE(eval.exit_code == 0);
  const auto json = nlohmann::json::parse(eval.out);
  CHECK(json["outputs"]["mass.mtom_kg"].get<double>() == Approx(40.0));
  // The item list with positions, in the order of the items.
  CHECK(json["outputs"]["mass.items.mass_kg"] == nlohmann::json{10.0, 10.0, 20.0});
  CHECK(json["outputs"]["mass.items.hover_x_m"] == nlohmann::json{1.0, 3.0, 2.0});
  CHECK(json["outputs"]["mass.items.cruise_x_m"] == nlohmann::json{1.0, 3.0, 1.0});
  CHECK_FALSE(json["outputs"].contains("cg.x_aft_m"));  // the CG excursion's, not the mass's

  const auto converged = run_tandem(
      "converge " + tandem::testing::source_path("tests/data/wigeon_mass_design_code.json"));
  CHECK(converged.exit_code == 0);
  // The summary's key outputs, to its 4 significant digits (README: the terminal summary): the
  // reference's design-code envelope and MTOM of "Wigeon reference masses" above.
  CHECK_THAT(converged.out, Catch::Contains("mass.mtom_kg 2784") &&
                                Catch::Contains("cg.x_fwd_m 2.162") &&
                                Catch::Contains("cg.x_aft_m 2.394"));
}

TEST_CASE("A sized part can replace the share another item already carries", "[mass]") {
  // The tail is inside the fuselage mass at its baseline 40 kg; sized to 50 kg, only the extra
  // 10 kg is added, at the tail's position.
  const Solved s = solve_config(R"({"mass": {"items": [
      {"name": "fuselage", "category": "empty", "mass_kg": 1000, "x_m": 3, "y_m": 0, "z_m": 1},
      {"name": "tail_change", "category": "empty", "mass_from": "tail.mass_kg",
       "baseline_mass_kg": 40, "x_from": "tail.x_m", "y_m": 0, "z_m": 2}],
      "coupled": {"tail.mass_kg": 50, "tail.x_m": 7}}, "cg_excursion": {}})");
  REQUIRE(s.run.solve.converged());
  CHECK(s["mass.oem_kg"] == Approx(1010.0));
  CHECK(s["cg.x_oem_m"] == Approx((3000.0 + 70.0) / 1010.0));
  // Sized below its baseline, the part removes mass: a negative change that the CG excursion
  // takes as it is (a converging design passes through such iterates).
  const Solved lighter = solve_config(R"({"mass": {"items": [
      {"name": "fuselage", "category": "empty", "mass_kg": 1000, "x_m": 3, "y_m": 0, "z_m": 1},
      {"name": "tail_change", "category": "empty", "mass_from": "tail.mass_kg",
       "baseline_mass_kg": 40, "x_from": "tail.x_m", "y_m": 0, "z_m": 2}],
      "coupled": {"tail.mass_kg": 30, "tail.x_m": 7}}, "cg_excursion": {}})");
  REQUIRE(lighter.run.solve.converged());
  CHECK(lighter["mass.oem_kg"] == Approx(990.0));
  CHECK(lighter["cg.x_oem_m"] == Approx((3000.0 - 70.0) / 990.0));
}

TEST_CASE("Own inertia of the item shapes, against the reference's check values", "[mass]") {
  // shared/reference/wigeon.md section 5.3 (the design code's Weight.MMI, checked there to all
  // printed digits); each value below is that table's contribution, to its 0.1 kg m2.
  // Wing: plate b 8.209297 x MAC 1.265148 x 0.17 MAC, 299.205 kg: 1681.5 / 41.1 / 1720.3.
  const double mac = tandem::testing::wigeon::kWingMac_m;
  const Inertia wing =
      plate_inertia(299.205, tandem::testing::wigeon::kWingSpan_m, mac, 0.17 * mac);
  CHECK(wing.ixx_kg_m2 == Approx(1681.5).margin(0.05));
  CHECK(wing.iyy_kg_m2 == Approx(41.1).margin(0.05));
  CHECK(wing.izz_kg_m2 == Approx(1720.3).margin(0.05));
  CHECK(wing.ixz_kg_m2 == 0.0);
  // Fuselage: hollow circular cylinder R_o 0.775, wall 0.05, l = 7.348879 m, 174.458 kg: roll
  // 98.2, pitch = yaw 834.3.
  const Inertia fuselage =
      elliptic_shell_inertia(174.458, tandem::testing::wigeon::kFuselageLength_m, 1.55, 1.55, 0.05);
  CHECK(fuselage.ixx_kg_m2 == Approx(98.2).margin(0.05));
  CHECK(fuselage.iyy_kg_m2 == Approx(834.3).margin(0.05));
  CHECK(fuselage.izz_kg_m2 == Approx(834.3).margin(0.05));
  // Rotors: 12 solid cylinders l 0.4, r 0.12, axis x, 41.8834 kg each: 3.6 / 8.5 / 8.5.
  const Inertia rotor = solid_cylinder_inertia(41.8834, 0.4, 0.12, Axis::x);
  CHECK(12.0 * rotor.ixx_kg_m2 == Approx(3.6).margin(0.05));
  CHECK(12.0 * rotor.iyy_kg_m2 == Approx(8.5).margin(0.05));
  CHECK(12.0 * rotor.izz_kg_m2 == Approx(8.5).margin(0.05));
  // Battery: box 0.4 l_f x 1.0 x 0.2 m, 886.187 kg: 76.8 / 641.1 / 712.0.
  const Inertia battery = box_inertia(886.187, 0.4 * 7.348879, 1.0, 0.2);
  CHECK(battery.ixx_kg_m2 == Approx(76.8).margin(0.05));
  CHECK(battery.iyy_kg_m2 == Approx(641.1).margin(0.05));
  CHECK(battery.izz_kg_m2 == Approx(712.0).margin(0.05));
}

TEST_CASE("Own inertia of the item shapes, by hand", "[mass]") {
  // Box 12 kg of 1 x 2 x 3 m: Ixx = 12 (4 + 9) / 12 = 13, Iyy = 1 + 9 = 10, Izz = 1 + 4 = 5.
  const Inertia box = box_inertia(12.0, 1.0, 2.0, 3.0);
  CHECK(box.ixx_kg_m2 == 13.0);
  CHECK(box.iyy_kg_m2 == 10.0);
  CHECK(box.izz_kg_m2 == 5.0);
  // Plate 12 kg, span 3 (y), chord 1 (x), thickness 2 (z): the same box turned.
  const Inertia plate = plate_inertia(12.0, 3.0, 1.0, 2.0);
  CHECK(plate.ixx_kg_m2 == 13.0);
  CHECK(plate.iyy_kg_m2 == 5.0);
  CHECK(plate.izz_kg_m2 == 10.0);
  // Cylinder 12 kg, l 2, r 1 along z: about z 12/2 = 6; across 12 (4 + 3) / 12 = 7.
  const Inertia cylinder = solid_cylinder_inertia(12.0, 2.0, 1.0, Axis::z);
  CHECK(cylinder.izz_kg_m2 == 6.0);
  CHECK(cylinder.ixx_kg_m2 == 7.0);
  CHECK(cylinder.iyy_kg_m2 == 7.0);
  // Elliptic shell 10 kg, l 6, width 4, height 2, wall 0.5: semi-axes (2, 1) outer, (1.5, 0.5)
  // inner; areas (pi) 2 and 0.75, so m_o = 16, m_i = 6. Ixx = (16 * 5 - 6 * 2.5) / 4 = 16.25;
  // Iyy = 10 * 36 / 12 + (16 * 1 - 6 * 0.25) / 4 = 30 + 3.625; Izz = 30 + (16 * 4 - 6 * 2.25) / 4
  // = 30 + 12.625.
  const Inertia shell = elliptic_shell_inertia(10.0, 6.0, 4.0, 2.0, 0.5);
  CHECK(shell.ixx_kg_m2 == Approx(16.25).epsilon(1e-14));
  CHECK(shell.iyy_kg_m2 == Approx(33.625).epsilon(1e-14));
  CHECK(shell.izz_kg_m2 == Approx(42.625).epsilon(1e-14));
}

TEST_CASE("A mass item's shape gives its own inertia, its dimensions by value or by name",
          "[mass]") {
  // Two 12 kg items 2 m apart in x at z 0: the point-mass sum gives Iyy = Izz = 2 * 12 * 1 = 24.
  // The first is the 1 x 2 x 3 box above (13 / 10 / 5), the second a plate whose span comes from
  // another discipline (wing.span_m = 3) and whose chord and thickness are given (plate above:
  // 13 / 5 / 10).
  const Solved s = solve_config(R"({"mass": {"items": [
      {"name": "a", "category": "empty", "mass_kg": 12, "x_m": 0, "y_m": 0, "z_m": 0,
       "shape": {"type": "box", "length_x_m": 1, "length_y_m": 2, "length_z_m": 3}},
      {"name": "b", "category": "empty", "mass_kg": 12, "x_m": 2, "y_m": 0, "z_m": 0,
       "shape": {"type": "plate", "span_from": "wing.span_m", "chord_m": 1, "thickness_m": 2}}],
      "coupled": {"wing.span_m": 3}}})");
  REQUIRE(s.run.solve.converged());
  CHECK(s["mass.ixx_kg_m2"] == Approx(26.0).epsilon(1e-14));
  CHECK(s["mass.iyy_kg_m2"] == Approx(24.0 + 15.0).epsilon(1e-14));
  CHECK(s["mass.izz_kg_m2"] == Approx(24.0 + 15.0).epsilon(1e-14));
  CHECK(s["mass.ixz_kg_m2"] == 0.0);

  const auto error_of = [](const std::string& text) {
    return tandem::testing::error_of([&] { (void)solve_config(text); });
  };
  CHECK_THAT(error_of(R"({"mass": {"items": [{"name": "a", "category": "empty", "mass_kg": 5,
             "x_m": 1, "y_m": 0, "z_m": 0, "ixx_kg_m2": 1, "shape": {"type": "box",
             "length_x_m": 1, "length_y_m": 1, "length_z_m": 1}}]}})"),
             Catch::Contains("/mass/items/0/shape") && Catch::Contains("not both"));
  CHECK_THAT(error_of(R"({"mass": {"items": [{"name": "a", "category": "empty", "mass_kg": 5,
             "x_m": 1, "y_m": 0, "z_m": 0, "shape": {"type": "cone"}}]}})"),
             Catch::Contains("/mass/items/0/shape/type") && Catch::Contains("not one of"));
  CHECK_THAT(
      error_of(R"({"mass": {"items": [{"name": "a", "category": "empty", "mass_kg": 5,
             "x_m": 1, "y_m": 0, "z_m": 0, "shape": {"type": "solid_cylinder", "axis": "x",
             "length_m": 1}}]}})"),
      Catch::Contains("/mass/items/0/shape/radius_m") && Catch::Contains("missing required key"));
  const Solved thick = solve_config(R"({"mass": {"items": [{"name": "a", "category": "empty",
      "mass_kg": 5, "x_m": 1, "y_m": 0, "z_m": 0, "shape": {"type": "shell", "length_m": 5,
      "width_m": 1, "height_m": 1, "wall_thickness_m": 0.6}}]}})");
  CHECK(thick.run.solve.status == SolveStatus::analysis_failed);
  CHECK_THAT(thick.run.solve.message, Catch::Contains("wall thickness"));
}

TEST_CASE("The Wigeon's items with shapes give the reference's consistent inertia",
          "[mass][wigeon]") {
  // shared/reference/wigeon.md section 5.3: the calibrated layout with wings as plates, the
  // fuselage a 1.38 m shell 0.05 m thick, the battery a box, the rotors solid cylinders, the rest
  // points: Ixx 8630, Iyy 13518, Izz 20452, Ixz 2198 kg m2 (quoted to the kg m2; our positions are
  // the converged ones of 927b39a, within 1.5 kg m2 of them). Pinned at full precision too (ours).
  const Solved s = solve_file("tests/data/wigeon_mass_shapes.json");
  REQUIRE(s.run.solve.converged());
  CHECK(s["mass.ixx_kg_m2"] == Approx(8630.0).margin(1.5));
  CHECK(s["mass.iyy_kg_m2"] == Approx(13518.0).margin(1.5));
  CHECK(s["mass.izz_kg_m2"] == Approx(20452.0).margin(1.5));
  CHECK(s["mass.ixz_kg_m2"] == Approx(2198.0).margin(1.5));
  CHECK(s["mass.ixx_kg_m2"] == Approx(8631.184403322364).epsilon(1e-12));
  CHECK(s["mass.iyy_kg_m2"] == Approx(13518.87645211703).epsilon(1e-12));
  CHECK(s["mass.izz_kg_m2"] == Approx(20451.798847828286).epsilon(1e-12));
  CHECK(s["mass.ixz_kg_m2"] == Approx(2197.041640127341).epsilon(1e-12));
}
