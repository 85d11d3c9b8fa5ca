// tandem optimize on the Wigeon (paper III.B, Fig 6): S_rear/S_fwd and AR_fwd at constant total
// area, minimising the cruise induced drag of the wing pair with every discipline constraint.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using tandem::testing::read_file;
using tandem::testing::run_tandem;
using tandem::testing::source_path;
using tandem::testing::write_temp;

namespace {

nlohmann::json optimize(const nlohmann::json& config) {
  const std::string out = write_temp("", ".optimum.json");
  const auto run = run_tandem("-q optimize " + write_temp(config.dump()) + " -o " + out);
  REQUIRE(run.exit_code == 0);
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
  // Same optimum: objective to 1e-6 and design to 1e-4 relative (COBYLA stops at
  // x_relative_tolerance, Ipopt at its own tolerance).
  CHECK(ipopt["objective"]["value"].get<double>() ==
        Approx(cobyla["objective"]["value"].get<double>()).epsilon(1e-6));
  CHECK(variable(ipopt, "wing.area_ratio") ==
        Approx(variable(cobyla, "wing.area_ratio")).epsilon(1e-4));
  CHECK(variable(ipopt, "wing.front_aspect_ratio") ==
        Approx(variable(cobyla, "wing.front_aspect_ratio")).epsilon(1e-4));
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
