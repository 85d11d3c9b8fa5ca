// Design-space sweeps (issue 10): samples, studies, the parallel runner, the SQLite record,
// interruption and resume of the real command, bad input, and every plot script.
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <thread>

#include "core/errors.hpp"
#include "core/output_file.hpp"
#include "core/result.hpp"
#include "core/version.hpp"
#include "disciplines/all.hpp"
#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/sampling.hpp"
#include "optimizers/sweep/study.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/study_fixtures.hpp"

using namespace tandem;
using namespace tandem::sweep;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const Registry& registry() { return tandem::testing::shared_registry(); }

fs::path temp_dir() { return tandem::testing::fresh_temp_dir("tandem_sweep"); }

std::string source(const std::string& relative) { return tandem::testing::source_path(relative); }

// A one-discipline study of wing_placement on the eval config (the Fig 6 set-up, small).
json wing_study(json inputs, json design = {{"type", "grid"}}) {
  return {{"base_config", source("configs/eval/wing_placement.json")},
          {"run", {{"discipline", "wing_placement"}}},
          {"design", std::move(design)},
          {"inputs", std::move(inputs)},
          {"outputs", {"wing.cm_alpha_aft_cg_per_rad", "wing.neutral_point_x_m"}}};
}

// configs/wigeon.json without its cruise_control section: the controller tuning (about 0.1 s a
// design) is not what these tests exercise, and every other discipline stays.
std::string wigeon_base() {
  static const std::string path = [] {
    json config = json::parse(tandem::testing::read_file(source("configs/wigeon.json")));
    config.erase("cruise_control");
    const auto file =
        fs::temp_directory_path() / ("tandem_sweep_wigeon_" + std::to_string(::getpid()) + ".json");
    std::ofstream(file) << config.dump(2);
    return file.string();
  }();
  return path;
}

// The full Wigeon convergence over a small Latin hypercube of the wing design variables.
json converge_study(int samples, int seed = 3) {
  return {{"base_config", wigeon_base()},
          {"run", "converge"},
          {"design", {{"type", "latin_hypercube"}, {"samples", samples}, {"seed", seed}}},
          {"inputs",
           {{{"name", "wing.area_ratio"}, {"lower", 0.8}, {"upper", 1.2}},
            {{"name", "wing.front_aspect_ratio"}, {"lower", 5.5}, {"upper", 8.0}}}},
          {"outputs", {"mass.mtom_kg", "cg.x_aft_m", "hover.thrust_to_weight"}}};
}

fs::path write_study(const fs::path& dir, const std::string& name, const json& study) {
  const auto path = dir / name;
  std::ofstream(path) << study.dump(2);
  return path;
}

std::vector<CaseResult> run_all(const Study& study, std::size_t threads) {
  std::vector<CaseResult> results;
  RunOptions options;
  options.threads = threads;
  options.sink = [&](std::span<const CaseResult> batch) {
    results.insert(results.end(), batch.begin(), batch.end());
  };
  (void)run_study(study, {}, options);
  std::sort(results.begin(), results.end(),
            [](const CaseResult& a, const CaseResult& b) { return a.index < b.index; });
  return results;
}

// Bit-identical equality, NaN equal to NaN (a failed case's outputs).
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

