// Refinement of a grid study near its requirements' boundaries (issue 25): the refined cases are
// bisections between neighbours that disagree on a requirement, recorded like any others; a
// resumed refinement equals an uninterrupted one; bad refine keys exit 2 naming the key.
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "disciplines/all.hpp"
#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/refinement.hpp"
#include "optimizers/sweep/study.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/study_fixtures.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::sweep;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const Registry& registry() { return tandem::testing::shared_registry(); }

fs::path temp_dir() { return tandem::testing::fresh_temp_dir("tandem_refine"); }

// The design-space map on a 7 x 5 grid with `levels` halvings, written to `dir`.
fs::path small_map(const fs::path& dir, int levels, const std::string& name = "map.json") {
  json study = json::parse(tandem::testing::read_file(
      tandem::testing::source_path("configs/studies/design_space_map.json")));
  study["base_config"] = tandem::testing::wigeon::config_path();
  study["inputs"][0]["linspace"]["count"] = 7;
  study["inputs"][1]["linspace"]["count"] = 5;
  study["design"]["refine"] = {{"levels", levels}};
  study.erase("database");
  const auto path = dir / name;
  std::ofstream(path) << study.dump(2);
  return path;
}

tandem::testing::CliResult run_sweep(const std::string& arguments) {
  return tandem::testing::run_tandem("sweep " + arguments + " --progress none -j 2");
}

std::vector<CaseResult> recorded(const fs::path& study_path, const fs::path& db) {
  const Study study = read_study(registry(), study_path);
  const Recorder recorder(db, study, false, "--db");
  return recorder.read_cases();
}

}  // namespace

TEST_CASE("Refined cases bisect neighbours that disagree on a requirement", "[sweep][refine]") {
  const auto dir = temp_dir();
  const auto study_path = small_map(dir, 3);
  const auto db = dir / "map.sqlite";
  const auto run = run_sweep(study_path.string() + " --db " + db.string());
  REQUIRE(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("refine level 1:") && Catch::Contains("refine level 3:"));
  const Study study = read_study(registry(), study_path);
  const auto cases = recorded(study_path, db);
  REQUIRE(cases.size() > study.case_count);
  std::map<std::vector<double>, const CaseResult*> at;
  for (const auto& c : cases) at[{c.inputs[0], c.inputs[1]}] = &c;
  const double spacing[] = {1.0 / 6.0, 6.0 / 4.0};
  std::size_t refined = 0;
  for (const auto& c : cases) {
    if (c.index < study.case_count) continue;
    ++refined;
    // The midpoint of two recorded cases along one input, at a power-of-two fraction of the
    // grid spacing, which disagree on whether some constraint holds.
    bool found = false;
    for (int axis = 0; axis < 2 && !found; ++axis) {
      for (int level = 1; level <= 3 && !found; ++level) {
        const double half = spacing[axis] / std::pow(2.0, level);
        std::vector<double> lo = {c.inputs[0], c.inputs[1]}, hi = lo;
        lo[axis] -= half;
        hi[axis] += half;
        const auto find = [&](const std::vector<double>& p) -> const CaseResult* {
          for (const auto& [key, value] : at) {
            if (std::abs(key[0] - p[0]) <= 1e-12 && std::abs(key[1] - p[1]) <= 1e-12) return value;
          }
          return nullptr;
        };
        const CaseResult* a = find(lo);
        const CaseResult* b = find(hi);
        if (a != nullptr && b != nullptr && a->index < c.index && b->index < c.index &&
            a->holds != b->holds) {
          found = true;
        }
      }
    }
    INFO("refined case " << c.index << " at (" << c.inputs[0] << ", " << c.inputs[1] << ")");
    CHECK(found);
  }
  // Pinned, ours: three levels on the 7 x 5 map add 49 cases to its 35. The count follows where the
  // model puts the boundaries (static stability, pitch control at stall); a change of the model
  // or of the bisection rule that moves it must update the pin knowingly.
  CHECK(refined == 49);
  // A second run refines nothing more: every level's cases are recorded.
  const auto again = run_sweep(study_path.string() + " --db " + db.string());
  CHECK(again.exit_code == 0);
  CHECK_THAT(again.out, Catch::Contains("refinement: " + std::to_string(refined) + " cases (" +
                                        std::to_string(refined) + " recorded before, 0 run now"));
  fs::remove_all(dir);
}

