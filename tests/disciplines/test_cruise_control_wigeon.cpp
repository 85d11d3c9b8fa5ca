// Cruise flight control (paper III.F, Fig 20-25) on the Wigeon: the tuned loops, the yaw damper,
// infinite margins, bad input, tuning failures, the component and `tandem eval`.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <random>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/problem.hpp"
#include "core/registry.hpp"
#include "disciplines/common/derivative_keys.hpp"
#include "disciplines/control/analysis.hpp"
#include "disciplines/control/control_component.hpp"
#include "disciplines/control/design.hpp"
#include "disciplines/control/linear_system.hpp"
#include "disciplines/control/loops.hpp"
#include "disciplines/control/margins.hpp"
#include "disciplines/control/tuning.hpp"
#include "disciplines/dynamics/dynamics_component.hpp"
#include "disciplines/dynamics/state_space.hpp"
#include "disciplines/dynamics/zeros.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/run_cli.hpp"

using namespace tandem;
using namespace tandem::control;
using Complex = std::complex<double>;

namespace {

nlohmann::json wigeon_input() {
  return nlohmann::json::parse(
      tandem::testing::read_file(tandem::testing::source_path("configs/eval/cruise_control.json")));
}

// cruise_control alone on a section, run once: what `tandem eval cruise_control` computes.
struct Evaluated {
  Problem problem;
  std::vector<double> values;
  double operator[](const char* name) const { return values[problem.model->variable(name).start]; }
};

Evaluated evaluate(const nlohmann::json& section) {
  Evaluated e{assemble_single(discipline(), ConfigDocument::from_json(section, "test")), {}};
  e.values = e.problem.start;
  e.problem.model->run(e.values);
  return e;
}

// The Wigeon with the configured gains (no tuning), fast.
Evaluated untuned(nlohmann::json input = wigeon_input()) {
  input["tune"] = false;
  return evaluate(input);
}

// The tuned Wigeon, evaluated once for the tests that read it.
const Evaluated& tuned_wigeon() {
  static const Evaluated result = evaluate(wigeon_input());
  return result;
}

std::string error_of(const nlohmann::json& input) {
  return tandem::testing::error_of([&] { (void)evaluate(input); });
}

// The design the component computes on a section, by the design functions themselves: for what
// the outputs do not carry (poles, zeros, the tuner's evaluation count, crossover frequencies).
Design design_of(const nlohmann::json& input) {
  const nlohmann::json& open = input["coupled"];
  dynamics::SymmetricDerivatives sd;
  dynamics::AsymmetricDerivatives ad;
  dynamics::ReferenceQuantities rq;
  const auto value = [&](const std::string& name) { return open.value(name, 0.0); };
  for (const auto& k : dynamics::kSymmetricKeys)
    sd.*k.member = value(std::string("derivatives.") + k.key);
  for (const auto& k : dynamics::kAsymmetricKeys)
    ad.*k.member = value(std::string("derivatives.") + k.key);
  for (const auto& k : dynamics::kReferenceKeys)
    rq.*k.member = value(std::string("dynamics.") + k.key);
  const Plants plants = make_plants(
      physical_symmetric(dynamics::symmetric_state_space(sd, rq), rq.V0_m_s, rq.chord_m),
      physical_asymmetric(dynamics::asymmetric_state_space(ad, rq), rq.V0_m_s, rq.span_m));
  Settings s{};
  for (const auto& k : kSettings) s.*k.member = input[k.loop].value(k.key, k.default_value);
  const Structure structure =
      read_structure(ConfigNode::root(ConfigDocument::from_json(input, "test")));
  return design_controllers(plants, s, structure, MarginGrid{});
}

// Zeros of reference -> state `output` of a closed loop in the right half-plane: |Re| below
// 1e-6 counts as on the axis (the zero at the origin of psi -> r), and a zero beyond 1e4 times the
// fastest pole is the rounding of an infinite one.
std::vector<Complex> right_half_plane_zeros(const LinearSystem& closed, Eigen::Index output) {
  double fastest = 1.0;
  for (const auto& p : poles(closed.A)) fastest = std::max(fastest, std::abs(p));
  std::vector<Complex> rhp;
  for (const auto& z : dynamics::channel_zeros(closed.A, closed.B.col(0), output)) {
    if (std::abs(z) <= 1e4 * fastest && z.real() > 1e-6) rhp.push_back(z);
  }
  return rhp;
}

}  // namespace