// Every row of a study database except the timing columns, in case order, as text.
std::vector<std::string> database_rows(const fs::path& path) {
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  REQUIRE(sqlite3_prepare_v2(db, "SELECT * FROM cases ORDER BY case_index", -1, &s, nullptr) ==
          SQLITE_OK);
  std::vector<std::string> rows;
  while (sqlite3_step(s) == SQLITE_ROW) {
    std::string row;
    for (int i = 0; i < sqlite3_column_count(s); ++i) {
      const std::string name = sqlite3_column_name(s, i);
      if (name == "seconds" || name == "recorded_at") continue;
      const auto* text = sqlite3_column_text(s, i);
      row += (text != nullptr ? reinterpret_cast<const char*>(text) : "NULL") + std::string("|");
    }
    rows.push_back(row);
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return rows;
}

std::size_t row_count(const fs::path& path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return 0;
  }
  sqlite3_busy_timeout(db, 1000);
  sqlite3_stmt* s = nullptr;
  std::size_t count = 0;
  if (sqlite3_prepare_v2(db, "SELECT COUNT(*) FROM cases", -1, &s, nullptr) == SQLITE_OK &&
      sqlite3_step(s) == SQLITE_ROW) {
    count = static_cast<std::size_t>(sqlite3_column_int64(s, 0));
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return count;
}

// Runs `tandem sweep ARGUMENTS` and returns its exit code.
int run_sweep(const std::string& arguments) {
  const std::string command = std::string(TANDEM_EXECUTABLE) + " sweep " + arguments +
                              " --progress none > /dev/null 2>&1 < /dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

tandem::testing::CliResult run_sweep_captured(const std::string& arguments) {
  const auto dir = temp_dir();
  const std::string command = std::string(TANDEM_EXECUTABLE) + " sweep " + arguments +
                              " --progress none > " + (dir / "out").string() + " 2> " +
                              (dir / "err").string() + " < /dev/null";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, tandem::testing::read_file(dir / "out"),
          tandem::testing::read_file(dir / "err")};
}

// Starts `tandem sweep STUDY --db DB` (one thread, no output) in a child process and waits until
// the database holds a case; returns the child's pid.
pid_t start_sweep(const fs::path& study, const fs::path& db) {
  std::fflush(nullptr);  // else the child flushes a copy of the buffered output
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::string db_arg = db.string();
    const std::string study_arg = study.string();
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execl(TANDEM_EXECUTABLE, TANDEM_EXECUTABLE, "sweep", study_arg.c_str(), "-j", "1", "--db",
          db_arg.c_str(), "--progress", "none", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (row_count(db) == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pid;
}

// Starts `tandem sweep`, waits until the database holds some cases (and not all), sends `signal`.
int interrupt_sweep(const fs::path& study, const fs::path& db, int signal_number,
                    std::size_t total) {
  const pid_t pid = start_sweep(study, db);
  ::kill(pid, signal_number);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::size_t recorded = row_count(db);
  CHECK(recorded > 0);
  CHECK(recorded < total);  // part-way: the test would be vacuous otherwise
  return status;
}

std::string file_bytes(const fs::path& path) { return tandem::testing::read_file(path); }

bool python_has_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, numpy' > /dev/null 2>&1") == 0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Samples

TEST_CASE("linspace includes both ends and full_factorial varies the first input slowest",
          "[sweep][sampling]") {
  CHECK(linspace(1.0, 2.0, 5) == std::vector<double>{1.0, 1.25, 1.5, 1.75, 2.0});
  CHECK(linspace(3.0, 9.0, 1) == std::vector<double>{3.0});
  const Points grid = full_factorial({{1.0, 2.0}, {10.0, 20.0, 30.0}});
  REQUIRE(grid.size() == 6);
  CHECK(grid[0] == std::vector<double>{1.0, 10.0});
  CHECK(grid[2] == std::vector<double>{1.0, 30.0});
  CHECK(grid[3] == std::vector<double>{2.0, 10.0});
  CHECK(grid[5] == std::vector<double>{2.0, 30.0});
}

TEST_CASE("Latin hypercube: one point per stratum in every dimension, reproducible by seed",
          "[sweep][sampling]") {
  const std::size_t n = 50;
  const Points a = latin_hypercube(n, 3, 7);
  for (std::size_t d = 0; d < 3; ++d) {
    std::set<std::size_t> strata;
    for (const auto& p : a) {
      REQUIRE(p[d] >= 0.0);
      REQUIRE(p[d] < 1.0);
      strata.insert(static_cast<std::size_t>(p[d] * static_cast<double>(n)));
    }
    CHECK(strata.size() == n);
  }
  CHECK(latin_hypercube(n, 3, 7) == a);
  CHECK(latin_hypercube(n, 3, 8) != a);
}

TEST_CASE("Sobol matches the Joe-Kuo sequence (scipy.stats.qmc.Sobol, scramble=False)",
          "[sweep][sampling]") {
  // Reference points: scipy 1.10.1, Sobol(d=12, scramble=False).random(64), times 64 (exact).
  const Points p = sobol(64, 12, 0);
  auto scaled = [&](std::size_t i) {
    std::vector<int> row;
    for (const double v : p[i]) row.push_back(static_cast<int>(std::lround(v * 64.0)));
    return row;
  };
  CHECK(scaled(0) == std::vector<int>(12, 0));
  CHECK(scaled(1) == std::vector<int>(12, 32));
  CHECK(scaled(7) == std::vector<int>{8, 40, 24, 8, 8, 24, 40, 40, 40, 56, 40, 8});
  CHECK(scaled(13) == std::vector<int>{52, 44, 52, 4, 28, 60, 36, 36, 36, 28, 52, 60});
  CHECK(scaled(31) == std::vector<int>{2, 34, 58, 62, 62, 50, 22, 34, 10, 38, 2, 22});
  CHECK(scaled(50) == std::vector<int>{53, 31, 35, 25, 43, 53, 1, 45, 17, 57, 47, 23});
  CHECK(scaled(63) == std::vector<int>{1, 51, 23, 29, 55, 9, 37, 9, 53, 37, 27, 43});
}

TEST_CASE("a seeded Sobol digital shift is reproducible and keeps one point per 1/n interval",
          "[sweep][sampling]") {
  const Points a = sobol(16, 4, 42);
  CHECK(sobol(16, 4, 42) == a);
  CHECK(sobol(16, 4, 43) != a);
  CHECK(a != sobol(16, 4, 0));
  for (std::size_t d = 0; d < 4; ++d) {
    std::set<int> cells;
    for (const auto& point : a) cells.insert(static_cast<int>(point[d] * 16.0));
    CHECK(cells.size() == 16);  // the (0, m, s)-net property survives the shift
  }
  CHECK_THROWS_AS(sobol(4, kSobolMaxDimensions + 1, 0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Studies and the runner

TEST_CASE("a one-discipline grid gives the values of the same points run one by one",
          "[sweep][study]") {
  const auto dir = temp_dir();
  const json study_json = wing_study(
      {{{"name", "wing.area_ratio"}, {"values", {0.8, 1.0, 1.3}}},
       {{"name", "/front_aspect_ratio"}, {"linspace", {{"from", 5}, {"to", 8}, {"count", 4}}}}});
  const Study study = read_study(registry(), write_study(dir, "grid.json", study_json));
  REQUIRE(study.case_count == 12);
  const auto cases = all_cases(study);
  // The JSON pointer was resolved to the input's name.
  CHECK(study.inputs[1].names == std::vector<std::string>{"wing.front_aspect_ratio"});
  const auto results = run_all(study, 2);
  REQUIRE(results.size() == 12);

  const Problem single =
      assemble_single(*registry().find("wing_placement"),
                      ConfigDocument::load(source("configs/eval/wing_placement.json")));
  for (const auto& r : results) {
    std::vector<double> values = single.start;
    set_parameter(single, values, "wing.area_ratio", cases[r.index][0]);
    set_parameter(single, values, "wing.front_aspect_ratio", cases[r.index][1]);
    single.model->run(values);
    CHECK(r.status == "evaluated");
    CHECK(r.outputs[0] == values[single.model->variable("wing.cm_alpha_aft_cg_per_rad").start]);
    CHECK(r.outputs[1] == values[single.model->variable("wing.neutral_point_x_m").start]);
  }
  // The design point (S_rear/S_fwd = 1, AR_fwd = 6.8 is not on this grid; AR 6 and 7 are): the
  // Fig 6 trend, more negative C_m_alpha with a larger rear wing.
  CHECK(results[8].outputs[0] < results[4].outputs[0]);
}

TEST_CASE("a converge grid gives the values of the same designs converged one by one",
          "[sweep][study]") {
  const auto dir = temp_dir();
  json study_json = converge_study(1);
  study_json["design"] = {{"type", "grid"}};
  study_json["inputs"] = {{{"name", "wing.area_ratio"}, {"values", {0.9, 1.0}}}};
  const Study study = read_study(registry(), write_study(dir, "converge.json", study_json));
  const auto results = run_all(study, 1);
  REQUIRE(results.size() == 2);
  const auto cases = all_cases(study);

  const Problem problem = assemble_problem(registry(), ConfigDocument::load(wigeon_base()));
  for (const auto& r : results) {
    std::vector<double> values = problem.start;
    set_parameter(problem, values, "wing.area_ratio", cases[r.index][0]);
    const RunResult run = converge(problem, values);
    CHECK(r.status == "converged");
    CHECK(r.iterations == run.solve.iterations);
    CHECK(r.outputs[0] == run.values[problem.model->variable("mass.mtom_kg").start]);
    REQUIRE(r.margins.size() == run.constraints.size());
    for (std::size_t c = 0; c < r.margins.size(); ++c) {
      CHECK(same(r.margins[c], run.constraints[c].margin));
      CHECK(study.constraints[c] == run.constraints[c].name);
    }
  }
  // The base design (area ratio 1) is the Wigeon, which holds every constraint
  // (configs/wigeon.json converges with every constraint satisfied).
  for (const int h : results[1].holds) CHECK(h == 1);
}

TEST_CASE("\"without\" leaves a discipline out: the same cases as a base config without it",
          "[sweep][study]") {
  const auto dir = temp_dir();
  json study_json = converge_study(3);
  const Study reference = read_study(registry(), write_study(dir, "reference.json", study_json));
  study_json["base_config"] = source("configs/wigeon.json");
  study_json["without"] = {"cruise_control"};
  const Study without = read_study(registry(), write_study(dir, "without.json", study_json));
  CHECK_FALSE(without.problem->model->find("control.heading_closed_loop_damping"));
  const auto expected = run_all(reference, 1);
  const auto got = run_all(without, 1);
  REQUIRE(got.size() == expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    CHECK(got[i].status == "converged");
    CHECK(got[i].outputs == expected[i].outputs);
  }

  struct Bad {
    json without;
    std::string pointer;
    std::string message;
  };
  const std::vector<Bad> cases = {
      {{"cruise_contrl"}, "/without/0", "did you mean \"cruise_control\""},
      {{1}, "/without/0", "expected a discipline name"},
      {json::array(), "/without", ""},
  };
  for (const auto& bad : cases) {
    study_json["without"] = bad.without;
    INFO(bad.without.dump());
    CHECK_THROWS_WITH(read_study(registry(), write_study(dir, "bad.json", study_json)),
                      Catch::Contains(bad.pointer) && Catch::Contains(bad.message));
  }
  // A section the base config lacks, and a one-discipline study, are refused by name.
  study_json["base_config"] = wigeon_base();
  study_json["without"] = {"cruise_control"};
  CHECK_THROWS_WITH(read_study(registry(), write_study(dir, "bad.json", study_json)),
                    Catch::Contains("/without/0") && Catch::Contains("no section"));
  json one = wing_study({{{"name", "wing.area_ratio"}, {"values", {1.0}}}});
  one["without"] = {"cruise_control"};
  CHECK_THROWS_WITH(read_study(registry(), write_study(dir, "bad.json", one)),
                    Catch::Contains("/without") && Catch::Contains("one discipline"));
}

TEST_CASE("results do not depend on the thread count, values and order alike", "[sweep][study]") {
  const auto dir = temp_dir();
  const Study study = read_study(registry(), write_study(dir, "lhs.json", converge_study(24)));
  const auto one = run_all(study, 1);
  const auto two = run_all(study, 2);
  const auto four = run_all(study, 4);
  REQUIRE(one.size() == 24);
  REQUIRE(two.size() == 24);
  REQUIRE(four.size() == 24);
  for (std::size_t i = 0; i < one.size(); ++i) {
    for (const auto* other : {&two, &four}) {
      const CaseResult& r = (*other)[i];
      CHECK(r.index == one[i].index);
      CHECK(r.hash == one[i].hash);
      CHECK(r.status == one[i].status);
      CHECK(r.iterations == one[i].iterations);
      for (std::size_t k = 0; k < r.outputs.size(); ++k)
        CHECK(same(r.outputs[k], one[i].outputs[k]));
      for (std::size_t k = 0; k < r.margins.size(); ++k)
        CHECK(same(r.margins[k], one[i].margins[k]));
    }
  }
}

TEST_CASE("tied inputs take one value, and fixed values apply to every case", "[sweep][study]") {
  // The Fig 26 study itself: x_cg swept with cg.hover_x_fwd_m = cg.hover_x_aft_m, thrust held
  // fixed.
  const Study study = read_study(registry(), source("configs/studies/fig26_acai_cg.json"));
  REQUIRE(study.inputs[0].names ==
          std::vector<std::string>{"cg.hover_x_fwd_m", "cg.hover_x_aft_m"});
  REQUIRE(study.outputs[0].column == "hover.acai_nominal");
  const auto results = run_all(study, 2);
  const auto cases = all_cases(study);
  const auto x = [&](std::size_t i) { return cases[i][0]; };
  // Both tied inputs are recorded with the swept value.
  CHECK(results[3].inputs == std::vector<double>{x(3), x(3)});
  // The ACAI is symmetric about the middle of the rotor lines (0.5 and 6.1 m, paper IV): the
  // rotor layout is symmetric fore and aft. Relative 1e-9: only round-off differs.
  const std::size_t n = results.size();
  for (std::size_t i = 0; i < n / 2; ++i) {
    CHECK(std::abs(x(i) + x(n - 1 - i) - 6.6) < 1e-12);
    CHECK(results[i].outputs[0] ==
          Approx(results[n - 1 - i].outputs[0]).epsilon(1e-9).margin(1e-9));
  }
  // Best controllability with the CG midway between the wings (paper IV on Fig 26).
  const auto best =
      std::max_element(results.begin(), results.end(),
                       [](const auto& a, const auto& b) { return a.outputs[0] < b.outputs[0]; });
  CHECK(std::abs(x(best->index) - 3.3) < 0.6);
}

TEST_CASE("the Wigeon ACAI at x_cg = 2.604 m and k_mu = 0.1 from the Fig 27 study",
          "[sweep][study]") {
  const Study study = read_study(registry(), source("configs/studies/fig27_acai_k_mu.json"));
  const auto results = run_all(study, 2);
  const auto cases = all_cases(study);
  for (const auto& r : results) {
    if (std::abs(cases[r.index][0] - 0.1) < 1e-12) {
      // wigeon.md section 2: ACAI about 714 at x_cg = 2.604 m (the paper's 350.0 does not
      // reproduce). 0.1 %: the reference gives the value to three digits.
      CHECK(r.outputs[0] == Approx(714.0).epsilon(1e-3));
    }
    if (cases[r.index][0] == 0.0) {
      CHECK(r.outputs[0] <= 0.0);  // paper IV: uncontrollable at k_mu = 0
    }
  }
}

TEST_CASE("progress lines: a bar on a terminal, plain text otherwise", "[sweep][progress]") {
  Progress p{.done = 120,
             .total = 400,
             .skipped = 20,
             .failed = 2,
             .elapsed_s = 1.0,
             .rate_per_s = 100.0,
             .finished = false};
  const std::string bar = progress_text(p, true);
  CHECK_THAT(bar, Catch::Contains("[#########---------------------] 120/400 (30%)"));
  CHECK_THAT(bar, Catch::Contains("100 cases/s, 0:03 left, 2 failed"));
  CHECK(progress_text(p, false) == "sweep: 120/400 cases (30%), 100 cases/s, 3 s left, 2 failed");
  p.rate_per_s = 0.0;  // nothing finished yet in this run
  CHECK_THAT(progress_text(p, true), Catch::Contains("--:-- left"));
  CHECK_THAT(progress_text(p, false), Catch::Contains("time left unknown"));
  p.done = 400;
  p.finished = true;
  CHECK_THAT(progress_text(p, false), Catch::Contains("done in 1 s"));
}

// ---------------------------------------------------------------------------------------------
// Recording and resume

TEST_CASE("the recorder resumes: recorded cases are skipped, none is written twice",
          "[sweep][recorder]") {
  const auto dir = temp_dir();
  const Study study = read_study(
      registry(),
      write_study(dir, "s.json",
                  wing_study({{{"name", "wing.area_ratio"},
                               {"linspace", {{"from", 0.5}, {"to", 1.5}, {"count", 30}}}}})));
  const auto db = dir / "s.sqlite";
  {
    Recorder recorder(db, study, false, "--db");
    auto results = run_all(study, 1);
    results.resize(11);
    recorder.write(results);
  }
  Recorder recorder(db, study, false, "--db");
  const auto recorded = recorder.recorded_hashes();
  CHECK(recorded.size() == 11);
  RunOptions options;
  options.threads = 2;
  options.sink = [&](std::span<const CaseResult> batch) { recorder.write(batch); };
  const RunSummary summary = run_study(study, recorded, options);
  CHECK(summary.skipped == 11);
  CHECK(summary.run == 19);
  CHECK(!summary.interrupted);
  CHECK(recorder.case_count() == 30);
  CHECK(recorder.metadata("engine_version") == kVersion);
  CHECK(recorder.metadata("study_hash") == study.study_hash);
  // Writing a recorded case again fails as a whole (UNIQUE hash) and leaves the table as it was.
  auto again = run_all(study, 1);
  again.resize(2);
  again[0].index = 1000;  // a new row, then a duplicate one in the same transaction
  CHECK_THROWS(recorder.write(again));
  CHECK(recorder.case_count() == 30);

  std::ostringstream csv;
  recorder.export_csv(csv);
  const std::string text = csv.str();
  CHECK_THAT(text, Catch::Contains("case_index,case_hash,status,iterations,message,seconds,"
                                   "recorded_at,wing.area_ratio,wing.cm_alpha_aft_cg_per_rad"));
  CHECK(std::count(text.begin(), text.end(), '\n') == 31);
}

TEST_CASE("study hashes are those the databases of earlier versions hold", "[sweep][recorder]") {
  // Recorded by /work/baseline/tandem (commit 72336f8, before issue 20 split make_study): a
  // changed hash would refuse every existing database as another study.
  const std::pair<const char*, const char*> recorded[] = {
      {"configs/studies/fig10_elevon_cm.json", "a0de621e6f3d0df6"},
      {"configs/studies/fig02_loading.json", "80c5d7495e43d109"},
      {"configs/studies/wigeon_lhs.json", "ad3acab5a45fb3c2"},
      {"configs/studies/wigeon_uncertainty.json", "f5eeaeb52825cdbd"}};
  for (const auto& [study, hash] : recorded) {
    INFO(study);
    CHECK(read_study(registry(), source(study)).study_hash == hash);
  }
}

TEST_CASE("a changed study is refused and the database left untouched, unless restarted",
          "[sweep][recorder]") {
  const auto dir = temp_dir();
  json study_json = wing_study({{{"name", "wing.area_ratio"}, {"values", {0.9, 1.0, 1.1}}}});
  const Study study = read_study(registry(), write_study(dir, "s.json", study_json));
  const auto db = dir / "s.sqlite";
  {
    Recorder recorder(db, study, false, "--db");
    recorder.write(run_all(study, 1));
  }
  const std::string before = file_bytes(db);
  // A note does not change the study; a value does.
  study_json["note"] = "free text";
  CHECK_NOTHROW(
      Recorder(db, read_study(registry(), write_study(dir, "s.json", study_json)), false, "--db"));
  study_json["inputs"][0]["values"] = {0.9, 1.0, 1.2};
  const Study changed = read_study(registry(), write_study(dir, "s.json", study_json));
  CHECK_THROWS_WITH(Recorder(db, changed, false, "--db"),
                    Catch::Contains("different study") && Catch::Contains("--restart"));
  CHECK(file_bytes(db) == before);
  Recorder restarted(db, changed, true, "--db");
  CHECK(restarted.case_count() == 0);
  CHECK(restarted.metadata("study_hash") == changed.study_hash);
}

TEST_CASE("a file that is not a study database is refused and not modified", "[sweep][recorder]") {
  const auto dir = temp_dir();
  const Study study = read_study(
      registry(),
      write_study(dir, "s.json", wing_study({{{"name", "wing.area_ratio"}, {"values", {1.0}}}})));
  const auto path = dir / "notes.txt";
  std::ofstream(path) << "my precious notes\n";
  CHECK_THROWS_WITH(Recorder(path, study, false, "--db"),
                    Catch::Contains("not a tandem study database"));
  CHECK(file_bytes(path) == "my precious notes\n");
  CHECK_THROWS_WITH(Recorder(path, study, true, "--db"),
                    Catch::Contains("not a tandem study database"));
  CHECK(file_bytes(path) == "my precious notes\n");
  CHECK_THROWS_WITH(Recorder(dir / "missing" / "s.sqlite", study, false, "--db"),
                    Catch::Contains("cannot open the study database"));
}

// ---------------------------------------------------------------------------------------------
// The command: interruption, resume, bad input

TEST_CASE("SIGINT and SIGKILL part-way, then resume, equal an uninterrupted run",
          "[sweep][cli][resume]") {
  const auto dir = temp_dir();
  const std::size_t total = 400;
  const auto study = write_study(dir, "lhs.json", converge_study(static_cast<int>(total)));
  const auto reference = dir / "reference.sqlite";
  REQUIRE(run_sweep(study.string() + " -j 2 --db " + reference.string()) == 0);
  const auto expected = database_rows(reference);
  REQUIRE(expected.size() == total);

  SECTION("Ctrl-C finishes the cases in flight, records them and exits 130") {
    const auto db = dir / "sigint.sqlite";
    const int status = interrupt_sweep(study, db, SIGINT, total);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    REQUIRE(run_sweep(study.string() + " -j 2 --db " + db.string()) == 0);
    CHECK(database_rows(db) == expected);
  }
  SECTION("SIGKILL loses at most the uncommitted batch, never a half-written row") {
    const auto db = dir / "sigkill.sqlite";
    const int status = interrupt_sweep(study, db, SIGKILL, total);
    CHECK(WIFSIGNALED(status));
    REQUIRE(run_sweep(study.string() + " -j 1 --db " + db.string()) == 0);
    CHECK(database_rows(db) == expected);
  }
}

TEST_CASE("bad input exits 2 naming the key, and an existing database is never damaged",
          "[sweep][cli][errors]") {
  const auto dir = temp_dir();
  const auto db = dir / "kept.sqlite";
  const auto good = write_study(
      dir, "good.json", wing_study({{{"name", "wing.area_ratio"}, {"values", {0.9, 1.1}}}}));
  REQUIRE(run_sweep(good.string() + " --db " + db.string()) == 0);
  const std::string before = file_bytes(db);

  struct Bad {
    json study;
    std::string pointer;
    std::string message;
  };
  const std::vector<Bad> cases = {
      {wing_study({{{"name", "wing.area_ration"}, {"values", {1.0}}}}), "/inputs/0/name",
       "did you mean \"wing.area_ratio\""},
      {wing_study({{{"name", "wing.neutral_point_x_m"}, {"values", {1.0}}}}), "/inputs/0/name",
       "computed by the model"},
      {wing_study({{{"name", "wing.area_ratio"},
                    {"linspace", {{"from", 1.0}, {"to", 1.0}, {"count", 5}}}}}),
       "/inputs/0/linspace", "empty range"},
      {wing_study({{{"name", "wing.area_ratio"}, {"lower", 1.2}, {"upper", 0.8}}},
                  {{"type", "sobol"}, {"samples", 8}}),
       "/inputs/0/upper", "empty range"},
      {wing_study({{{"name", "wing.area_ratio"}, {"lower", 0.8}, {"upper", 1.2}}},
                  {{"type", "latin_hypercube"}, {"samples", 0}}),
       "/design/samples", "0"},
      {wing_study({{{"name", "wing.area_ratio"}, {"values", json::array()}}}), "/inputs/0/values",
       ""},
      {wing_study({{{"name", "wing.area_ratio"}, {"values", {-1.0}}}}), "/inputs/0",
       "outside the allowed range"},
      {wing_study({{{"name", "wing.area_ratio"}, {"values", {1.0, 1.0}}}}), "/inputs", "twice"},
      {wing_study({{{"name", "wing.area_ratio"}, {"values", {1.0}}}}, {{"type", "grdi"}}),
       "/design/type", "grid"},
  };
  for (const auto& bad : cases) {
    const auto path = write_study(dir, "bad.json", bad.study);
    const auto result = run_sweep_captured(path.string() + " --db " + db.string());
    INFO(bad.study.dump());
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Catch::Contains(bad.pointer));
    CHECK_THAT(result.err, Catch::Contains(bad.message));
    CHECK(file_bytes(db) == before);
  }
  // Unwritable outputs: a missing directory for the database or the CSV.
  auto result =
      run_sweep_captured(good.string() + " --db " + (dir / "no/such/dir.sqlite").string());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains("--db") && Catch::Contains("does not exist"));
  result = run_sweep_captured(good.string() + " --db " + db.string() + " --csv " +
                              (dir / "no/such/out.csv").string());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains("--csv"));
  result = run_sweep_captured(good.string() + " --db " + db.string() + " -j 0");
  CHECK(result.exit_code == 2);
  CHECK(file_bytes(db) == before);
  // A changed study on the same database: refused, the database unchanged.
  const auto changed = write_study(
      dir, "good.json", wing_study({{{"name", "wing.area_ratio"}, {"values", {0.9, 1.2}}}}));
  result = run_sweep_captured(changed.string() + " --db " + db.string());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains("--restart"));
  CHECK(file_bytes(db) == before);
  // The same study again: nothing to do, exit 0.
  std::ofstream(good) << wing_study({{{"name", "wing.area_ratio"}, {"values", {0.9, 1.1}}}}).dump();
  result = run_sweep_captured(good.string() + " --db " + db.string() + " --csv " +
                              (dir / "kept.csv").string());
  CHECK(result.exit_code == 0);
  CHECK_THAT(result.out, Catch::Contains("2 recorded before, 0 run now"));
  CHECK(fs::exists(dir / "kept.csv"));
}

// ---------------------------------------------------------------------------------------------
// Hostile input and faults (issue 21): outputs that would destroy inputs, two writers on one
// database, a signal while the database is created

namespace {

// The study hash recorded in a database, or "" when it is not a readable study database. Opened
// for writing, as the next run would: a run killed inside a transaction leaves a journal that
// SQLite rolls back on opening.
std::string recorded_study_hash(const fs::path& path) {
  sqlite3* db = nullptr;
  std::string hash;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT value FROM metadata WHERE key = 'study_hash'", -1, &s,
                           nullptr) == SQLITE_OK &&
        sqlite3_step(s) == SQLITE_ROW) {
      hash = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    }
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return hash;
}

// The names in `dir` that start with `prefix`.
std::vector<std::string> names_starting(const fs::path& dir, const std::string& prefix) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(prefix)) names.push_back(name);
  }
  return names;
}

}  // namespace

