// The second aircraft, the A3 Vahana (configs/vahana.json; shared/reference/vahana.md, "ref"),
// converged by the same binary and registry as the Wigeon, and what the engine computes from the
// Vahana's inputs pinned with the label of its source: P published by A3, M the Vahana team's
// models, D derived (ref section 3), E our estimate. Only the 745 kg take-off mass is P; the
// inputs themselves (areas, aspect ratios, k_mu) test nothing when pinned, so the tests pin what
// follows from them. Also the config's not_assessed section and its refusals (issue 16).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <string>

#include "core/errors.hpp"
#include "core/problem.hpp"
#include "core/result.hpp"
#include "core/summary.hpp"
#include "disciplines/all.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using tandem::testing::run_tandem;
using tandem::testing::source_path;
using tandem::testing::write_temp;

namespace {

std::string vahana_path() { return source_path("configs/vahana.json"); }

nlohmann::json vahana_json() {
  return nlohmann::json::parse(tandem::testing::read_file(vahana_path()));
}

struct Converged {
  Problem problem;
  RunResult run;
  double operator[](const char* name) const {
    return run.values[problem.model->variable(name).start];
  }
  double at(const char* name, std::size_t i) const {
    return run.values[problem.model->variable(name).start + i];
  }
};

// As `tandem converge` assembles a config: not_assessed is a driver section, read after assembly.
Converged converge_document(const Registry& registry, std::shared_ptr<ConfigDocument> document) {
  Problem problem = assemble_problem(registry, document, nullptr, {kNotAssessedSection});
  (void)read_not_assessed(registry, ConfigNode::root(document));
  document->check_unknown_keys();
  RunResult run = converge(problem, problem.start);
  return {std::move(problem), std::move(run)};
}

Converged converge_json(const Registry& registry, nlohmann::json config) {
  return converge_document(registry, ConfigDocument::from_json(std::move(config), "test"));
}

// The solver converges to a relative change of 1e-9 (configs/vahana.json); values pinned from a
// converged run hold to well within 1e-7.
constexpr double kConverged = 1e-7;

// --- ref section 3 (D): HYDRA's sizing S_i = f_i W/(q C_L,i), b = sqrt(A S), c = S/b, printed to
// five significant digits; the config's total area 8.4087 m2 and area ratio 1.3320 are those
// printed values, so the engine agrees to their rounding, 1e-4 relative. ---
constexpr double kFrontArea_m2 = 3.6059;
constexpr double kFrontSpan_m = 5.7616;
constexpr double kFrontChord_m = 0.6258;
constexpr double kRearArea_m2 = 4.8028;
constexpr double kRearSpan_m = 5.7588;
constexpr double kRearChord_m = 0.8340;
constexpr double kMeanChord_m = 0.7447;  // area-weighted c-bar
constexpr double kPrinted = 1e-4;        // five printed digits (the chords four: 1e-4 of 0.6)
// ref 2.3 (D): HYDRA's rotor stations, inner hub b_fus/2 + 0.015 R + R, then 2.015 R; printed
// to 0.1 mm.
constexpr double kInnerHubY_m = 1.2614;
constexpr double kOuterHubY_m = 2.7730;
// ref section 4 (D/E): the sum of its mass items, printed to 0.1 kg.
constexpr double kRefOem_kg = 357.0;
constexpr double kRefMtom_kg = 735.0;
// ref 2.1 (P): the take-off mass of Alpha One at its first flight.
constexpr double kPublishedTakeOffMass_kg = 745.0;
// ref 5.1 (D): Eq 6 alone (eta_eps 0.5) gives d(eps)/d(alpha) = 0.100, printed to 3 digits.
constexpr double kRefWingDownwash = 0.100;

const Converged& vahana() {
  static const Converged converged =
      converge_document(make_registry(), ConfigDocument::load(vahana_path()));
  return converged;
}

}  // namespace

