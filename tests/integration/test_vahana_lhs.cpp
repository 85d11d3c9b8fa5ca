// The Vahana as a study base (issue 16, Verification): configs/studies/vahana_lhs.json, a Latin
// hypercube of full convergences over S_rear/S_fwd, AR_fwd and the total wing area, shrunk to 40
// cases and run by the real `tandem sweep` on 2 threads. Every case must end with a typed status,
// the run must not crash, and no converged case may record a NaN, an infinity or a missing value
// in any output or constraint margin (the study records every scalar output).
#include <sqlite3.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tests/support/run_cli.hpp"

namespace fs = std::filesystem;
using tandem::testing::read_file;
using tandem::testing::run_tandem;
using tandem::testing::source_path;

TEST_CASE("A Latin hypercube on the Vahana records only typed statuses and finite outputs",
          "[integration][vahana][sweep]") {
  const fs::path dir =
      fs::temp_directory_path() / ("tandem_vahana_lhs_" + std::to_string(::getpid()));
  fs::remove_all(dir);  // a leftover of an earlier process with the same (reused) pid
  fs::create_directories(dir);
  nlohmann::json study =
      nlohmann::json::parse(read_file(source_path("configs/studies/vahana_lhs.json")));
  study["base_config"] = source_path("configs/vahana.json");
  study["design"]["samples"] = 40;
  study.erase("database");
  const fs::path study_path = dir / "vahana_lhs.json";
  std::ofstream(study_path) << study.dump(2);
  const fs::path db = dir / "vahana_lhs.sqlite";
  const auto run =
      run_tandem("-q sweep " + study_path.string() + " -j 2 --progress none --db " + db.string());
  INFO(run.err);
  REQUIRE(run.exit_code == 0);  // every case recorded, none crashed the run
  CHECK_THAT(run.out, Catch::Contains("40 cases"));

  sqlite3* handle = nullptr;
  REQUIRE(sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  REQUIRE(sqlite3_prepare_v2(handle, "SELECT * FROM cases ORDER BY case_index", -1, &statement,
                             nullptr) == SQLITE_OK);
  const std::set<std::string> typed = {"converged", "max_iterations", "stalled",
                                       "diverged",  "non_finite",     "analysis_failed"};
  const int columns = sqlite3_column_count(statement);
  std::map<std::string, int> by_status;
  std::size_t rows = 0, values_checked = 0;
  while (sqlite3_step(statement) == SQLITE_ROW) {
    ++rows;
    std::string status;
    for (int c = 0; c < columns; ++c) {
      if (std::string(sqlite3_column_name(statement, c)) == "status") {
        status = reinterpret_cast<const char*>(sqlite3_column_text(statement, c));
      }
    }
    INFO("case " << rows - 1 << ": " << status);
    CHECK(typed.contains(status));
    ++by_status[status];
    if (status != "converged") continue;
    // Every input, output, margin and holds column of a converged case is a finite number.
    for (int c = 0; c < columns; ++c) {
      const std::string name = sqlite3_column_name(statement, c);
      if (name == "case_index" || name == "case_hash" || name == "status" || name == "iterations" ||
          name == "message" || name == "seconds" || name == "recorded_at") {
        continue;
      }
      INFO(name);
      REQUIRE(sqlite3_column_type(statement, c) != SQLITE_NULL);
      CHECK(std::isfinite(sqlite3_column_double(statement, c)));
      ++values_checked;
    }
  }
  sqlite3_finalize(statement);
  sqlite3_close(handle);
  CHECK(rows == 40);
  // The ranges lie around the HYDRA design (1.332 / 9.206 / 8.41 m2): the model converges there.
  CHECK(by_status["converged"] >= 36);
  CHECK(values_checked > 40 * 100);  // every scalar output is recorded, not a handful
  fs::remove_all(dir);
}