TEST_CASE("class 1: no output of a sweep is an input of the same run", "[sweep][cli][outputs]") {
  const auto dir = temp_dir();
  const auto base = dir / "base.json";
  fs::copy_file(source("configs/eval/wing_placement.json"), base);
  json study_json = wing_study({{{"name", "wing.area_ratio"}, {"values", {0.9, 1.1}}}});
  study_json["base_config"] = base.string();
  const auto study = write_study(dir, "study.json", study_json);
  const std::string study_bytes = file_bytes(study);
  const std::string base_bytes = file_bytes(base);
  const auto db = dir / "a.sqlite";
  const auto refused = [&](const std::string& arguments, const std::string& option,
                           const std::string& path, const std::string& why) {
    const auto result = run_sweep_captured(study.string() + " " + arguments);
    INFO(arguments);
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Catch::Contains(option + ": " + path) && Catch::Contains(why));
    CHECK(file_bytes(study) == study_bytes);
    CHECK(file_bytes(base) == base_bytes);
  };

  SECTION("--csv on the database, before and after it exists, and through a hard link") {
    refused("--db " + db.string() + " --csv " + db.string(), "--csv", db.string(),
            "is the study database");
    CHECK(!fs::exists(db));  // refused before the database is touched
    REQUIRE(run_sweep(study.string() + " --db " + db.string()) == 0);
    const std::string db_bytes = file_bytes(db);
    refused("--db " + db.string() + " --csv " + db.string(), "--csv", db.string(),
            "is the study database");
    const auto link = dir / "link.sqlite";
    fs::create_hard_link(db, link);
    refused("--db " + db.string() + " --csv " + link.string(), "--csv", link.string(),
            "is the study database");
    // The same file by another spelling.
    refused("--db " + db.string() + " --csv " + (dir / "." / "a.sqlite").string(), "--csv",
            (dir / "." / "a.sqlite").string(), "is the study database");
    refused("--db " + db.string() + " --csv " + Recorder::lock_path(db).string(), "--csv",
            Recorder::lock_path(db).string(), "lock file of the study database");
    CHECK(file_bytes(db) == db_bytes);
    CHECK(recorded_study_hash(db) != "");
  }
  SECTION("--csv or --db on the study file or its base config, also through a symlink") {
    refused("--db " + db.string() + " --csv " + study.string(), "--csv", study.string(),
            "is the study file");
    refused("--db " + db.string() + " --csv " + base.string(), "--csv", base.string(),
            "is the base config of the study");
    refused("--db " + study.string(), "--db", study.string(), "is the study file");
    refused("--db " + base.string(), "--db", base.string(), "is the base config of the study");
    // A file the base config extends.
    const auto child = dir / "child.json";
    std::ofstream(child) << R"({"extends": "base.json"})";
    auto extending = study_json;
    extending["base_config"] = child.string();
    const auto extending_study = write_study(dir, "extending.json", extending);
    const auto result = run_sweep_captured(extending_study.string() + " --db " + db.string() +
                                           " --csv " + base.string());
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Catch::Contains("--csv: " + base.string() +
                                           " is a file that the base config of the study extends"));
    CHECK(file_bytes(base) == base_bytes);
    const auto symlink = dir / "symlink.json";
    fs::create_symlink(base, symlink);
    refused("--db " + db.string() + " --csv " + symlink.string(), "--csv", symlink.string(),
            "is the base config of the study");
    CHECK(!fs::exists(db));
  }
  SECTION("empty, standard output or a directory is refused for the database") {
    refused("--db \"\"", "--db", "", "the output path is empty");
    refused("--db -", "--db", "\"-\"", "cannot be used here");
    refused("--db " + dir.string(), "--db", dir.string(), "is a directory");
    refused("--db " + db.string() + " --csv " + dir.string(), "--csv", dir.string(),
            "is a directory");
    refused("--db " + db.string() + " --csv \"\"", "--csv", "", "the output path is empty");
    auto empty_key = study_json;
    empty_key["database"] = "";
    const auto empty_study = write_study(dir, "empty_db.json", empty_key);
    const auto result = run_sweep_captured(empty_study.string());
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Catch::Contains(empty_study.string() + ": /database: the output path "
                                                                  "is empty"));
    CHECK(names_starting(dir, "a.sqlite").empty());  // no database, no lock file
  }
  SECTION("--csv - writes the CSV to standard output and the summary to standard error") {
    const auto result = run_sweep_captured(study.string() + " --db " + db.string() + " --csv -");
    CHECK(result.exit_code == 0);
    CHECK(result.out.starts_with("case_index,case_hash,status,"));
    CHECK(std::count(result.out.begin(), result.out.end(), '\n') == 3);  // header and two cases
    CHECK_THAT(result.err, Catch::Contains("2 cases (0 recorded before, 2 run now") &&
                               Catch::Contains("csv: standard output"));
    CHECK(!fs::exists("-"));
  }
  SECTION("the CSV replaces an old one whole, and leaves no temporary file") {
    const auto csv = dir / "out.csv";
    std::ofstream(csv) << "an old export\n";
    fs::permissions(csv, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    REQUIRE(run_sweep(study.string() + " --db " + db.string() + " --csv " + csv.string()) == 0);
    CHECK(file_bytes(csv).starts_with("case_index,"));
    CHECK(fs::status(csv).permissions() ==
          (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
    CHECK(names_starting(dir, ".").empty());
  }
}

TEST_CASE("class 2: one writer per database, a second is refused naming the database",
          "[sweep][cli][lock]") {
  const auto dir = temp_dir();
  json study_json = wing_study({{{"name", "wing.area_ratio"}, {"values", {0.9, 1.0, 1.1}}}});
  const auto study_path = write_study(dir, "s.json", study_json);
  const Study study = read_study(registry(), study_path);
  const auto db = dir / "s.sqlite";

  SECTION("two recorders, in one process") {
    Recorder first(db, study, false, "--db");
    CHECK_THROWS_WITH(Recorder(db, study, false, "--db"),
                      Catch::StartsWith("--db: the study database " + db.string() +
                                        " is in use by another tandem sweep (process " +
                                        std::to_string(::getpid()) + ")"));
    CHECK_THROWS_WITH(Recorder(db, study, true, "--db"), Catch::Contains("in use"));
    first.write(run_all(study, 1));
    CHECK(first.case_count() == 3);
  }
  SECTION("a second tandem sweep while a first one holds the database") {
    auto first = std::make_unique<Recorder>(db, study, false, "--db");
    const std::string before = file_bytes(db);
    auto result = run_sweep_captured(study_path.string() + " --db " + db.string());
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Catch::Contains("--db: the study database " + db.string() +
                                           " is in use by another tandem sweep") &&
                               Catch::Contains("left untouched"));
    // Another study with --restart: refused the same way, nothing deleted.
    study_json["inputs"][0]["values"] = {0.8, 1.2};
    const auto other = write_study(dir, "other.json", study_json);
    result = run_sweep_captured(other.string() + " --restart --db " + db.string());
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Catch::Contains("is in use by another tandem sweep"));
    CHECK(file_bytes(db) == before);
    // Once the first writer is gone (however it ended), the next one runs.
    first.reset();
    CHECK(run_sweep(study_path.string() + " --db " + db.string()) == 0);
    CHECK(row_count(db) == 3);
  }
  SECTION("two real sweeps at once: the second is refused, the first records alone") {
    const std::size_t total = 2000;  // far more than the first runs before it is stopped
    const auto slow = write_study(dir, "slow.json", converge_study(static_cast<int>(total)));
    const pid_t pid = start_sweep(slow, db);
    const auto second = run_sweep_captured(study_path.string() + " --restart --db " + db.string());
    ::kill(pid, SIGINT);
    int status = 0;
    waitpid(pid, &status, 0);
    CHECK(second.exit_code == 2);
    CHECK_THAT(second.err, Catch::Contains(db.string() + " is in use by another tandem sweep"));
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);  // stopped by us, not by the second writer
    CHECK(row_count(db) > 0);
    CHECK(row_count(db) < total);
    CHECK(recorded_study_hash(db) == read_study(registry(), slow).study_hash);
  }
}