TEST_CASE("the Vahana and the Wigeon converge from one registry", "[vahana]") {
  const Registry registry = make_registry();
  const Converged wigeon = converge_json(registry, tandem::testing::wigeon::config());
  const Converged vahana = converge_document(registry, ConfigDocument::load(vahana_path()));
  REQUIRE(wigeon.run.solve.converged());
  REQUIRE(vahana.run.solve.converged());
  CHECK(vahana.run.solve.iterations <= 10);
  // Every constraint holds but the three of the lateral dynamics (with the paper's C_n_beta
  // target the tip fins are small and the Dutch roll diverges) and the roll rate of the shared
  // surfaces (docs/verification.md, Vahana).
  const std::set<std::string> violated = {"aileron.roll_rate", "derivatives.dihedral_within_limits",
                                          "dynamics.modes_stable_but_spiral",
                                          "dynamics.dutch_roll_damping_minimum"};
  for (const auto& c : vahana.run.constraints) {
    INFO(c.name << " margin " << c.margin);
    CHECK(c.holds == !violated.contains(c.name));
  }
  // Two aircraft, two rotor counts, from one binary: 12 and 8 rotors.
  CHECK(wigeon.problem.model->variable("hover.rotor_y_m").spec.size == 12);
  CHECK(vahana.problem.model->variable("hover.rotor_y_m").spec.size == 8);
  // The Vahana's tip fins and derivatives are in its model; the controller is not assessed.
  CHECK(vahana.problem.model->find("tail.vertical_area_m2"));
  CHECK(vahana.problem.model->find("derivatives.Cnb"));
  CHECK_FALSE(vahana.problem.model->find("control.pitch_kp"));
  CHECK_FALSE(vahana.problem.model->find("tail.oei_yaw_moment_n_m"));
  // Skids, placed by landing_gear (the skids' mass from it, 2 % MTOM, M).
  CHECK(vahana["gear.mass_kg"] == Approx(0.02 * vahana["mass.mtom_kg"]).epsilon(1e-12));
}

TEST_CASE("Vahana's four surfaces, elevons and ailerons at once, roll with what the trim leaves",
          "[vahana][shared_elevon]") {
  const Converged& v = vahana();
  // The whole elevon rolls, from its inner edge (0.5 m, D: half the fuselage width) out, with
  // (1 - 0.5) x 15 deg (E) of travel.
  CHECK(v["aileron.roll_deflection_deg"] == Approx(7.5).epsilon(1e-15));
  // One b1 over the half span for both wings: the rear wing's, whose span is the shorter.
  CHECK(v["aileron.rear_inner_edge_y_m"] == Approx(0.5).epsilon(1e-12));
  CHECK(v["aileron.front_inner_edge_y_m"] ==
        Approx(0.5 * v["wing.front_span_m"] / v["wing.rear_span_m"]).epsilon(1e-12));
  CHECK(v["aileron.area_ratio"] == v["aileron.max_area_ratio_in_elevon"]);
  // Golden of this commit's engine: 0.416 rad/s at V_MC against the 0.806 of 60 deg in 1.3 s.
  CHECK(v["aileron.roll_rate_rad_s"] == Approx(0.4163).epsilon(1e-3));
  CHECK(v["aileron.roll_rate_rad_s"] < v["aileron.required_roll_rate_rad_s"]);
}

TEST_CASE("Vahana tip fins: the winglets sized to the C_n_beta target, cos^2 of their cant",
          "[vahana][tip_fins]") {
  const Converged& v = vahana();
  // Regression goldens of this commit's engine (E inputs: AR 3 and cant 15 deg from
  // FLOWUnsteady, T; the paper's target 0.0571): both fins 0.516 m2, each 0.88 m tall, against
  // FLOWUnsteady's winglets of 1.465 m (ref 2.5).
  CHECK(v["tail.vertical_area_m2"] == Approx(0.5162906741454342).epsilon(kConverged));
  CHECK(v["tail.span_m"] == Approx(0.8800204606815407).epsilon(kConverged));
  CHECK(v["tail.cn_beta_per_rad"] == Approx(0.0571).epsilon(1e-13));
  const double cos_cant = std::cos(15.0 * std::numbers::pi / 180.0);
  CHECK(v["tail.side_force_slope_per_rad"] ==
        Approx(v["tail.lift_slope_per_rad"] * cos_cant * cos_cant).epsilon(1e-15));
  // Rooted at the rectangular rear wing's tip leading edge, x_ac - c/4 (D), on the fuselage top
  // (1.65 m, E) raised by the 5 deg dihedral (T) over the half span.
  const double tip_z_m =
      1.65 + v["wing.rear_span_m"] / 2.0 * std::tan(5.0 * std::numbers::pi / 180.0);
  CHECK(v["tail.z_mac_m"] > tip_z_m);
  CHECK(v["tail.x_ac_m"] > v["wing.rear_x_ac_m"] - 0.25 * v["wing.rear_mac_m"]);
  CHECK(v["tail.arm_m"] == Approx(v["tail.x_ac_m"] - v["cg.x_aft_m"]).epsilon(1e-14));
  // The derivatives see the canted fins (Eq 57 with cos^2) and no rudder (Table 4 rows 0).
  CHECK(v["derivatives.CYb"] == Approx(-v["tail.side_force_slope_per_rad"] *
                                       v["tail.vertical_area_m2"] / v["wing.total_area_m2"])
                                    .epsilon(1e-14));
  CHECK(v["derivatives.CYdr"] == 0.0);
  CHECK(v["derivatives.Cndr"] == 0.0);
  CHECK(v["dynamics.zeros.rudder.r.count"] == 0.0);
  // The lateral dynamics (goldens): a divergent Dutch roll, zeta -0.077 at 2.03 rad/s, and a
  // convergent spiral.
  CHECK(v["dynamics.dutch_roll_damping"] == Approx(-0.07679942339041687).epsilon(1e-6));
  CHECK(v["dynamics.dutch_roll_frequency_rad_s"] == Approx(2.025699778115463).epsilon(1e-6));
  CHECK(v["dynamics.spiral_eigenvalue_per_s"] < 0.0);
}