TEST_CASE("The tuned Wigeon pitch loop is stable and settles (Fig 22)", "[control][wigeon]") {
  const Evaluated& w = tuned_wigeon();
  CHECK(w["control.pitch_max_pole_real_per_s"] < 0.0);
  CHECK(w["control.pitch_unmet_requirements"] == 0.0);
  CHECK(w["control.pitch_settling_time_s"] < 20.0);  // settled within the simulated 20 s
  CHECK(w["control.pitch_overshoot_percent"] <= 5.0 + 1e-9);
  CHECK(w["control.pitch_gain_margin_db"] >= 6.0);
  CHECK(w["control.pitch_phase_margin_deg"] >= 45.0);
  // The elevon pitches the nose down (Cm_de < 0): the applied gains are negative.
  CHECK(w["control.pitch_kp_applied"] < 0.0);
  CHECK(w["control.pitch_ki_applied_per_s"] < 0.0);
  // Margins read off the closed-loop transfer T = L/(1 + L) (what the paper's 22.3 dB / 147 deg
  // are): at a phase crossover of L, L = -1/GM_L is real, so T = -1/(GM_L - 1) and
  // GM_T = GM_L - 1 at the same frequency.
  const auto ratio = [](double db) { return std::pow(10.0, db / 20.0); };
  CHECK(ratio(w["control.pitch_closed_loop_gain_margin_db"]) ==
        Approx(ratio(w["control.pitch_gain_margin_db"]) - 1.0).epsilon(1e-6));
  const Design d = design_of(wigeon_input());
  REQUIRE(d.pitch_tuning.has_value());
  CHECK(d.pitch_tuning->evaluations <= 200);
  CHECK(d.pitch.closed_transfer_margins.phase_crossover_rad_s ==
        Approx(d.pitch.actuator_margins[0].phase_crossover_rad_s).epsilon(1e-6));
  // The design functions give the component's numbers (one design code).
  CHECK(d.pitch.closed_transfer_margins.gain_margin_db ==
        w["control.pitch_closed_loop_gain_margin_db"]);
  // Ours, pinned (deterministic Sbplx from the configured start): a change in the loop, the
  // margins or the tuner shows here. The closed-loop transfer margins land near the paper's
  // 22.3 dB / 147 deg, but the paper's gains are not published: not a reproduction.
  CHECK(w["control.pitch_closed_loop_gain_margin_db"] == Approx(22.2004023479).epsilon(1e-4));
  CHECK(w["control.pitch_closed_loop_phase_margin_deg"] == Approx(142.6823758093).epsilon(1e-4));
}

TEST_CASE("The tuned Wigeon heading loop meets its requirements (Fig 24, 25)",
          "[control][wigeon]") {
  const Evaluated& w = tuned_wigeon();
  CHECK(w["control.heading_max_pole_real_per_s"] < 0.0);
  CHECK(w["control.heading_unmet_requirements"] == 0.0);
  CHECK(w["control.heading_closed_loop_damping"] >= 0.3 - 1e-9);
  CHECK(w["control.heading_overshoot_percent"] <= 10.0 + 1e-9);
  CHECK(w["control.heading_settling_time_s"] < 60.0);  // settled within the simulated 60 s
  // Paper III.F, Fig 25: the closed lateral loop has two zeros in the right half-plane, seen as
  // the initial reversal of r in Fig 24. Ours: two in psi_target -> r (at 1.2 and 8.4 rad/s with
  // the tuned gains); the zero at the origin of psi -> r (r = s psi) is not counted.
  const Design d = design_of(wigeon_input());
  const auto rhp = right_half_plane_zeros(d.heading.closed, 3);  // state r
  REQUIRE(rhp.size() == 2);
  for (const auto& z : rhp) CHECK(z.real() > 0.0);
}