TEST_CASE("class 3: the database is created whole; leftovers never block a later run",
          "[sweep][cli][atomic]") {
  const auto dir = temp_dir();
  const auto study_path = write_study(
      dir, "s.json", wing_study({{{"name", "wing.area_ratio"}, {"values", {0.9, 1.0, 1.1}}}}));
  const std::string hash = read_study(registry(), study_path).study_hash;

  SECTION("SIGKILL, SIGINT or SIGTERM at any moment of start-up: no database or a valid one") {
    // Start-up (reading the study, creating the database) takes some 20-60 ms here: the delays
    // signal before, during and after the creation.
    for (const int signal_number : {SIGKILL, SIGINT, SIGTERM}) {
      const int step_ms = signal_number == SIGKILL ? 5 : 10;
      for (int delay_ms = 0; delay_ms <= 100; delay_ms += step_ms) {
        const auto db = dir / ("kill_" + std::to_string(signal_number) + "_" +
                               std::to_string(delay_ms) + ".sqlite");
        std::fflush(nullptr);  // else the child flushes a copy of the buffered output
        // The signal may come before the child has exec'd: it must meet the default action, not
        // the test framework's handlers the child inherits.
        sigset_t block, previous;
        sigemptyset(&block);
        sigaddset(&block, SIGINT);
        sigaddset(&block, SIGTERM);
        sigprocmask(SIG_BLOCK, &block, &previous);
        const pid_t pid = fork();
        if (pid == 0) {
          std::signal(SIGINT, SIG_DFL);
          std::signal(SIGTERM, SIG_DFL);
          sigprocmask(SIG_SETMASK, &previous, nullptr);
          const std::string db_arg = db.string();
          const std::string study_arg = study_path.string();
          std::freopen("/dev/null", "w", stdout);
          std::freopen("/dev/null", "w", stderr);
          execl(TANDEM_EXECUTABLE, TANDEM_EXECUTABLE, "sweep", study_arg.c_str(), "-j", "1", "--db",
                db_arg.c_str(), "--progress", "none", static_cast<char*>(nullptr));
          _exit(127);
        }
        sigprocmask(SIG_SETMASK, &previous, nullptr);
        REQUIRE(pid >= 0);
        std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
        ::kill(pid, signal_number);
        int status = 0;
        waitpid(pid, &status, 0);
        INFO("signal " << signal_number << " after " << delay_ms << " ms");
        if (fs::exists(db)) CHECK(recorded_study_hash(db) == hash);
        // Whatever the moment, the next run completes the study.
        CHECK(run_sweep(study_path.string() + " --db " + db.string()) == 0);
        CHECK(row_count(db) == 3);
      }
    }
    CHECK(names_starting(dir, ".kill_").empty());  // no temporary file is left
  }
  SECTION("a 0-byte database with a stale journal, and leftover temporary files") {
    const auto db = dir / "left.sqlite";
    std::ofstream{db};
    std::ofstream(db.string() + "-journal") << std::string(2048, 'j');
    const std::string prefix = TemporaryFile::prefix_for(db);
    std::ofstream{dir / (prefix + "123-0-1")};                       // 0-byte
    std::ofstream(dir / (prefix + "123-1-2")) << "SQLite format 3";  // partial
    std::ofstream(dir / (prefix + "123-1-2-journal")) << "partial journal";
    const auto result = run_sweep_captured(study_path.string() + " --db " + db.string());
    CHECK(result.exit_code == 0);
    CHECK_THAT(result.out, Catch::Contains("3 cases (0 recorded before, 3 run now"));
    CHECK(recorded_study_hash(db) == hash);
    CHECK(row_count(db) == 3);
    CHECK(names_starting(dir, prefix).empty());
    CHECK(!fs::exists(db.string() + "-journal"));
    // And it resumes as any database does.
    CHECK_THAT(run_sweep_captured(study_path.string() + " --db " + db.string()).out,
               Catch::Contains("3 recorded before, 0 run now"));
  }
  SECTION("a database that cannot be created leaves nothing behind") {
    if (::geteuid() == 0) return;  // root writes to a read-only directory
    fs::create_directory(dir / "ro");
    fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    const auto result =
        run_sweep_captured(study_path.string() + " --db " + (dir / "ro" / "s.sqlite").string());
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Catch::Contains("--db: " + (dir / "ro" / "s.sqlite").string()) &&
                               Catch::Contains("does not exist or is not writable"));
    fs::permissions(dir / "ro", fs::perms::owner_all);
    CHECK(fs::is_empty(dir / "ro"));
  }
}