TEST_CASE("Vahana planform: spans and chords from the HYDRA areas and aspect ratios (D)",
          "[vahana]") {
  const Converged& v = vahana();
  CHECK(v["wing.front_area_m2"] == Approx(kFrontArea_m2).epsilon(kPrinted));
  CHECK(v["wing.rear_area_m2"] == Approx(kRearArea_m2).epsilon(kPrinted));
  CHECK(v["wing.front_span_m"] == Approx(kFrontSpan_m).epsilon(kPrinted));
  CHECK(v["wing.rear_span_m"] == Approx(kRearSpan_m).epsilon(kPrinted));
  CHECK(v["wing.front_mac_m"] == Approx(kFrontChord_m).epsilon(kPrinted));
  CHECK(v["wing.rear_mac_m"] == Approx(kRearChord_m).epsilon(kPrinted));
  CHECK(v["wing.mac_m"] == Approx(kMeanChord_m).epsilon(kPrinted));
  // Rectangular (taper 1, M): root = tip = mean chord.
  CHECK(v["wing.front_root_chord_m"] == Approx(v["wing.front_tip_chord_m"]).epsilon(1e-12));
  // By hand from the config's own inputs (exact up to rounding): S_f = S/(1 + r), b = sqrt(A S).
  const double front_area = 8.4087 / (1.0 + 1.3320);
  CHECK(v["wing.front_area_m2"] == Approx(front_area).epsilon(1e-12));
  CHECK(v["wing.front_span_m"] == Approx(std::sqrt(9.206 * front_area)).epsilon(1e-12));
  CHECK(v["wing.rear_span_m"] == Approx(std::sqrt(6.905 * (8.4087 - front_area))).epsilon(1e-12));
}

TEST_CASE("Vahana rotor stations from the layout rule (D)", "[vahana]") {
  const Converged& v = vahana();
  // Layout order: front port outer, front port inner, front starboard inner, outer; then rear.
  // HYDRA's inner hub is the config's inner_y_m; the outer hub is b/2 - tip_inset_m, where the
  // inset (0.1078 m, D) was taken from the front wing: so 2.7730 m (D) there to its rounding, and
  // on the rear wing, whose span is 2.8 mm shorter, 1.4 mm further in.
  CHECK(v.at("hover.rotor_y_m", 2) == Approx(kInnerHubY_m).epsilon(1e-12));
  CHECK(v.at("hover.rotor_y_m", 3) == Approx(kOuterHubY_m).epsilon(kPrinted));
  CHECK(v.at("hover.rotor_y_m", 0) == Approx(-v.at("hover.rotor_y_m", 3)).epsilon(1e-12));
  CHECK(v.at("hover.rotor_y_m", 7) == Approx(v["wing.rear_span_m"] / 2.0 - 0.1078).epsilon(1e-12));
  // In hover (tilt 90 deg) the hubs stand over the wings' pivots, the aerodynamic centres (E);
  // in cruise 0.48 m (E) ahead of them.
  CHECK(v.at("hover.rotor_x_m", 0) == Approx(0.45).epsilon(1e-12));
  CHECK(v.at("hover.rotor_x_m", 4) == Approx(4.95).epsilon(1e-12));
  CHECK(v.at("hover.rotor_cruise_x_m", 4) == Approx(4.95 - 0.48).epsilon(1e-12));
  // Maximum thrust per rotor 1.7 W/8 (M: trade-study T/W 1.7) = 1531.7 N (D) at 735 kg.
  CHECK(v["hover.thrust_to_weight"] == Approx(1.7).epsilon(1e-12));
  CHECK(v["hover.max_thrust_per_rotor_n"] == Approx(1531.7).epsilon(1e-4));
}

