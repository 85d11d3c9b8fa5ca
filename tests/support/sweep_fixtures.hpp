#pragma once

// What the sweep tests (tests/optimizers/test_sweep*.cpp) share: the studies they read, running
// a study in the process, and running the real `tandem sweep` (TANDEM_EXECUTABLE) on them.
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/study.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/study_fixtures.hpp"

namespace tandem::testing::sweep_tests {

using namespace tandem::sweep;
using nlohmann::json;
namespace fs = std::filesystem;

inline const Registry& registry() { return tandem::testing::shared_registry(); }

inline fs::path temp_dir() { return tandem::testing::fresh_temp_dir("tandem_sweep"); }

inline std::string source(const std::string& relative) {
  return tandem::testing::source_path(relative);
}

// A one-discipline study of wing_placement on the eval config (the Fig 6 set-up, small).
inline json wing_study(json inputs, json design = {{"type", "grid"}}) {
  return {{"base_config", source("configs/eval/wing_placement.json")},
          {"run", {{"discipline", "wing_placement"}}},
          {"design", std::move(design)},
          {"inputs", std::move(inputs)},
          {"outputs", {"wing.cm_alpha_aft_cg_per_rad", "wing.neutral_point_x_m"}}};
}

// configs/wigeon.json without its cruise_control section: the controller tuning (about 0.1 s a
// design) is not what these tests exercise, and every other discipline stays.
inline std::string wigeon_base() {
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
inline json converge_study(int samples, int seed = 3) {
  return {{"base_config", wigeon_base()},
          {"run", "converge"},
          {"design", {{"type", "latin_hypercube"}, {"samples", samples}, {"seed", seed}}},
          {"inputs",
           {{{"name", "wing.area_ratio"}, {"lower", 0.8}, {"upper", 1.2}},
            {{"name", "wing.front_aspect_ratio"}, {"lower", 5.5}, {"upper", 8.0}}}},
          {"outputs", {"mass.mtom_kg", "cg.x_aft_m", "hover.thrust_to_weight"}}};
}

inline fs::path write_study(const fs::path& dir, const std::string& name, const json& study) {
  const auto path = dir / name;
  std::ofstream(path) << study.dump(2);
  return path;
}

inline std::vector<CaseResult> run_all(const Study& study, std::size_t threads) {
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

inline std::size_t row_count(const fs::path& path) {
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
inline int run_sweep(const std::string& arguments) {
  const std::string command = std::string(TANDEM_EXECUTABLE) + " sweep " + arguments +
                              " --progress none > /dev/null 2>&1 < /dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline tandem::testing::CliResult run_sweep_captured(const std::string& arguments) {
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
inline pid_t start_sweep(const fs::path& study, const fs::path& db) {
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

inline std::string file_bytes(const fs::path& path) { return tandem::testing::read_file(path); }

}  // namespace tandem::testing::sweep_tests