TEST_CASE("The yaw damper damps the Dutch roll", "[control][wigeon]") {
  // Only the yaw damper closed (heading, bank and roll-rate gains 0): the Wigeon's one complex
  // pair is the Dutch roll, -0.00736 +- 0.97j open loop (paper Table 8: -0.00699 +- 0.97j).
  const auto smallest_damping = [](double k_yaw) {
    auto input = wigeon_input();
    for (const char* k : {"k_heading", "kp_bank_per_s", "ki_bank_per_s2", "k_roll_rate_s"})
      input["heading"][k] = 0.0;
    input["heading"]["k_yaw_damper_s"] = k_yaw;
    return untuned(input)["control.heading_closed_loop_damping"];
  };
  const double off = smallest_damping(0.0);
  CHECK(off == Approx(0.00736 / 0.97).epsilon(0.01));
  // Ours: 0.336 at 0.1 s, 0.465 at 0.2 s; more gain couples the Dutch roll with the washout and
  // the rudder actuator into a lighter slow pair (0.14 at 1 s): the tuner finds the balance.
  CHECK(smallest_damping(0.1) > 0.3);
  CHECK(smallest_damping(0.2) > 0.45);
  CHECK(smallest_damping(1.0) < smallest_damping(0.2));
}

TEST_CASE("An infinite margin is written as kInfiniteMargin", "[control]") {
  // Yaw damper off: the loop broken at the rudder is L = 0, no crossover at all.
  auto input = wigeon_input();
  input["tune"] = false;
  input["heading"]["k_yaw_damper_s"] = 0.0;
  const Design d = design_of(input);
  const Margins& rudder = d.heading.actuator_margins[static_cast<std::size_t>(kRudderChannel)];
  CHECK(std::isinf(rudder.gain_margin_db));
  CHECK(std::isinf(rudder.phase_margin_deg));
  CHECK(std::isnan(rudder.phase_crossover_rad_s));
  const Evaluated e = evaluate(input);
  CHECK(e["control.heading_rudder_gain_margin_db"] == kInfiniteMargin);
  CHECK(e["control.heading_rudder_phase_margin_deg"] == kInfiniteMargin);
  CHECK(finite_frequency(rudder.phase_crossover_rad_s) == kNoCrossover_rad_s);
}

TEST_CASE("Bad controller input gives a clear message", "[control][errors]") {
  auto input = wigeon_input();
  input["tune"] = false;
  input["pitch"]["actuator_time_constant_s"] = -0.15;
  CHECK_THAT(error_of(input),
             Catch::Contains("/pitch/actuator_time_constant_s") && Catch::Contains("(0, inf)"));
  input = wigeon_input();
  input["tune"] = false;
  input["heading"]["rudder_bandwidth_rad_s"] = -3.33;
  CHECK_THAT(error_of(input), Catch::Contains("/heading/rudder_bandwidth_rad_s"));
  input = wigeon_input();
  input["tune"] = false;
  input["heading"]["kp_bank_per_s"] = -1.0;
  CHECK_THAT(error_of(input), Catch::Contains("/heading/kp_bank_per_s"));
  input = wigeon_input();
  input["tune"] = false;
  input["pitch"]["tuning_max_gain"] = 1e-4;
  CHECK_THAT(error_of(input), Catch::Contains("/pitch/tuning_max_gain"));
  input = wigeon_input();
  input["tune"] = false;
  input["pitch"]["kpp"] = 1.0;
  CHECK_THAT(error_of(input), Catch::Contains("unknown key \"kpp\"; did you mean \"kp\"?"));
  input = wigeon_input();
  input["tune"] = false;
  input["coupled"]["derivatives.Cmde"] = 0.0;
  CHECK_THROWS_WITH(evaluate(input), Catch::Contains("the elevon does not move q"));
}

