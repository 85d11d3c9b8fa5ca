// Design-space sweeps (issue 10): the SQLite record and its resume, and the real command:
// interruption and resume, bad input, -j and run.coupled errors.
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/version.hpp"
#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/study.hpp"
#include "tests/support/sweep_fixtures.hpp"

using namespace tandem;
using namespace tandem::sweep;
using nlohmann::json;
namespace fs = std::filesystem;
using namespace tandem::testing::sweep_tests;

namespace {

// A study of the wing area ratio alone: `points` from 0.5 to 1.5, or the given values.
Study area_ratio_study(const fs::path& dir, std::size_t points) {
  return read_study(
      registry(),
      write_study(dir, "s.json",
                  wing_study({{{"name", "wing.area_ratio"},
                               {"linspace", {{"from", 0.5}, {"to", 1.5}, {"count", points}}}}})));
}
Study area_ratio_study(const fs::path& dir, const std::vector<double>& values) {
  return read_study(
      registry(),
      write_study(dir, "s.json", wing_study({{{"name", "wing.area_ratio"}, {"values", values}}})));
}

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

}  // namespace

// ---------------------------------------------------------------------------------------------
// Recording and resume

TEST_CASE("the recorder resumes: recorded cases are skipped, none is written twice",
          "[sweep][recorder]") {
  const auto dir = temp_dir();
  const Study study = area_ratio_study(dir, 30);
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

TEST_CASE("metadata written together: every key, the last value of a key repeated",
          "[sweep][recorder]") {
  const auto dir = temp_dir();
  const Study study = area_ratio_study(dir, std::vector<double>{0.8, 1.0});
  Recorder recorder(dir / "s.sqlite", study, false, "--db");
  recorder.set_metadata({{"state", "running"}, {"last_run_threads", "2"}, {"state", "complete"}});
  CHECK(recorder.metadata("last_run_threads") == "2");
  CHECK(recorder.metadata("state") == "complete");
  CHECK(recorder.metadata("study_hash") == study.study_hash);
}

TEST_CASE("batches written many rows a statement read back as written, in every split",
          "[sweep][recorder]") {
  // The recorder inserts up to 16 rows a statement, then one a statement: batches of 3 (single
  // rows only), 16 (one full statement) and 37 (two, then five single rows) give the rows
  // run_study gives, and a duplicate in a full statement fails the whole batch.
  const auto dir = temp_dir();
  const Study study = area_ratio_study(dir, 56);
  const auto all = run_all(study, 1);
  const auto db = dir / "batches.sqlite";
  {
    Recorder recorder(db, study, false, "--db");
    std::size_t next = 0;
    for (const std::size_t size : {3U, 16U, 37U}) {
      recorder.write(std::span(all).subspan(next, size));
      next += size;
    }
    CHECK(recorder.case_count() == 56);
    // One full statement whose last row repeats a recorded case: nothing of it is written.
    auto duplicates = std::vector<CaseResult>(all.begin(), all.begin() + 16);
    for (std::size_t i = 0; i + 1 < duplicates.size(); ++i) {
      duplicates[i].index = 1000 + i;
      duplicates[i].hash = "new-" + std::to_string(i);
    }
    CHECK_THROWS(recorder.write(duplicates));
    CHECK(recorder.case_count() == 56);
    const std::vector<CaseResult> read = recorder.read_cases();
    REQUIRE(read.size() == all.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
      INFO("case " << i);
      CHECK(read[i].index == all[i].index);
      CHECK(read[i].hash == all[i].hash);
      CHECK(read[i].status == all[i].status);
      CHECK(read[i].inputs == all[i].inputs);
      CHECK(read[i].outputs == all[i].outputs);
      CHECK(read[i].holds == all[i].holds);
    }
  }
  const auto one_by_one = dir / "one.sqlite";
  {
    Recorder recorder(one_by_one, study, false, "--db");
    for (const CaseResult& c : all) recorder.write(std::span(&c, 1));
  }
  CHECK(database_rows(db) == database_rows(one_by_one));
}

TEST_CASE("study hashes are those the databases of earlier versions hold", "[sweep][recorder]") {
  // Recorded by /work/baseline/tandem (commit 72336f8, before issue 20 split make_study): a
  // changed hash would refuse every existing database as another study.
  const std::pair<const char*, const char*> recorded[] = {
      {"configs/studies/fig10_elevon_cm.json", "a0de621e6f3d0df6"},
      {"configs/studies/fig02_loading.json", "80c5d7495e43d109"},
      // The Wigeon base gained the keys that lost their defaults (issue 16 item 3,
      // docs/defaults.md): the base config's text is part of the hash.
      {"configs/studies/wigeon_lhs.json", "512e1c9d3ded96bf"},
      {"configs/studies/wigeon_uncertainty.json", "b48f516940deb794"}};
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
  const Study study = area_ratio_study(dir, std::vector<double>{1.0});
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
  // Enough cases that the run outlasts several 250 ms flushes on a fast machine (about 0.4 ms a
  // design since issue 19): with 400 the whole study was recorded in its first batch, before
  // the signal.
  const std::size_t total = 2000;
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
