// tandem optimize on the Wigeon (paper III.B, Fig 6): S_rear/S_fwd and AR_fwd at constant total
// area, minimising the cruise induced drag of the wing pair with every discipline constraint.
#include <algorithm>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using tandem::testing::read_file;
using tandem::testing::run_tandem;
using tandem::testing::source_path;
using tandem::testing::write_temp;

namespace {

// The optimum of configs/wigeon_optimize.json fails one requirement of the controller it checks
// at the optimum (pitch disturbance rejection, docs/verification.md): exit 4.
constexpr int kExitCheckViolated = 4;

nlohmann::json optimize(const nlohmann::json& config, int expected_exit = kExitCheckViolated) {
  const std::string out = write_temp("", ".optimum.json");
  const auto run = run_tandem("-q optimize " + write_temp(config.dump()) + " -o " + out);
  REQUIRE(run.exit_code == expected_exit);
  return nlohmann::json::parse(read_file(out));
}

// Resolved: the file extends configs/wigeon.json, and the copy is written elsewhere.
nlohmann::json config() {
  return tandem::ConfigDocument::load(source_path("configs/wigeon_optimize.json"))->json();
}

double variable(const nlohmann::json& result, const std::string& name) {
  for (const auto& v : result["design_variables"]) {
    if (v["name"] == name) return v["value"].get<double>();
  }
  FAIL("no design variable " << name);
  return 0.0;
}

}  // namespace

TEST_CASE("NLopt and Ipopt reach the same feasible Wigeon optimum, better than the baseline",
          "[integration][optimize]") {
  const auto cobyla = optimize(config());
  auto ipopt_config = config();
  ipopt_config["optimization"]["backend"] = "ipopt";
  const auto ipopt = optimize(ipopt_config);
  for (const auto* result : {&cobyla, &ipopt}) {
    CHECK((*result)["success"] == true);
    CHECK((*result)["optimum_feasible"] == true);
    CHECK((*result)["objective"]["value"].get<double>() <
          (*result)["objective"]["initial_value"].get<double>());
  }
  // Same optimum, with the open-loop dynamics in the constraint set (their smooth forms): the
  // design to 1e-6 relative, the x_relative_tolerance the model's noise 1e-9 gives (1e-9^(2/3)).
  CHECK(ipopt["objective"]["value"].get<double>() ==
        Approx(cobyla["objective"]["value"].get<double>()).epsilon(1e-6));
  CHECK(variable(ipopt, "wing.area_ratio") ==
        Approx(variable(cobyla, "wing.area_ratio")).epsilon(1e-6));
  CHECK(variable(ipopt, "wing.front_aspect_ratio") ==
        Approx(variable(cobyla, "wing.front_aspect_ratio")).epsilon(1e-6));
  const auto& names = cobyla["constraint_names"];
  for (const char* name : {"dynamics.symmetric_oscillation_stable", "dynamics.dutch_roll_routh",
                           "dynamics.roll_stable", "dynamics.spiral_slow"}) {
    INFO(name);
    CHECK(std::find(names.begin(), names.end(), name) != names.end());
  }
  CHECK(std::find(names.begin(), names.end(), "dynamics.modes_stable_but_spiral") == names.end());
  // The paper's point (Fig 6): a stable design pays in induced drag, and the optimum sits on the
  // static-stability boundary (the larger front aspect ratio would move the neutral point ahead
  // of the aft CG).
  const auto& outputs = cobyla["result"]["outputs"];
  CHECK(outputs["wing.static_margin"].get<double>() == Approx(0.0).margin(1e-6));
  // Pinned, ours, on the self-consistent, trimmed Wigeon (the wings carry the MTOM of the design
  // in the lift split of the trim, masses from their laws): the optimum at the AR_fwd upper bound
  // 9 and S_rear/S_fwd = 0.9063, held there by the static margin; the Roskam wing law makes the
  // long front wing 214 kg against 127 kg at AR 6.8, and the objective pays for that weight
  // through C_L. (Before the trim, with equal C_L = W/(qS) on both wings: 0.8987.)
  CHECK(variable(cobyla, "wing.front_aspect_ratio") == Approx(9.0).epsilon(1e-6));
  CHECK(variable(cobyla, "wing.area_ratio") == Approx(0.906265).epsilon(1e-4));
  CHECK(outputs["mass.mtom_kg"].get<double>() == Approx(2442.12).epsilon(1e-4));
  CHECK(
      outputs["trim.cl"].get<double>() ==
      Approx(outputs["mass.mtom_kg"].get<double>() * outputs["flight.gravity_m_s2"].get<double>() /
             (outputs["flight.cruise_dynamic_pressure_pa"].get<double>() *
              tandem::testing::wigeon::kTotalWingArea_m2))
          .epsilon(1e-12));
  CHECK(outputs["trim.lift_residual"].get<double>() <= 1e-12);
  CHECK(outputs["trim.cm_residual"].get<double>() <= 1e-9);
}

