#pragma once

// The SQLite record of a study: one row per case, keyed by the hash of its inputs, and a metadata
// table (the study file, the base config, the engine version, times). Rows are written in
// transactions, so an interrupted or killed run leaves only whole cases; a database of another
// study is refused and never modified (unless the caller asks to start over).
//
// One writer per database: a Recorder holds an exclusive lock (flock) on the sidecar file
// DATABASE.lock for its whole life, and a second Recorder on the same database, in this process or
// another, is refused. The lock file is left in place (removing it while a run holds it would let
// a third writer in); the kernel drops the lock when the process ends, however it ends.
//
// A new database is created whole: its schema and the study metadata are written to a temporary
// file next to it, which is renamed into place, so that a signal at start-up leaves either no
// database or a valid one. An empty (0-byte) file at the path holds nothing and is replaced;
// temporary files left by a killed run are removed by the next one.
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <ostream>
#include <span>
#include <string>
#include <unordered_set>
#include <utility>
#include <variant>
#include <vector>

#include "optimizers/sweep/study.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace tandem::sweep {

// The result of one case.
struct CaseResult {
  std::size_t index = 0;
  std::string hash;
  std::vector<double> inputs;
  std::string status;  // "converged", "max_iterations", ..., "evaluated", "analysis_failed"
  std::size_t iterations = 0;
  std::string message;
  std::vector<double> outputs;  // Study::outputs order; NaN when the case failed
  std::vector<double> margins;  // Study::constraints order
  std::vector<int> holds;
  double seconds = 0.0;
};

class Recorder {
 public:
  // Locks and opens (or creates) the database. An existing database made by another study, or by
  // a changed one, is an InputError unless `restart` (then its cases are deleted, in one
  // transaction); so is a database that another Recorder holds. `key` names the option or study
  // key of the path for messages ("--db", "/database").
  Recorder(const std::filesystem::path& path, const Study& study, bool restart,
           const std::string& key);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  [[nodiscard]] std::unordered_set<std::string> recorded_hashes() const;
  [[nodiscard]] std::size_t case_count() const;
  // Writes the cases in one transaction (all or none).
  void write(std::span<const CaseResult> cases);
  void set_metadata(const std::string& key, const std::string& value);
  // Several keys in one transaction (one commit, so one sync of the journal, for all of them).
  void set_metadata(std::initializer_list<std::pair<std::string, std::string>> entries);
  [[nodiscard]] std::string metadata(const std::string& key) const;
  // Every case, ordered by case index, as CSV (header row of column names).
  void export_csv(std::ostream& out) const;
  // Every recorded case, ordered by case index, read back (a NULL value as NaN).
  [[nodiscard]] std::vector<CaseResult> read_cases() const;

  // A derived table (the statistics of an uncertainty study): dropped and written anew in one
  // transaction. A number that is not finite is stored as NULL.
  using Cell = std::variant<double, std::int64_t, std::string>;
  void write_table(const std::string& table, const std::vector<std::string>& columns,
                   const std::vector<std::vector<Cell>>& rows);
  void drop_table(const std::string& table);

  // The lock file of the database at `path`: "PATH.lock".
  [[nodiscard]] static std::filesystem::path lock_path(const std::filesystem::path& path);

 private:
  void exec(const std::string& sql) const;
  // Runs `body` in one transaction: committed when it returns, rolled back when it throws.
  void transaction(const std::function<void()>& body);
  // Steps a statement that returns no row; an InputError when SQLite fails.
  void step_done(sqlite3_stmt* statement) const;
  void create(const Study& study);
  void create_whole(const Study& study, const std::string& key);
  void open(const std::string& key);
  void close();

  sqlite3* db_ = nullptr;
  int lock_fd_ = -1;
  std::filesystem::path path_;
  // Rows of one multi-row INSERT: at most kMaxRowsPerInsert, and as many as SQLite's limit on
  // bound parameters allows for the study's columns (1 for a very wide study).
  static constexpr std::size_t kMaxRowsPerInsert = 16;
  std::size_t rows_per_insert_ = 1;
  std::string insert_one_sql_;
  std::string insert_many_sql_;  // rows_per_insert_ rows
  std::size_t input_columns_ = 0;
  std::size_t output_columns_ = 0;
  std::size_t constraint_count_ = 0;
};

// Now as ISO 8601 UTC ("2026-12-13T08:21:50Z").
[[nodiscard]] std::string utc_now();

}  // namespace tandem::sweep