TEST_CASE("A resumed refinement equals an uninterrupted one", "[sweep][refine]") {
  const auto dir = temp_dir();
  const auto study_path = small_map(dir, 3);
  const auto whole = dir / "whole.sqlite", resumed = dir / "resumed.sqlite";
  REQUIRE(run_sweep(study_path.string() + " --db " + whole.string()).exit_code == 0);
  REQUIRE(run_sweep(study_path.string() + " --db " + resumed.string()).exit_code == 0);
  // As if stopped part-way through level 2: its later half and all of level 3 are not recorded.
  const auto full = recorded(study_path, whole);
  const Study study = read_study(registry(), study_path);
  const std::size_t refined = full.size() - study.case_count;
  const std::size_t keep = study.case_count + refined / 3;
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(resumed.c_str(), &db) == SQLITE_OK);
  const std::string sql = "DELETE FROM cases WHERE case_index >= " + std::to_string(keep);
  REQUIRE(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(db);
  REQUIRE(recorded(study_path, resumed).size() == keep);
  REQUIRE(run_sweep(study_path.string() + " --db " + resumed.string()).exit_code == 0);
  const auto again = recorded(study_path, resumed);
  REQUIRE(again.size() == full.size());
  for (std::size_t i = 0; i < full.size(); ++i) {
    CHECK(again[i].index == full[i].index);
    CHECK(again[i].hash == full[i].hash);
    CHECK(again[i].inputs == full[i].inputs);
    CHECK(again[i].holds == full[i].holds);
  }
  fs::remove_all(dir);
}

TEST_CASE("Each halving locates the static-stability boundary twice as finely", "[sweep][refine]") {
  // Along each AR_fwd row, the bracket of S_rear/S_fwd between the last unstable and the first
  // stable recorded case is the grid spacing 1/6 over 2^levels.
  const auto dir = temp_dir();
  const auto study_path = small_map(dir, 4);
  const auto db = dir / "map.sqlite";
  REQUIRE(run_sweep(study_path.string() + " --db " + db.string()).exit_code == 0);
  const Study study = read_study(registry(), study_path);
  const auto k = static_cast<std::size_t>(
      std::find(study.constraints.begin(), study.constraints.end(), "wing.static_stability") -
      study.constraints.begin());
  std::map<double, std::pair<double, double>> bracket;  // AR -> (largest unstable, smallest stable)
  for (const auto& c : recorded(study_path, db)) {
    auto& [unstable, stable] = bracket.try_emplace(c.inputs[1], -1e9, 1e9).first->second;
    if (c.holds[k] == 0 && c.inputs[0] < 1.0) unstable = std::max(unstable, c.inputs[0]);
    if (c.holds[k] == 1) stable = std::min(stable, c.inputs[0]);
  }
  int rows = 0;
  for (double ar : {4.0, 5.5, 7.0, 8.5, 10.0}) {
    const auto [unstable, stable] = bracket.at(ar);
    if (unstable < 0.0 || stable > 1e8) continue;
    INFO("AR_fwd " << ar);
    CHECK(stable - unstable == Approx(1.0 / 6.0 / 16.0).epsilon(1e-9));
    ++rows;
  }
  CHECK(rows == 5);  // the boundary crosses every AR_fwd row of the grid (paper Fig 6)
  fs::remove_all(dir);
}

TEST_CASE("Bad refine keys exit 2 naming the key", "[sweep][refine][errors]") {
  const auto dir = temp_dir();
  const auto write = [&](const std::string& name, const json& study) {
    std::ofstream(dir / name) << study.dump();
    return (dir / name).string();
  };
  json base = json::parse(tandem::testing::read_file(small_map(dir, 2)));
  json lhs = base;
  lhs["design"] = {{"type", "latin_hypercube"}, {"samples", 5}, {"refine", {{"levels", 2}}}};
  lhs["inputs"] = {{{"name", "wing.area_ratio"}, {"lower", 0.8}, {"upper", 1.2}}};
  auto run = run_sweep(write("lhs.json", lhs) + " --db " + (dir / "a.sqlite").string());
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("/design/refine") && Catch::Contains("\"grid\""));
  json zero = base;
  zero["design"]["refine"]["levels"] = 0;
  run = run_sweep(write("zero.json", zero) + " --db " + (dir / "b.sqlite").string());
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("/design/refine/levels"));
  json unknown = base;
  unknown["design"]["refine"]["constraints"] = {"wing.static_stabilty"};
  run = run_sweep(write("unknown.json", unknown) + " --db " + (dir / "c.sqlite").string());
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("/design/refine/constraints/0") &&
                          Catch::Contains("did you mean \"wing.static_stability\""));
  CHECK_FALSE(fs::exists(dir / "a.sqlite"));
  fs::remove_all(dir);
}