// ---------------------------------------------------------------------------------------------
// Plot scripts

TEST_CASE("every plot script draws its figure from a small study", "[sweep][plots]") {
  if (!python_has_matplotlib()) {
    WARN("skipped: /usr/bin/python3 lacks matplotlib or numpy");
    return;
  }
  const auto dir = temp_dir();
  auto shrink = [&](const std::string& name, const json& inputs) {
    json study = json::parse(tandem::testing::read_file(source("configs/studies/" + name)));
    study["base_config"] = source("configs/studies/" + study["base_config"].get<std::string>());
    study["inputs"] = inputs;
    return write_study(dir, name, study);
  };
  const auto lin = [](double from, double to, int count) {
    return json{{"from", from}, {"to", to}, {"count", count}};
  };
  struct Plot {
    std::string script;
    fs::path study;
  };
  const std::vector<Plot> plots = {
      {"plot_fig06_cm_alpha_map.py",
       shrink("fig06_cm_alpha_map.json",
              {{{"name", "wing.area_ratio"}, {"linspace", lin(0.5, 1.8, 6)}},
               {{"name", "wing.front_aspect_ratio"}, {"linspace", lin(3, 10, 5)}}})},
      {"plot_fig04_downwash.py",
       shrink("fig04_downwash_area.json",
              {{{"name", "wing.total_area_m2"}, {"linspace", lin(12, 30, 4)}}})},
      {"plot_fig05_aft_cg.py",
       shrink("fig05_aft_cg_aspect_ratio.json",
              {{{"name", "wing.front_aspect_ratio"}, {"values", {4.0, 6.8, 10.0}}},
               {{"name", "wing.rear_aspect_ratio"}, {"values", {4.0, 6.8, 10.0}}}})},
      {"plot_fig26_acai_cg.py",
       shrink("fig26_acai_cg.json", {{{"name", {"cg.hover_x_fwd_m", "cg.hover_x_aft_m"}},
                                      {"linspace", lin(1.5, 5.1, 5)}}})},
      {"plot_fig27_acai_k_mu.py",
       shrink("fig27_acai_k_mu.json",
              {{{"name", "hover.torque_coefficient_m"}, {"linspace", lin(0, 0.2, 3)}}})},
      {"plot_fig07_tail.py",
       shrink("fig07_tail_sweep_aspect.json",
              {{{"name", "tail.sweep_trailing_edge_deg"}, {"linspace", lin(0, 50, 4)}},
               {{"name", "tail.aspect_ratio"}, {"linspace", lin(1.0, 2.0, 4)}}})},
      {"plot_fig08_rudder.py",
       shrink("fig08_tail_rudder_ratios.json",
              {{{"name", "tail.rudder_span_ratio"}, {"linspace", lin(0.7, 1.0, 4)}},
               {{"name", "tail.rudder_chord_ratio"}, {"linspace", lin(0.15, 0.4, 4)}}})},
      {"plot_fig10_elevon.py",
       shrink("fig10_elevon_cm.json",
              {{{"name", "elevon.selected_chord_ratio"}, {"linspace", lin(0.05, 0.4, 4)}},
               {{"name", "elevon.fuselage_clearance_m"}, {"linspace", lin(0, 2, 3)}}})},
      {"plot_fig12_aileron.py",
       shrink("fig12_aileron_roll_rate.json",
              {{{"name", "aileron.given_area_ratio"}, {"linspace", lin(0.05, 0.2, 4)}},
               {{"name", "aileron.given_inner_edge_fraction"}, {"linspace", lin(0.2, 0.8, 4)}}})},
  };
  for (const auto& plot : plots) {
    const auto db = dir / (plot.study.stem().string() + ".sqlite");
    REQUIRE(run_sweep(plot.study.string() + " --db " + db.string()) == 0);
    const auto png = dir / (plot.study.stem().string() + ".png");
    const std::string command = "/usr/bin/python3 " + source("scripts/" + plot.script) + " " +
                                db.string() + " " + png.string() + " > /dev/null";
    INFO(command);
    CHECK(std::system(command.c_str()) == 0);
    CHECK(fs::exists(png));
    CHECK(fs::file_size(png) > 10000);
  }
  // Fig 2 reads a converge result JSON.
  const Problem problem = assemble_problem(registry(), ConfigDocument::load(wigeon_base()));
  const RunResult run = converge(problem, problem.start);
  const auto result = dir / "result.json";
  std::ofstream(result) << result_json(problem, run).dump();
  const auto png = dir / "fig02.png";
  const std::string command = "/usr/bin/python3 " + source("scripts/plot_fig02_loading.py") + " " +
                              result.string() + " " + png.string() + " > /dev/null";
  CHECK(std::system(command.c_str()) == 0);
  CHECK(fs::exists(png));
}

