// Studies of optimisations ("run": "optimize", optimizers/sweep/study_optimization.hpp): each case
// is the base config's optimisation run from the case's inputs, recorded like any case.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/config.hpp"
#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/study.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/sweep_fixtures.hpp"

using namespace tandem;
using namespace tandem::sweep;
using nlohmann::json;
using namespace tandem::testing::sweep_tests;

namespace {

json trade_study(const json& values) {
  json study = json::parse(
      tandem::testing::read_file(source("configs/studies/wigeon_trade_static_margin.json")));
  study["base_config"] = source("configs/wigeon_optimize.json");
  study["inputs"] = {{{"name", "/wing_placement/required_static_margin"}, {"values", values}}};
  study.erase("database");
  return study;
}

// The optimum `tandem optimize` finds with the required static margin set in the config.
double optimize_at(double required_static_margin) {
  json config = ConfigDocument::load(source("configs/wigeon_optimize.json"))->json();
  config["wing_placement"]["required_static_margin"] = required_static_margin;
  config["optimization"]["backend"] = "ipopt";
  config.erase("cruise_control");
  config["optimization"].erase("checked_at_optimum");
  const std::string out = tandem::testing::write_temp("", ".optimum.json");
  const auto run = tandem::testing::run_tandem(
      "-q optimize " + tandem::testing::write_temp(config.dump()) + " -o " + out);
  REQUIRE(run.exit_code == 0);
  return json::parse(tandem::testing::read_file(out))["objective"]["value"].get<double>();
}

}  // namespace

TEST_CASE("A study of optimisations records the optimum tandem optimize finds at each case",
          "[sweep][optimize]") {
  const Study study = make_study(registry(), trade_study({0.0, 0.04}), "trade.json");
  CHECK(study.mode == RunMode::optimize);
  CHECK(std::string(to_string(study.mode)) == "optimize");
  REQUIRE(study.optimization != nullptr);
  CHECK(study.optimization->backend == "ipopt");  // the study's patch over the base's nlopt
  const std::vector<CaseResult> cases = run_all(study, 2);
  REQUIRE(cases.size() == 2);
  std::size_t objective = study.outputs.size();
  for (std::size_t i = 0; i < study.outputs.size(); ++i)
    if (study.outputs[i].column == "wing.cruise_induced_drag_coefficient") objective = i;
  REQUIRE(objective < study.outputs.size());
  for (const CaseResult& c : cases) {
    INFO("case " << c.index << ": " << c.message);
    CHECK(c.status == "converged");
    CHECK(c.iterations > 10);  // design convergences of the optimisation
  }
  // The same optimisation from the same start: the same optimum, to the last bit.
  CHECK(cases[0].outputs[objective] == optimize_at(0.0));
  CHECK(cases[1].outputs[objective] == optimize_at(0.04));
  // A tighter requirement costs drag (the multiplier of wing.static_stability is positive).
  CHECK(cases[1].outputs[objective] > cases[0].outputs[objective]);
}

TEST_CASE("A study of optimisations refuses what it cannot run", "[sweep][optimize]") {
  SECTION("a discipline the base checks at the optimum, not left out") {
    json study = trade_study({0.0});
    study.erase("without");
    CHECK_THROWS_WITH(make_study(registry(), study, "trade.json"),
                      Catch::Contains("/run") && Catch::Contains("\"cruise_control\"") &&
                          Catch::Contains("\"without\": [\"cruise_control\"]"));
  }
  SECTION("a design variable as a study input") {
    json study = trade_study({0.0});
    study["inputs"] = {{{"name", "wing.area_ratio"}, {"values", {0.9, 1.0}}}};
    CHECK_THROWS_WITH(make_study(registry(), study, "trade.json"),
                      Catch::Contains("/inputs/0") && Catch::Contains("wing.area_ratio") &&
                          Catch::Contains("is a design variable of the optimisation"));
  }
  SECTION("a base config without an optimization section") {
    json study = trade_study({0.0});
    study["base_config"] = wigeon_base();
    study.erase("optimization");
    CHECK_THROWS_WITH(make_study(registry(), study, "trade.json"),
                      Catch::Contains("/run") && Catch::Contains("has none"));
  }
  SECTION("a bad key in the study's optimization patch") {
    json study = trade_study({0.0});
    study["optimization"] = {{"backend", "ipopt"}, {"max_evaluation", 10}};
    CHECK_THROWS_WITH(
        make_study(registry(), study, "trade.json"),
        Catch::Contains("/optimization/max_evaluation") && Catch::Contains("max_evaluations"));
  }
}
