// Uncertainty studies (issue 24) through the real command: the Wigeon study, and bad uncertain
// input.
#include <sqlite3.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/errors.hpp"
#include "core/registry.hpp"
#include "disciplines/all.hpp"
#include "optimizers/sweep/distributions.hpp"
#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/statistics.hpp"
#include "optimizers/sweep/study.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/study_fixtures.hpp"
#include "tests/support/uncertainty_fixtures.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::sweep;
using nlohmann::json;
namespace fs = std::filesystem;
using namespace tandem::testing::uncertainty_fixtures;

TEST_CASE("the Wigeon uncertainty study reads, and a small copy runs through tandem sweep",
          "[uncertainty][wigeon]") {
  const auto shipped = tandem::testing::source_path("configs/studies/wigeon_uncertainty.json");
  static const Registry registry = make_registry();  // the study's problem keeps pointers into it
  const Study study = read_study(registry, shipped);
  CHECK(study.uncertainty);
  CHECK(study.saltelli);
  CHECK(study.case_count == study.samples * (study.inputs.size() + 2));
  for (const auto& input : study.inputs) CHECK(input.distribution.has_value());

  // Three Saltelli rows of the same study (27 designs, controllers tuned), on two threads.
  json small = json::parse(tandem::testing::read_file(shipped));
  small["base_config"] = tandem::testing::wigeon::config_path();
  small["design"]["samples"] = 3;
  const auto dir = temp_dir();
  const auto path = dir / "wigeon_small.json";
  std::ofstream(path) << small.dump();
  const auto db = dir / "wigeon_small.sqlite";
  const auto result = run_sweep(path.string() + " --db " + db.string() + " -j 2");
  INFO(result.out << result.err);
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Catch::Contains("probability that each requirement holds"));
  CHECK_THAT(result.out, Catch::Contains("wing.static_stability"));
  CHECK_THAT(result.out, Catch::Contains("Sobol indices"));
  // Run again: nothing to do, the same statistics.
  const auto again = run_sweep(path.string() + " --db " + db.string());
  CHECK(again.exit_code == 0);
  CHECK_THAT(again.out, Catch::Contains(std::to_string(study.case_count / study.samples * 3) +
                                        " recorded before, 0 run now"));
  const auto at = [](const std::string& text) { return text.substr(text.find("uncertainty:")); };
  CHECK(at(again.out) == at(result.out));
  // The report's tables: a probability per constraint and one for all of them.
  sqlite3* handle = nullptr;
  REQUIRE(sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  REQUIRE(sqlite3_prepare_v2(handle, "SELECT COUNT(*) FROM probabilities", -1, &statement,
                             nullptr) == SQLITE_OK);
  REQUIRE(sqlite3_step(statement) == SQLITE_ROW);
  CHECK(static_cast<std::size_t>(sqlite3_column_int64(statement, 0)) ==
        study.constraints.size() + 1);
  sqlite3_finalize(statement);
  sqlite3_close(handle);
  // The plot script draws the probabilities and margins from those tables.
  const auto png = dir / "uncertainty.png";
  const std::string command = "/usr/bin/python3 " +
                              tandem::testing::source_path("scripts/plot_uncertainty.py") + " " +
                              db.string() + " " + png.string() + " > /dev/null";
  CHECK(std::system(command.c_str()) == 0);
  CHECK(fs::exists(png));
  CHECK(fs::file_size(png) > 10000);
}

TEST_CASE("bad uncertain inputs exit 2 naming the pointer, the value and the allowed range",
          "[uncertainty]") {
  const auto dir = temp_dir();
  const auto db = dir / "never.sqlite";
  auto study = [](json uncertain, json design = mc(10, 1)) {
    return json{{"base_config", tandem::testing::source_path("configs/eval/wing_placement.json")},
                {"run", {{"discipline", "wing_placement"}}},
                {"design", std::move(design)},
                {"uncertain", json::array({std::move(uncertain)})}};
  };
  const json area = {{"name", "wing.area_ratio"}};
  auto with = [&](json extra) {
    json entry = area;
    entry.update(extra);
    return entry;
  };
  struct Bad {
    json study;
    std::vector<std::string> expected;
  };
  json confidence = study(with({{"distribution", "normal"}, {"mean", 1.0}, {"sd", 0.05}}));
  confidence["statistics"] = {{"confidence", 1.5}};
  json quantiles = study(with({{"distribution", "normal"}, {"mean", 1.0}, {"sd", 0.05}}));
  quantiles["statistics"] = {{"quantiles", {0.05, -0.1}}};
  const std::vector<Bad> cases = {
      {study(with({{"distribution", "normal"}, {"mean", 1.0}, {"sd", -0.1}})),
       {"/uncertain/0/sd", "-0.1", "(0, inf)"}},
      {study(with({{"distribution", "uniform"}, {"lower", 1.2}, {"upper", 0.8}})),
       {"/uncertain/0/upper", "lower = 1.2", "upper = 0.8", "upper > lower"}},
      {study(with({{"distribution", "truncated_normal"},
                   {"mean", 1.0},
                   {"sd", 0.1},
                   {"lower", 1.1},
                   {"upper", 0.9}})),
       {"/uncertain/0/upper", "wrong order"}},
      {study(with({{"distribution", "triangular"}, {"lower", 0.8}, {"mode", 1.3}, {"upper", 1.2}})),
       {"/uncertain/0/mode", "1.3", "[0.8, 1.2]"}},
      {study(with({{"distribution", "gaussian"}, {"mean", 1.0}, {"sd", 0.1}})),
       {"/uncertain/0/distribution", "gaussian", "normal", "truncated_normal"}},
      {study(with(
           {{"distribution", "discrete"}, {"values", {0.9, 1.1}}, {"probabilities", {1.2, -0.2}}})),
       {"/uncertain/0/probabilities/0", "1.2", "[0, 1]"}},
      {study(with(
           {{"distribution", "discrete"}, {"values", {0.9, 1.1}}, {"probabilities", {0.5, 0.4}}})),
       {"/uncertain/0/probabilities", "sum to 0.9", "1"}},
      {study(with({{"distribution", "lognormal"}, {"median", 1.0}, {"log_sd", 0.0}})),
       {"/uncertain/0/log_sd", "0", "(0, inf)"}},
      {study(with({{"distribution", "normal"}, {"mean", 1.0}, {"sd", 0.1}, {"lower", 0.5}})),
       {"/uncertain/0/lower"}},
      {confidence, {"/statistics/confidence", "1.5", "(0, 1)"}},
      {quantiles, {"/statistics/quantiles/1", "-0.1", "(0, 1)"}},
      {study(with({{"distribution", "normal"}, {"mean", 1.0}, {"sd", 0.1}}), {{"type", "grid"}}),
       {"/design/type", "monte_carlo"}},
      // A normal reaches any value: its samples must stay inside the input's range.
      {study(with({{"distribution", "normal"}, {"mean", 0.0}, {"sd", 1.0}})),
       {"/uncertain/0", "wing.area_ratio", "outside the allowed range"}},
  };
  for (const auto& bad : cases) {
    const auto path = dir / "bad.json";
    std::ofstream(path) << bad.study.dump();
    const auto result = run_sweep(path.string() + " --db " + db.string());
    INFO(bad.study.dump() << "\n" << result.err);
    CHECK(result.exit_code == 2);
    for (const auto& text : bad.expected) CHECK_THAT(result.err, Catch::Contains(text));
    CHECK_FALSE(fs::exists(db));
  }
}