TEST_CASE("Vahana downwash and neutral point, with and without the Eq 7 propeller term",
          "[vahana]") {
  const Converged& v = vahana();
  // Eq 6 (the wing term) against ref 5.1's 0.100 (D), printed to three digits.
  CHECK(v["wing.downwash_gradient_wing"] == Approx(kRefWingDownwash).epsilon(5e-3));
  // The engine's values from the Vahana's inputs (regression goldens of this commit's engine; ref
  // 5.1 estimated the Eq 7 term at 0.287-0.325 for 7.3 kW, the trim gives 7.41 kW).
  CHECK(v["wing.downwash_gradient_propeller"] == Approx(0.3411889783048494).epsilon(kConverged));
  CHECK(v["wing.downwash_gradient"] == Approx(0.4411953700000829).epsilon(kConverged));
  CHECK(v["wing.neutral_point_x_m"] == Approx(2.2917823426669166).epsilon(kConverged));
  CHECK(v["wing.static_margin"] == Approx(0.043239979493607576).epsilon(1e-6));
  CHECK(v["trim.shaft_power_per_engine_w"] == Approx(7411.7742485689005).epsilon(kConverged));

  // Without Eq 7: shaft power 0, the wings at the trim's C_L and thrust coefficients.
  nlohmann::json config = vahana_json();
  config["wing_placement"]["cruise_lift"] = "per_wing_coefficients";
  config["wing_placement"]["front_cruise_cl"] = v["trim.front_cl"];
  config["wing_placement"]["rear_cruise_cl"] = v["trim.rear_cl"];
  config["wing_placement"]["front_cruise_thrust_coefficient"] = v["trim.front_thrust_coefficient"];
  config["wing_placement"]["rear_cruise_thrust_coefficient"] = v["trim.rear_thrust_coefficient"];
  config["wing_placement"]["cruise_shaft_power_per_engine_w"] = 0.0;
  for (const char* name : {"trim.front_cl", "trim.rear_cl", "trim.front_thrust_coefficient",
                           "trim.rear_thrust_coefficient", "trim.shaft_power_per_engine_w"}) {
    config["solver"]["initial_values"].erase(name);
  }
  const Converged without = converge_json(make_registry(), config);
  REQUIRE(without.run.solve.converged());
  CHECK(without["wing.downwash_gradient_propeller"] == 0.0);
  CHECK(without["wing.downwash_gradient"] == Approx(v["wing.downwash_gradient_wing"]));
  CHECK(without["wing.neutral_point_x_m"] == Approx(2.8156916012).epsilon(kConverged));
  // ref 5.1 (D): without the term the static margin would be about 0.77 (two digits, at its
  // aft CG 2.2547 m); 0.75 here, at the converged aft CG 2.2596 m.
  CHECK(without["wing.static_margin"] == Approx(0.77).epsilon(0.05));
  // The term moves the neutral point 0.52 m forward, to 3.2 cm (0.043 c-bar) behind the aft CG.
  CHECK(without["cg.x_aft_m"] == Approx(v["cg.x_aft_m"]).epsilon(1e-12));
}