TEST_CASE("the stability and dynamics plot scripts draw their figures", "[sweep][plots]") {
  if (!python_has_matplotlib()) {
    WARN("skipped: /usr/bin/python3 lacks matplotlib or numpy");
    return;
  }
  const auto dir = temp_dir();
  const auto plot = [&](const std::string& script, const fs::path& input, const fs::path& out) {
    const std::string command = "/usr/bin/python3 " + source("scripts/" + script) + " " +
                                input.string() + " " + out.string() + " > /dev/null";
    INFO(command);
    CHECK(std::system(command.c_str()) == 0);
  };
  const auto check_png = [](const fs::path& png) {
    INFO(png.string());
    CHECK(fs::exists(png));
    CHECK((fs::exists(png) && fs::file_size(png) > 10000));
  };
  // Fig 15: the study shrunk to the dihedral pairs (0, 0), (0, -4), (-0.5, 0), (-0.5, -4) deg.
  json study = json::parse(
      tandem::testing::read_file(source("configs/studies/fig15_lateral_stability.json")));
  study["base_config"] = source("configs/studies/" + study["base_config"].get<std::string>());
  const double degree = std::numbers::pi / 180.0;
  study["inputs"] = {{{"name", "wing.front_dihedral_rad"}, {"values", {0.0, -0.5 * degree}}},
                     {{"name", "wing.rear_dihedral_rad"}, {"values", {0.0, -4.0 * degree}}}};
  const auto fig15 = write_study(dir, "fig15_lateral_stability.json", study);
  const auto db = dir / "fig15.sqlite";
  REQUIRE(run_sweep(fig15.string() + " --db " + db.string()) == 0);
  plot("plot_fig15_lateral.py", db, dir / "fig15.png");
  check_png(dir / "fig15.png");
  // Fig 16-19 read a converge result JSON with the zeros and responses of cruise_dynamics.
  const Problem problem = assemble_problem(registry(), ConfigDocument::load(wigeon_base()));
  const RunResult run = converge(problem, problem.start);
  const auto result = dir / "result.json";
  std::ofstream(result) << result_json(problem, run).dump();
  plot("plot_fig16_poles.py", result, dir / "fig16.png");
  check_png(dir / "fig16.png");
  plot("plot_fig17_19_responses.py", result, dir / "fig");
  for (const char* number : {"17", "18", "19"})
    check_png(dir / ("fig" + std::string(number) + ".png"));
}