TEST_CASE("The Wigeon optimum is stable to a perturbation of the start",
          "[integration][optimize]") {
  // Starting 1e-10 away in each design variable gives the same optimum to 1e-6 within 1.5 times
  // the evaluations, with either backend (issue 22): the stopping tests and the finite-difference
  // step follow from the model's noise, not from the round-off of the start.
  for (const char* backend : {"nlopt", "ipopt"}) {
    INFO(backend);
    auto base = config();
    base["optimization"]["backend"] = backend;
    auto moved = base;
    for (auto& dv : moved["optimization"]["design_variables"]) {
      const double initial = dv.contains("initial") ? dv["initial"].get<double>() : 0.0;
      dv["initial"] = initial;
    }
    moved["optimization"]["design_variables"][0]["initial"] = 1.0 + 1e-10;
    moved["optimization"]["design_variables"][1]["initial"] = 6.8 + 1e-10;
    const auto a = optimize(base);
    const auto b = optimize(moved);
    for (const char* name : {"wing.area_ratio", "wing.front_aspect_ratio"}) {
      CHECK(variable(b, name) == Approx(variable(a, name)).epsilon(1e-6));
    }
    const double ratio = b["evaluation_count"].get<double>() / a["evaluation_count"].get<double>();
    CHECK(ratio <= 1.5);
    CHECK(ratio >= 1.0 / 1.5);
    // The tolerances came from the solver's 1e-9: step 1e-3 (central), f 1e-9, x 1e-6.
    const auto& t = a["tolerances"];
    CHECK(t["model_noise"].get<double>() == 1e-9);
    CHECK(t["finite_difference_step"].get<double>() == Approx(1e-3).epsilon(1e-12));
    CHECK(t["f_relative_tolerance"].get<double>() == 1e-9);
    CHECK(t["x_relative_tolerance"].get<double>() == Approx(1e-6).epsilon(1e-12));
    CHECK(t["derived_from_noise"].size() == 4);
  }
}

