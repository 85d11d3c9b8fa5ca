// The coupled design convergence of the whole Wigeon (paper section VII): every discipline in the
// paper's order, masses following their sized parts, iterated to a fixed point.
#include <algorithm>
#include <catch2/catch.hpp>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/problem.hpp"
#include "disciplines/all.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;

namespace {

nlohmann::json wigeon_json() { return tandem::testing::wigeon::config(); }

struct Converged {
  Problem problem;
  RunResult run;
  double operator[](const char* name) const {
    return run.values[problem.model->variable(name).start];
  }
};

Converged converge_json(const nlohmann::json& config) {
  Problem problem = assemble_problem(make_registry(), ConfigDocument::from_json(config, "test"));
  RunResult run = converge(problem, problem.start);
  return {std::move(problem), std::move(run)};
}

// The design's defining outputs, compared between runs.
const char* const kDesign[] = {"mass.mtom_kg",
                               "cg.x_fwd_m",
                               "cg.x_aft_m",
                               "cg.z_m",
                               "wing.neutral_point_x_m",
                               "hover.max_thrust_per_rotor_n",
                               "gear.track_width_m",
                               "tail.vertical_area_m2",
                               "gear.mass_kg"};

// The constraints of configs/wigeon.json, in no order: every discipline's requirements as the
// shipped config asks for them (the elevon's own pitch_up_at_stall is off there: Eq 4's
// wing.pitch_controllability is that requirement).
const std::set<std::string> kWigeonConstraints = {
    // wing_placement, hover_controllability
    "wing.static_stability", "wing.pitch_controllability", "hover.single_failure_controllability",
    // landing_gear
    "gear.turnover", "gear.nose_load", "gear.main_load", "gear.wing_clearance",
    "gear.rotor_clearance", "gear.tail_strike", "gear.tip_back", "gear.max_track_width",
    "gear.placement_feasible",
    // vertical_tail, cruise_trim, aileron
    "tail.cn_beta_target", "tail.oei_yaw_trim", "trim.elevon_travel", "aileron.roll_rate",
    "aileron.inside_elevon",
    // stability_derivatives, cruise_dynamics
    "derivatives.dihedral_within_limits", "dynamics.modes_stable_but_spiral",
    "dynamics.spiral_slow", "dynamics.dutch_roll_damping_minimum",
    // cruise_control
    "control.pitch_closed_loop_stable", "control.pitch_gain_margin", "control.pitch_phase_margin",
    "control.pitch_damping", "control.pitch_overshoot", "control.pitch_disturbance_rejection",
    "control.heading_closed_loop_stable", "control.heading_gain_margin",
    "control.heading_phase_margin", "control.heading_damping", "control.heading_overshoot",
    "control.heading_disturbance_rejection"};

// The names in `a` that are not in `b`, comma separated ("" when none).
std::string missing_from(const std::set<std::string>& a, const std::set<std::string>& b) {
  std::vector<std::string> names;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(names));
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

TEST_CASE("The Wigeon converges with every constraint holding", "[integration][wigeon]") {
  const Converged c = converge_json(wigeon_json());
  REQUIRE(c.run.solve.status == SolveStatus::converged);
  CHECK(c.run.all_constraints_hold());
  // Exactly the expected constraints, each once: a new or a lost requirement is named here.
  std::set<std::string> names;
  for (const auto& constraint : c.run.constraints) names.insert(constraint.name);
  CHECK(missing_from(names, kWigeonConstraints) == "");  // new: add it to kWigeonConstraints
  CHECK(missing_from(kWigeonConstraints, names) == "");  // lost
  CHECK(c.run.constraints.size() == kWigeonConstraints.size());  // no name twice
  // The fixed point is real: masses follow the sized gear, rotors and tail, so more than one
  // pass is needed. Pinned: plain Gauss-Seidel (no Aitken) at the shipped solver tolerance
  // (1e-9 absolute and relative) stops after 10 passes (`tandem converge configs/wigeon.json`
  // prints "converged after 10 iterations"). A change to the solver or to a discipline that
  // changes this count changes the path to the fixed point: update the pin knowingly, with the
  // reason in the commit.
  CHECK(c.run.solve.iterations == 10);
  // The self-consistent Wigeon (ours, pinned to 1e-6 relative: the solver tolerance is 1e-9
  // absolute and relative). Every mass from its law at the MTOM of the iterate: the kilogram wing
  // law (127.5 kg per wing instead of the published 311.99 "kg", which is pounds: reference 5.1)
  // makes it 458 kg lighter than the paper's 2790.1 kg. The CG envelope is the calibrated
  // 2.4702-2.5381 m (the paper's 6.8 cm width). The static margin is 0.0941: the trimmed cruise
  // (issue 15) gives Eq 7 this aircraft's shaft power (10.9 kW per engine, not the design code's
  // 13.6 kW of a 3020 kg iterate) and Eq 8 each wing's own C_L, which moves the neutral point
  // 7.2 cm aft of the 0.037 of the untrimmed model (the paper's envelope 2.541-2.609 m would give
  // about 0.037 again).
  CHECK(c["mass.mtom_kg"] == Approx(2324.970444).epsilon(1e-6));
  CHECK(c["mass.oem_kg"] == Approx(963.780444).epsilon(1e-6));
  CHECK(c["wing.front_mass_kg"] == Approx(127.476944).epsilon(1e-6));
  CHECK(c["tail.mass_kg"] == Approx(11.868429).epsilon(1e-6));
  CHECK(c["cg.x_fwd_m"] == Approx(2.470168).epsilon(1e-6));
  CHECK(c["cg.x_aft_m"] == Approx(2.538144).epsilon(1e-6));
  CHECK(c["cg.x_aft_m"] - c["cg.x_fwd_m"] == Approx(0.068).margin(1e-4));
  CHECK(c["wing.static_margin"] == Approx(0.0941243).epsilon(1e-5));
  CHECK(c["gear.mass_kg"] == Approx(0.04 * c["mass.mtom_kg"]).epsilon(1e-9));
  // The trimmed cruise (issue 15, ours): lift is weight, C_m is 0 at MTOM and at both CG
  // extremes, and the tandem polar gives L/D 15.45 at this aircraft's C_L 0.397 (16.06 at the
  // design code's 0.5158). The front wing carries more: 0.511 against 0.284.
  CHECK(c["trim.lift_residual"] <= 1e-12);
  CHECK(c["trim.cm_residual"] <= 1e-9);
  CHECK(c["trim.front_cl"] == Approx(0.510618).epsilon(1e-5));
  CHECK(c["trim.rear_cl"] == Approx(0.283682).epsilon(1e-5));
  CHECK(c["trim.lift_to_drag"] == Approx(15.4525).epsilon(1e-5));
  CHECK(c["trim.thrust_per_engine_n"] == Approx(122.958).epsilon(1e-5));
  CHECK(c["trim.elevon_deg"] == Approx(0.716822).epsilon(1e-5));
  // Genuine PI loops (issue 15 item 6): a constant disturbance moment must be trimmed out
  // (configs/wigeon.json: theta error at 15 s at most 30 % of its peak, heading error at 30 s at
  // most 10 %), so the tuned integral gains leave the tuner's 0.001 floor by a factor of 20 and
  // more (before: 0.00134 and 0.001, each with a closed-loop pole on the PI zero).
  CHECK(std::abs(c["control.pitch_ki_applied_per_s"]) > 0.015);
  CHECK(std::abs(c["control.heading_ki_bank_applied_per_s2"]) > 0.1);
  CHECK(c["control.pitch_disturbance_residual"] <= 0.3);
  CHECK(c["control.heading_disturbance_residual"] <= 0.1);
  // One tail dynamic-pressure ratio (issue 15 item 3): the derivatives read the vertical tail's
  // (V_v/V)^2 = 1 (the paper's V_v = V), so the aircraft that flies has the C_n_beta the tail was
  // sized for: 0.05736 against the target 0.0571 (+0.45 %: Eq 59's wing and fuselage terms differ
  // slightly from Eq 17-18's; with the former 0.95 it was 0.05352, -6.3 %).
  CHECK(c["derivatives.Cnb"] == Approx(0.0571).epsilon(6e-3));
  // The tilt wing: in hover the rotors stand 0.516 m further aft than in cruise, so the hover CG
  // at MTOM lies 9.3 cm behind the cruise CG.
  CHECK(c["cg.hover_x_mtom_m"] - c["cg.x_mtom_m"] == Approx(0.0930016).epsilon(1e-5));
}

TEST_CASE("The published Wigeon keeps the paper's OEM, MTOM and CG envelope",
          "[integration][wigeon]") {
  // configs/wigeon_published.json: the design code's masses as given values (wing 311.99, fuselage
  // 185.04, no tail item, gear 4 % of MTOM, rotors sized by hover) and the calibrated positions of
  // reference section 1. Paper Table 1: MTOM 2790.1 kg, OEM 1428.9 kg; the reference's item sum
  // gives 2784 / 1423 kg (gear 4 % of this MTOM rather than of the contingency MTOM), and ours
  // pins that. Paper Fig 2 / reference section 1: the envelope 2.541-2.609 m.
  const Converged c = converge_json(
      ConfigDocument::load(tandem::testing::source_path("configs/wigeon_published.json"))->json());
  REQUIRE(c.run.solve.converged());
  CHECK(c.run.all_constraints_hold());
  CHECK(c["mass.mtom_kg"] == Approx(2782.803954).epsilon(1e-6));
  CHECK(c["mass.mtom_kg"] == Approx(2790.1).epsilon(3e-3));  // paper Table 1: -0.26 %
  CHECK(c["mass.oem_kg"] == Approx(1421.613954).epsilon(1e-6));
  CHECK(c["mass.oem_kg"] == Approx(1428.9).epsilon(6e-3));  // paper Table 1: -0.51 %
  CHECK(c["cg.x_fwd_m"] == Approx(2.541).margin(5e-4));
  CHECK(c["cg.x_aft_m"] == Approx(2.609).margin(5e-4));
  // The item-based inertia of these masses with the shapes of reference section 5.3 (ours): the
  // reference's own sum (circular 1.38 m fuselage shell, rotors without dihedral) is 8630 / 13518
  // / 20452 / 2198 kg m2; ours differs by -0.7 / -0.4 / -0.1 / -5.5 %.
  CHECK(c["mass.ixx_kg_m2"] == Approx(8572.139249).epsilon(1e-6));
  CHECK(c["mass.iyy_kg_m2"] == Approx(13457.390216).epsilon(1e-6));
  CHECK(c["mass.izz_kg_m2"] == Approx(20432.496832).epsilon(1e-6));
  CHECK(c["mass.ixz_kg_m2"] == Approx(2076.599191).epsilon(1e-6));
}

TEST_CASE("Perturbed starting values converge to the same design", "[integration][wigeon]") {
  const Converged base = converge_json(wigeon_json());
  auto config = wigeon_json();
  auto& initial = config["solver"]["initial_values"];
  initial["mass.mtom_kg"] = 3300.0;
  initial["cg.x_fwd_m"] = 2.3;
  initial["cg.x_aft_m"] = 2.9;
  initial["cg.z_m"] = 0.5;
  initial["gear.mass_kg"] = 200.0;
  initial["tail.mass_kg"] = 80.0;
  const Converged perturbed = converge_json(config);
  REQUIRE(perturbed.run.solve.converged());
  // Both runs stop within the solver tolerance of the fixed point (1e-9 relative), so they agree
  // to well within 1e-6.
  for (const char* name : kDesign) {
    INFO(name);
    CHECK(perturbed[name] == Approx(base[name]).epsilon(1e-6));
  }
  SECTION("Aitken acceleration reaches the same design") {
    config["solver"]["aitken"] = true;
    const Converged aitken = converge_json(config);
    REQUIRE(aitken.run.solve.converged());
    for (const char* name : kDesign) CHECK(aitken[name] == Approx(base[name]).epsilon(1e-6));
  }
}

TEST_CASE("Anderson acceleration reaches the same Wigeon in fewer passes",
          "[integration][wigeon]") {
  const Converged base = converge_json(wigeon_json());
  auto config = wigeon_json();
  config["solver"]["aitken"] = false;
  config["solver"]["anderson"] = true;
  const Converged anderson = converge_json(config);
  REQUIRE(anderson.run.solve.converged());
  // Pinned: 7 passes against Aitken's 10 (issue 19); the last three changes fall by about 100
  // per pass, where Aitken's fall by about 5.
  CHECK(anderson.run.solve.iterations == 7);
  // Both stop within the solver tolerance (1e-9 relative) of the fixed point.
  for (const char* name : kDesign) {
    INFO(name);
    CHECK(anderson[name] == Approx(base[name]).epsilon(1e-6));
  }
}

TEST_CASE("One iteration is not enough: exit 3 with the diagnosis", "[integration][cli]") {
  auto config = wigeon_json();
  config["solver"]["max_iterations"] = 1;
  const auto run =
      tandem::testing::run_tandem("converge " + tandem::testing::write_temp(config.dump()));
  CHECK(run.exit_code == 3);
  CHECK_THAT(run.out, Catch::Contains("max_iterations after 1 iteration") &&
                          Catch::Contains("slowest variable") && Catch::Contains("hint:"));
}

TEST_CASE("A static margin the geometry cannot reach: exit 4 naming the constraint",
          "[integration][cli]") {
  auto config = wigeon_json();
  config["wing_placement"]["required_static_margin"] = 0.2;
  const auto run =
      tandem::testing::run_tandem("converge " + tandem::testing::write_temp(config.dump()));
  CHECK(run.exit_code == 4);
  CHECK_THAT(run.out,
             Catch::Contains("VIOLATED") && Catch::Contains("violated: wing.static_stability"));
}

TEST_CASE("The design-code positions do not close: the forward CG is ahead of the limit",
          "[integration][wigeon]") {
  // wigeon.md section 1: with the published positions the forward CG (2.162 m) falls ahead of the
  // pitch-controllability limit at stall (about 2.22 m), so the design would not close.
  const Converged c = converge_json(
      tandem::ConfigDocument::load(tandem::testing::source_path("configs/wigeon_design_code.json"))
          ->json());
  REQUIRE(c.run.solve.converged());
  CHECK_FALSE(c.run.all_constraints_hold());
  bool controllability_violated = false;
  for (const auto& constraint : c.run.constraints) {
    if (constraint.name == "wing.pitch_controllability")
      controllability_violated = !constraint.holds;
  }
  CHECK(controllability_violated);
}