TEST_CASE("class 4: grid sizes are counted with overflow checks and refused over 10^8",
          "[sweep][class4]") {
  // Issue 21: 2^64 cases became "0 cases", exit 0; 10^10 cases was bad_alloc.
  const auto dir = temp_dir();
  const auto grid = [](long count, int inputs) {
    const std::vector<std::string> names = {"wing.area_ratio", "wing.front_aspect_ratio",
                                            "wing.rear_aspect_ratio", "wing.front_taper"};
    json list = json::array();
    for (int i = 0; i < inputs; ++i) {
      list.push_back(
          {{"name", names[i]}, {"linspace", {{"from", 0.5}, {"to", 0.9}, {"count", count}}}});
    }
    return wing_study(list);
  };
  struct Size {
    json study;
    std::string count;
  };
  for (const auto& [study, count] :
       {Size{grid(65536, 4),
             "more than 18446744073709551615 cases (65536 x 65536 x 65536 x "
             "65536 levels)"},
        Size{grid(100000, 2), "10000000000 cases (100000 x 100000 levels)"},
        Size{grid(10001, 2), "100020001 cases"}}) {
    const auto path = write_study(dir, "huge.json", study);
    const auto db = dir / "huge.sqlite";
    const auto result = run_sweep_captured(path.string() + " --db " + db.string());
    INFO(result.err);
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Catch::Contains("/inputs: the grid has " + count) &&
                               Catch::Contains("at most 100000000"));
    CHECK_FALSE(fs::exists(db));
  }
  // The documented maximum itself is accepted, and reading it builds no case list: 10^8 cases
  // would be about 60 GB as a list of vectors.
  const Study largest = make_study(registry(), grid(10000, 2), dir / "largest.json");
  CHECK(largest.case_count == 100'000'000);
  CaseCursor cursor(largest);
  std::uint64_t index = 1;
  std::vector<double> values;
  REQUIRE(cursor.next(index, values));
  CHECK(index == 0);
  CHECK(values == std::vector<double>{0.5, 0.5});
  REQUIRE(cursor.next(index, values));
  CHECK(index == 1);
  CHECK(values[0] == 0.5);  // the first input varies slowest
  CHECK(values[1] > 0.5);
}

