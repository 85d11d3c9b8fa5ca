// Design-space sweeps, hostile input and faults (issue 21): outputs that would destroy inputs,
// two writers on one database, a signal while the database is created.
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "core/output_file.hpp"
#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/study.hpp"
#include "tests/support/sweep_fixtures.hpp"

using namespace tandem;
using namespace tandem::sweep;
using nlohmann::json;
namespace fs = std::filesystem;
using namespace tandem::testing::sweep_tests;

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