TEST_CASE("Vahana OEM and MTOM from the mass items", "[vahana]") {
  const Converged& v = vahana();
  // By hand from the items (ref section 4): fuselage 57.3 (D), systems 84.8 and margin 66.8 (M),
  // the wings 5.4 kg/m2 (D) on 8.4087 m2, the skids 0.02 MTOM (M), 8 rotor groups of
  // 11.0 kg (E) at 1531.7 N scaled with the sized thrust 1.7 MTOM g / 8; battery 264.6 (E) and
  // payload 95 + 18.4 (M/E). MTOM = fixed / (1 - 0.02 - k_rotor).
  const double g = 9.80665;
  const double k_rotor = 8.0 * 11.0 * (1.7 * g / 8.0) / 1531.7;
  const double fixed = 57.3 + 84.8 + 66.8 + 5.4 * 8.4087 + 264.6 + 95.0 + 18.4;
  const double mtom = fixed / (1.0 - 0.02 - k_rotor);
  CHECK(v["mass.mtom_kg"] == Approx(mtom).epsilon(kConverged));
  CHECK(v["mass.oem_kg"] == Approx(mtom - 264.6 - 113.4).epsilon(kConverged));
  // ref section 4 prints OEM 357.0 and MTOM 735.0 kg (0.1 kg: 3e-4 and 1.4e-4 relative).
  CHECK(v["mass.oem_kg"] == Approx(kRefOem_kg).epsilon(3e-4));
  CHECK(v["mass.mtom_kg"] == Approx(kRefMtom_kg).epsilon(1.4e-4));
  // The model's 735 kg (M, HYDRA's fixed GTOW, which the battery (E) closes) lies 1.3 % below
  // the 745 kg Alpha One flew (P); a 2 % band says the input set describes that aircraft.
  CHECK(v["mass.mtom_kg"] == Approx(kPublishedTakeOffMass_kg).epsilon(0.02));
  // The CG envelope lies inside the 5.7 m fuselage (P), between the wings.
  CHECK(v["cg.x_fwd_m"] > 0.0);
  CHECK(v["cg.x_fwd_m"] <= v["cg.x_aft_m"]);
  CHECK(v["cg.x_aft_m"] < v["fuselage.length_m"]);
  CHECK(v["cg.x_fwd_m"] == Approx(2.238953902208018).epsilon(kConverged));
  CHECK(v["cg.x_aft_m"] == Approx(2.2595796619199184).epsilon(kConverged));
}

TEST_CASE("not_assessed: the summary and the result name each discipline with its reason",
          "[vahana][not_assessed]") {
  const Converged& v = vahana();
  const std::string summary = summary_text(v.problem, v.run);
  CHECK(summary.find("not assessed: vertical_tail.engine_out: the Vahana has no rudder") !=
        std::string::npos);
  CHECK(summary.find("not assessed: cruise_control: the heading controller") != std::string::npos);
  // Right after the status lines, before the design variables.
  CHECK(summary.find("not assessed:") < summary.find("Design variables"));
  const nlohmann::json result = result_json(v.problem, v.run);
  REQUIRE(result.contains("not_assessed"));
  CHECK(result["not_assessed"].size() == 2);
  CHECK(result["not_assessed"].contains("vertical_tail.engine_out"));
  CHECK_FALSE(result["not_assessed"].contains("note"));
  // A config without the section: no key in the result, no line in the summary.
  const Converged wigeon = converge_json(make_registry(), tandem::testing::wigeon::config());
  CHECK_FALSE(result_json(wigeon.problem, wigeon.run).contains("not_assessed"));
  CHECK(summary_text(wigeon.problem, wigeon.run).find("not assessed") == std::string::npos);
}