TEST_CASE("A tuning that cannot meet a requirement says which", "[control][tuning]") {
  // 170 deg of phase margin at the elevon cannot be had; the overshoot limit can.
  auto input = wigeon_input();
  input["heading"]["tuning_max_evaluations"] = 1;
  input["pitch"]["tuning_max_evaluations"] = 40;
  input["pitch"]["min_phase_margin_deg"] = 170.0;
  CHECK(evaluate(input)["control.pitch_unmet_requirements"] == 1.0);
  const Design d = design_of(input);
  REQUIRE(d.pitch_unmet.size() == 1);
  CHECK_THAT(d.pitch_unmet[0],
             Catch::Contains("phase margin") && Catch::Contains("below the minimum 170 deg"));
  CHECK(d.pitch_tuning->evaluations <= 40);
}

TEST_CASE("The cruise_control component consumes cruise_dynamics' names", "[control]") {
  // The open loop of the eval config as cruise_dynamics' section, by its keys.
  auto section = wigeon_input();
  nlohmann::json dynamics_section = nlohmann::json::object();
  for (const auto& [name, value] : section["coupled"].items()) {
    if (name.rfind("note", 0) != 0) dynamics_section[name.substr(name.find('.') + 1)] = value;
  }
  nlohmann::json control_section = {
      {"tune", false}, {"pitch", section["pitch"]}, {"heading", section["heading"]}};
  Registry registry;
  registry.add(dynamics::discipline());
  registry.add(discipline());
  const auto document = ConfigDocument::from_json(
      {{"cruise_dynamics", dynamics_section}, {"cruise_control", control_section}}, "test");
  const auto problem = assemble_problem(registry, document);
  auto values = problem.start;
  problem.model->run(values);
  problem.model->run_post(values);
  const auto value = [&](const char* name) { return values[problem.model->variable(name).start]; };
  const auto reference = untuned(wigeon_input());
  CHECK(value("control.pitch_max_pole_real_per_s") ==
        Approx(reference["control.pitch_max_pole_real_per_s"]).epsilon(1e-12));
  CHECK(value("control.pitch_kp_applied") == Approx(-0.1));               // Cm_de < 0
  CHECK(value("control.heading_k_roll_rate_applied_s") == Approx(-1.0));  // Cl_da < 0
  CHECK(value("control.heading_k_heading_applied") == Approx(0.5));
  CHECK(value("control.heading_overshoot_percent") ==
        Approx(reference["control.heading_overshoot_percent"]).epsilon(1e-12));
  const auto constraints = problem.model->evaluate_constraints(values);
  int ours = 0;
  for (const auto& c : constraints) {
    if (c.name.rfind("control.", 0) == 0 && c.variable.rfind("control.", 0) == 0) ++ours;
  }
  CHECK(ours == 12);
}

TEST_CASE("tandem eval cruise_control prints the component's outputs", "[control][cli]") {
  auto input = wigeon_input();
  input["tune"] = false;
  const auto run = tandem::testing::run_tandem("eval cruise_control " +
                                               tandem::testing::write_temp(input.dump()));
  const auto json = nlohmann::json::parse(run.out);
  CHECK(json["status"] == "evaluated");
  CHECK(json["outputs"]["control.pitch_kp_applied"].get<double>() == Approx(-0.1));
  REQUIRE(json["constraints"].size() == 12);
  // The configured (untuned) gains miss a requirement: exit 4, as for converge.
  bool all_hold = true;
  for (const auto& c : json["constraints"]) all_hold = all_hold && c["holds"].get<bool>();
  CHECK_FALSE(all_hold);
  CHECK(run.exit_code == 4);
  input["heading"]["aileron_time_constant_s"] = 0.0;
  const auto bad = tandem::testing::run_tandem("eval cruise_control " +
                                               tandem::testing::write_temp(input.dump()));
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("/heading/aileron_time_constant_s"));
}