TEST_CASE("The Wigeon optimum's multipliers match finite differences of re-run optimisations",
          "[integration][optimize][post_optimality]") {
  // What binds (docs/verification.md, post-optimality): the static margin's lower bound (the
  // paper's requirement, 0) and AR_fwd's upper bound 9; the gear, tail and aileron requirements
  // are met by sizing, gear.placement_feasible is a flag. Each multiplier is d CD_i* / d bound.
  for (const char* backend : {"nlopt", "ipopt"}) {
    INFO(backend);
    auto base = config();
    base["optimization"]["backend"] = backend;
    // COBYLA creeps along the curved stability boundary at some requirements and is restarted
    // there (docs/config.md, stalls): the moved runs get the room for it.
    base["optimization"]["max_evaluations"] = 1000;
    const auto optimum = optimize(base);
    const auto& post = optimum["post_optimality"];
    REQUIRE(post["computed"].get<bool>());
    CHECK(post["method"] ==
          (std::string(backend) == "ipopt" ? "ipopt" : "active_set_least_squares"));
    REQUIRE(post["active_constraints"].size() == 1);
    CHECK(post["active_constraints"][0]["name"] == "wing.static_stability");
    CHECK(post["active_constraints"][0]["end"] == "lower");
    REQUIRE(post["active_bounds"].size() == 1);
    CHECK(post["active_bounds"][0]["variable"] == "wing.front_aspect_ratio");
    CHECK(post["active_bounds"][0]["end"] == "upper");
    CHECK(post["on_bound_but_flat"] == nlohmann::json::array({"gear.placement_feasible"}));
    CHECK(post["active_by_sizing"].size() == 5);
    const double f0 = optimum["objective"]["value"].get<double>();
    const auto objective_with = [&](const char* pointer, double value) {
      auto moved = base;
      moved[nlohmann::json::json_pointer(pointer)] = value;
      return optimize(moved)["objective"]["value"].get<double>();
    };
    // The static margin's bound, forward (d = 0.002; a relaxed bound below 0 adds nothing to the
    // check): the curve's curvature, 3.6e-3 per unit (the slope grows from 1.657e-3 at 0 to
    // 1.693e-3 at 0.01), makes the difference 3.6e-6 high, 0.2 %: 1 % tolerance.
    const double d = 0.002;
    const double sm_slope = (objective_with("/wing_placement/required_static_margin", d) - f0) / d;
    CHECK(post["active_constraints"][0]["multiplier"].get<double>() ==
          Approx(sm_slope).epsilon(0.01));
    CHECK(sm_slope == Approx(1.66e-3).epsilon(0.01));
    // AR_fwd's upper bound, central (d = 0.01; the optimisations stop to 1e-6 in x, 1e-9 in f,
    // against a difference of 6e-6 in the objective): 1 % tolerance.
    const char* upper = "/optimization/design_variables/1/upper";
    const double ar_slope =
        (objective_with(upper, 9.0 + 0.01) - objective_with(upper, 9.0 - 0.01)) / 0.02;
    CHECK(post["active_bounds"][0]["multiplier"].get<double>() == Approx(ar_slope).epsilon(0.01));
    CHECK(ar_slope < 0.0);  // a longer front wing would lower the induced drag further
  }
}

TEST_CASE("The controller is checked at the optimum, re-tuned, outside the optimisation",
          "[integration][optimize]") {
  const auto result = optimize(config());
  REQUIRE(result.contains("checked_at_optimum"));
  const auto& check = result["checked_at_optimum"];
  CHECK(check["disciplines"] == nlohmann::json::array({"cruise_control"}));
  CHECK(check["status"] == "converged");
  // The controller's constraints were not imposed: none of them is a constraint of the run.
  const auto& names = result["constraint_names"];
  for (const auto& c : check["constraints"]) {
    CHECK(std::find(names.begin(), names.end(), c["name"]) == names.end());
  }
  // At the optimum on the static-stability boundary the re-tuned pitch loop does not reject the
  // constant disturbance in time (residual 0.62 against 0.3): the one requirement that fails.
  std::vector<std::string> violated;
  for (const auto& c : check["constraints"]) {
    if (!c["holds"].get<bool>()) violated.push_back(c["name"].get<std::string>());
  }
  CHECK(violated == std::vector<std::string>{"control.pitch_disturbance_rejection"});
  CHECK(check["holds"] == false);
  // A name that is not a discipline of the config is refused before the run.
  auto bad = config();
  bad["optimization"]["checked_at_optimum"] = {"cruise_controll"};
  const auto refused = run_tandem("optimize " + write_temp(bad.dump()));
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err, Catch::Contains("/optimization/checked_at_optimum/0") &&
                              Catch::Contains("did you mean \"cruise_control\""));
}

TEST_CASE("tandem optimize rejects an unknown objective with a suggestion", "[integration][cli]") {
  auto bad = config();
  bad["optimization"]["objective"] = "wing.cruise_induced_drag_coeficient";
  const auto run = run_tandem("optimize " + write_temp(bad.dump()));
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("/optimization/objective") &&
                          Catch::Contains("wing.cruise_induced_drag_coefficient"));
  // converge leaves the optimisation section to tandem optimize.
  CHECK(run_tandem("-q converge " + source_path("configs/wigeon_optimize.json")).exit_code == 0);
}