TEST_CASE("not_assessed refuses what is not a discipline left out, naming the pointer",
          "[vahana][not_assessed]") {
  const Registry registry = make_registry();
  const auto refused = [&](const nlohmann::json& section) {
    nlohmann::json config = vahana_json();
    config["not_assessed"] = section;
    const auto document = ConfigDocument::from_json(config, "test");
    try {
      (void)converge_document(registry, document);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  CHECK(refused({{"vertical_tial", "fins"}}) ==
        "/not_assessed/vertical_tial: unknown discipline \"vertical_tial\"; did you mean "
        "\"vertical_tail\"? (tandem list shows them all)");
  CHECK(refused({{"wing_placement", "x"}})
            .starts_with(
                "/not_assessed/wing_placement: the config has a \"wing_placement\" section"));
  CHECK(refused({{"cruise_control", " "}}) ==
        "/not_assessed/cruise_control: give the reason why \"cruise_control\" is not assessed");
  CHECK(refused({{"cruise_control", 3}}).starts_with("/not_assessed/cruise_control: expected a"));
  CHECK(refused("no tail").starts_with("/not_assessed: expected an object"));
  CHECK(refused({{"note", "free text"}, {"cruise_control", "no rudder"}}) == "accepted");
  // A part of an assessed discipline: its section must be there, and the part named.
  CHECK(refused({{"vertical_tail.engine_out", "no rudder"}}) == "accepted");
  CHECK(refused({{"cruise_control.heading", "no rudder"}}) ==
        "/not_assessed/cruise_control.heading: \"cruise_control.heading\" names a part of the "
        "discipline \"cruise_control\", whose section the config must then have");
  CHECK(refused({{"vertical_tail.", "x"}}).starts_with("/not_assessed/vertical_tail.: "));
  CHECK(refused({{"vertical_tial.engine_out", "x"}})
            .starts_with("/not_assessed/vertical_tial.engine_out: unknown discipline "
                         "\"vertical_tial\"; did you mean \"vertical_tail\"?"));

  // Through the CLI: exit 2, the pointer and the closest name on standard error.
  const std::string path = write_temp("{\"extends\": \"" + vahana_path() +
                                      "\", \"not_assessed\": {\"landing_gaer\": \"skids\"}}");
  const auto cli = run_tandem("converge " + path);
  CHECK(cli.exit_code == 2);
  CHECK(cli.err.find("/not_assessed/landing_gaer: unknown discipline \"landing_gaer\"; did you "
                     "mean \"landing_gear\"?") != std::string::npos);
}

TEST_CASE("tandem converge configs/vahana.json from the CLI: exit 4, the violated requirements",
          "[vahana][cli]") {
  const auto cli = run_tandem("converge " + vahana_path());
  // Converged, with the lateral-dynamics requirements violated: exit 4, each named.
  CHECK(cli.exit_code == 4);
  CHECK(cli.out.find("vahana: converged") == 0);
  CHECK(cli.out.find("VIOLATED dynamics.dutch_roll_damping_minimum") != std::string::npos);
  // tandem list reads the same config, naming what it does not assess.
  const auto list = run_tandem("list " + vahana_path());
  CHECK(list.exit_code == 0);
  CHECK(list.out.find("cruise_control: ") != std::string::npos);
  CHECK(list.out.find("(not assessed in this config: the heading controller") != std::string::npos);
  CHECK(cli.out.find("not assessed: cruise_control:") != std::string::npos);
}

TEST_CASE("tandem sweep and tandem optimize take a base config with not_assessed",
          "[vahana][cli]") {
  // A small Latin hypercube on the Vahana (area ratio, AR_fwd, total area): every case converges.
  const auto database = std::filesystem::temp_directory_path() /
                        ("tandem_vahana_lhs_" + std::to_string(::getpid()) + ".sqlite");
  std::filesystem::remove(database);
  const nlohmann::json study = {
      {"description", "Vahana LHS (test)"},
      {"base_config", vahana_path()},
      {"run", "converge"},
      {"design", {{"type", "latin_hypercube"}, {"samples", 6}, {"seed", 1}}},
      {"inputs",
       {{{"name", "wing.area_ratio"}, {"lower", 1.0}, {"upper", 1.6}},
        {{"name", "wing.front_aspect_ratio"}, {"lower", 7.0}, {"upper", 11.0}},
        {{"name", "wing.total_area_m2"}, {"lower", 7.5}, {"upper", 9.5}}}},
      {"outputs", {"mass.mtom_kg", "wing.static_margin", "trim.front_cl"}},
      {"database", database.string()}};
  const auto sweep = run_tandem("sweep " + write_temp(study.dump()));
  CHECK(sweep.exit_code == 0);
  CHECK(sweep.out.find("6 run now, 0 of them failed") != std::string::npos);
  std::filesystem::remove(database);
  std::filesystem::remove(database.string() + ".lock");

  // The Wigeon optimisation with a section it does not assess: accepted (3 evaluations only, so
  // not converged, exit 3; a refusal would be exit 2).
  const std::string optimize = write_temp(
      "{\"extends\": \"" + source_path("configs/wigeon_optimize.json") +
      "\", \"cruise_control\": null, \"not_assessed\": {\"cruise_control\": \"not needed here\"}, "
      "\"optimization\": {\"max_evaluations\": 3, \"checked_at_optimum\": null}}");
  const auto run = run_tandem("optimize " + optimize);
  CHECK(run.exit_code != 2);
  CHECK(run.err.find("not_assessed") == std::string::npos);
}