TEST_CASE("class 4: the lazy generators give the eager designs bit for bit", "[sweep][class4]") {
  // FNV-1a over every coordinate's bits, from the list-building generators as they were before
  // the lazy ones (main at feb0918, compiled on its own): the case order, and so the case hashes
  // and the database rows, of existing studies do not change.
  const auto fingerprint = [](const Points& points) {
    std::uint64_t h = 1469598103934665603ULL;
    for (const auto& point : points) {
      for (const double d : point) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &d, sizeof bits);
        for (int k = 0; k < 8; ++k) {
          h ^= (bits >> (8 * k)) & 255U;
          h *= 1099511628211ULL;
        }
      }
    }
    return h;
  };
  CHECK(fingerprint(latin_hypercube(1000, 3, 7)) == 0xa488f39c1ba48e9bULL);
  CHECK(fingerprint(latin_hypercube(37, 5, 0)) == 0x80c78b23a36f0205ULL);
  CHECK(fingerprint(latin_hypercube(1, 2, 3)) == 0x8473eec28ed32108ULL);
  CHECK(fingerprint(sobol(1000, 12, 42)) == 0xfa1080e6e9d16914ULL);
  CHECK(fingerprint(sobol(777, 3, 0)) == 0x49576acb0f0c3938ULL);
  CHECK(fingerprint(full_factorial({{1, 2, 3}, {4, 5}, {6, 7, 8, 9}})) == 0xd0d9906648404723ULL);
  // A study's cursor gives the scaled points of the same designs.
  const auto dir = temp_dir();
  for (const char* type : {"latin_hypercube", "sobol"}) {
    INFO(type);
    const Study study = make_study(
        registry(),
        wing_study({{{"name", "wing.area_ratio"}, {"lower", 0.8}, {"upper", 1.2}},
                    {{"name", "wing.front_aspect_ratio"}, {"lower", 5.0}, {"upper", 8.0}}},
                   {{"type", type}, {"samples", 300}, {"seed", 11}}),
        dir / "sampled.json");
    const Points unit =
        std::string(type) == "sobol" ? sobol(300, 2, 11) : latin_hypercube(300, 2, 11);
    CHECK(all_cases(study) == scale(unit, {0.8, 5.0}, {1.2, 8.0}));
  }
}

TEST_CASE("class 8: -j outside [1, 1024] exits 2 with the range, nothing recorded",
          "[sweep][class8]") {
  const auto dir = temp_dir();
  const auto study = write_study(
      dir, "j.json", wing_study({{{"name", "wing.area_ratio"}, {"values", {0.9, 1.1}}}}));
  const auto db = dir / "j.sqlite";
  for (const char* jobs : {"-1", "0", "1025", "18446744073709551615"}) {
    INFO(jobs);
    const auto result = run_sweep_captured(study.string() + " --db " + db.string() + " -j " + jobs);
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Catch::Contains("-j") && Catch::Contains("[1, 1024]"));
    CHECK_FALSE(fs::exists(db));
  }
  REQUIRE(run_sweep(study.string() + " --db " + db.string() + " -j 1024") == 0);
}

TEST_CASE("class 8: an error in a study's run.coupled points at /run/coupled", "[sweep][class8]") {
  const auto dir = temp_dir();
  json study = wing_study({{{"name", "wing.area_ratio"}, {"values", {0.9, 1.1}}}});
  study["run"]["coupled"] = {{"mass.mtom_kg", -5.0}};
  const auto path = write_study(dir, "coupled.json", study);
  const auto result = run_sweep_captured(path.string() + " --db " + (dir / "c.sqlite").string());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains("/run/coupled/mass.mtom_kg"));
}
