#include "optimizers/sweep/recorder.hpp"

#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <ctime>
#include <functional>

#include "core/errors.hpp"
#include "core/output_file.hpp"
#include "core/version.hpp"
#include "optimizers/sweep/database_lock.hpp"
#include "optimizers/sweep/sqlite_statement.hpp"

namespace tandem::sweep {

namespace {

using detail::bind_number;
using detail::bind_text;
using detail::quote_identifier;
using detail::Statement;

constexpr const char* kSchemaVersion = "1";

// One thread uses a Recorder's connection (the runner's main thread, or MPI rank 0), so SQLite's
// per-connection mutex (taken on every bind and step) is left out.
constexpr int kOpenFlags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX;

}  // namespace

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

Recorder::Recorder(const std::filesystem::path& path, const Study& study, bool restart,
                   const std::string& key)
    : path_(path) {
  lock_fd_ = detail::lock_database(path, key);
  try {
    detail::remove_leftovers(path);
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
      throw InputError(key, path.string() + " is not a regular file; a study database must be one");
    }
    // Absent, or an empty file (which holds no study): created whole.
    if (!std::filesystem::exists(status) || std::filesystem::file_size(path, error) == 0) {
      // A journal left beside an empty or missing database belongs to no data, but SQLite would
      // roll it back onto the new database as a hot journal.
      for (const char* suffix : {"-journal", "-wal", "-shm"}) {
        std::filesystem::remove(path.string() + suffix, error);
      }
      create_whole(study, key);
    }
    open(key);
    std::string recorded;
    try {
      recorded = metadata("study_hash");
    } catch (const InputError&) {
      throw InputError(key, path.string() +
                                " exists and is not a tandem study database; it was left "
                                "untouched (choose another path)");
    }
    if (recorded.empty()) {
      throw InputError(key, path.string() +
                                " exists and is not a tandem study database (it has no study "
                                "metadata); it was left untouched (choose another path)");
    }
    if (recorded != study.study_hash && !restart) {
      throw InputError(key, path.string() + " holds the cases of a different study (" +
                                metadata("study_file") +
                                "), or the study or its base config has changed since; it "
                                "was left untouched. Use --restart to delete its cases and "
                                "start over, or another database path");
    }
    if (restart) {
      transaction([&] {
        exec("DROP TABLE IF EXISTS cases; DROP TABLE IF EXISTS metadata;");
        create(study);
      });
    } else {
      create(study);  // prepares the insert statement; the tables exist
    }
  } catch (...) {
    close();
    throw;
  }
}

Recorder::~Recorder() { close(); }

void Recorder::close() {
  sqlite3_close(db_);
  db_ = nullptr;
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
  lock_fd_ = -1;
}

void Recorder::open(const std::string& key) {
  if (sqlite3_open_v2(path_.c_str(), &db_, kOpenFlags, nullptr) != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(key, "cannot open the study database " + path_.string() + ": " + message +
                              " (is the directory there and writable?)");
  }
  if (sqlite3_db_readonly(db_, "main") == 1) {
    throw InputError(key, "the study database " + path_.string() + " is read-only");
  }
  sqlite3_busy_timeout(db_, 5000);
  // A multi-row INSERT keeps a statement journal (to undo that statement alone, should a row break
  // the UNIQUE hash): in memory, not as a temporary file written a page at a time (about 6000
  // pwrite calls in the 5001-point Fig 26 study). The database's own rollback journal is a file
  // as before, so a batch is still all or none after a crash.
  exec("PRAGMA temp_store = MEMORY");
}

// The schema and the study metadata go into a temporary file next to the database, which is
// renamed into place only once they are committed: the database is either absent or valid.
void Recorder::create_whole(const Study& study, const std::string& key) {
  TemporaryFile temporary(path_, key);
  if (sqlite3_open_v2(temporary.path().c_str(), &db_, kOpenFlags, nullptr) != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(key, "cannot create the study database " + path_.string() + ": " + message);
  }
  try {
    transaction([&] { create(study); });
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
  sqlite3_close(db_);
  db_ = nullptr;
  temporary.commit();
}

void Recorder::exec(const std::string& sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error != nullptr ? error : "unknown error";
    sqlite3_free(error);
    throw InputError("", "SQLite on " + path_.string() + ": " + message);
  }
}

void Recorder::create(const Study& study) {
  std::string columns =
      "case_index INTEGER PRIMARY KEY, case_hash TEXT NOT NULL UNIQUE, status TEXT NOT NULL, "
      "iterations INTEGER NOT NULL, message TEXT NOT NULL, seconds REAL NOT NULL, "
      "recorded_at TEXT NOT NULL";
  std::string names = "case_index, case_hash, status, iterations, message, seconds, recorded_at";
  std::size_t count = 7;
  auto add = [&](const std::string& name) {
    columns += ", " + quote_identifier(name) + " REAL";
    names += ", " + quote_identifier(name);
    ++count;
  };
  input_columns_ = 0;
  for (const auto& input : study.inputs) {
    for (const auto& name : input.names) {
      add(name);
      ++input_columns_;
    }
  }
  output_columns_ = study.outputs.size();
  constraint_count_ = study.constraints.size();
  for (const auto& output : study.outputs) add(output.column);
  for (const auto& constraint : study.constraints) add("margin:" + constraint);
  for (const auto& constraint : study.constraints) add("holds:" + constraint);
  exec("CREATE TABLE IF NOT EXISTS metadata (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
  exec("CREATE TABLE IF NOT EXISTS cases (" + columns + ")");
  std::string row = "(?";
  for (std::size_t i = 1; i < count; ++i) row += ", ?";
  row += ")";
  insert_one_sql_ = "INSERT INTO cases (" + names + ") VALUES " + row;
  const auto parameter_limit =
      static_cast<std::size_t>(sqlite3_limit(db_, SQLITE_LIMIT_VARIABLE_NUMBER, -1));
  rows_per_insert_ = std::clamp<std::size_t>(parameter_limit / count, 1, kMaxRowsPerInsert);
  insert_many_sql_ = insert_one_sql_;
  for (std::size_t i = 1; i < rows_per_insert_; ++i) insert_many_sql_ += ", " + row;
  if (metadata("study_hash").empty()) {
    set_metadata("schema_version", kSchemaVersion);
    set_metadata("study_hash", study.study_hash);
    set_metadata("study_file", std::filesystem::absolute(study.study_path).string());
    set_metadata("study_json", study.study_json.dump(2));
    set_metadata("base_config", std::filesystem::absolute(study.base_path).string());
    set_metadata("base_config_json", study.base_json.dump(2));
    set_metadata("mode", to_string(study.mode));
    set_metadata("discipline", study.discipline);
    set_metadata("design", to_string(study.design));
    set_metadata("case_count", std::to_string(study.case_count));
    set_metadata("engine_version", kVersion);
    set_metadata("created_at", utc_now());
  }
}

std::string Recorder::metadata(const std::string& key) const {
  // A missing metadata table (another kind of database) fails to prepare: InputError.
  Statement statement(db_, "SELECT value FROM metadata WHERE key = ?");
  bind_text(statement.get(), 1, key);
  if (sqlite3_step(statement.get()) != SQLITE_ROW) return {};
  const auto* text = sqlite3_column_text(statement.get(), 0);
  return text != nullptr ? reinterpret_cast<const char*>(text) : "";
}

void Recorder::set_metadata(const std::string& key, const std::string& value) {
  Statement statement(db_, "INSERT OR REPLACE INTO metadata (key, value) VALUES (?, ?)");
  bind_text(statement.get(), 1, key);
  bind_text(statement.get(), 2, value);
  step_done(statement.get());
}

void Recorder::set_metadata(std::initializer_list<std::pair<std::string, std::string>> entries) {
  transaction([&] {
    for (const auto& [key, value] : entries) set_metadata(key, value);
  });
}

std::unordered_set<std::string> Recorder::recorded_hashes() const {
  std::unordered_set<std::string> hashes;
  Statement statement(db_, "SELECT case_hash FROM cases");
  while (sqlite3_step(statement.get()) == SQLITE_ROW) {
    hashes.insert(reinterpret_cast<const char*>(sqlite3_column_text(statement.get(), 0)));
  }
  return hashes;
}

std::size_t Recorder::case_count() const {
  Statement statement(db_, "SELECT COUNT(*) FROM cases");
  sqlite3_step(statement.get());
  return static_cast<std::size_t>(sqlite3_column_int64(statement.get(), 0));
}

void Recorder::write(std::span<const CaseResult> cases) {
  if (cases.empty()) return;
  const std::string now = utc_now();
  // Binds every column of case c from `column` on (no binding is left from a previous row).
  const auto bind_case = [&](sqlite3_stmt* s, int& column, const CaseResult& c) {
    assert(c.inputs.size() == input_columns_ && c.outputs.size() == output_columns_ &&
           c.margins.size() == constraint_count_ && c.holds.size() == constraint_count_);
    sqlite3_bind_int64(s, column++, static_cast<sqlite3_int64>(c.index));
    bind_text(s, column++, c.hash);
    bind_text(s, column++, c.status);
    sqlite3_bind_int64(s, column++, static_cast<sqlite3_int64>(c.iterations));
    bind_text(s, column++, c.message);
    sqlite3_bind_double(s, column++, c.seconds);
    bind_text(s, column++, now);
    for (const double v : c.inputs) bind_number(s, column++, v);
    for (const double v : c.outputs) bind_number(s, column++, v);
    for (const double v : c.margins) bind_number(s, column++, v);
    for (const int h : c.holds) sqlite3_bind_int(s, column++, h);
  };
  transaction([&] {
    // rows_per_insert_ rows a statement while they last (one statement's set-up and halt for
    // many rows), then one row a statement.
    std::size_t next = 0;
    if (rows_per_insert_ > 1 && cases.size() >= rows_per_insert_) {
      Statement many(db_, insert_many_sql_);
      for (; next + rows_per_insert_ <= cases.size(); next += rows_per_insert_) {
        sqlite3_reset(many.get());
        int column = 1;
        for (std::size_t r = 0; r < rows_per_insert_; ++r) {
          bind_case(many.get(), column, cases[next + r]);
        }
        step_done(many.get());
      }
    }
    if (next < cases.size()) {
      Statement one(db_, insert_one_sql_);
      for (; next < cases.size(); ++next) {
        sqlite3_reset(one.get());
        int column = 1;
        bind_case(one.get(), column, cases[next]);
        step_done(one.get());
      }
    }
  });
}

void Recorder::transaction(const std::function<void()>& body) {
  exec("BEGIN IMMEDIATE");
  try {
    body();
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void Recorder::step_done(sqlite3_stmt* statement) const {
  if (sqlite3_step(statement) != SQLITE_DONE) {
    throw InputError("", "SQLite on " + path_.string() + ": " + sqlite3_errmsg(db_));
  }
}

void Recorder::drop_table(const std::string& table) {
  exec("DROP TABLE IF EXISTS " + quote_identifier(table));
}

void Recorder::write_table(const std::string& table, const std::vector<std::string>& columns,
                           const std::vector<std::vector<Cell>>& rows) {
  std::string definition;
  std::string insert = "INSERT INTO " + quote_identifier(table) + " VALUES (";
  for (std::size_t i = 0; i < columns.size(); ++i) {
    definition += (i > 0 ? ", " : "") + quote_identifier(columns[i]);
    insert += i > 0 ? ", ?" : "?";
  }
  insert += ")";
  transaction([&] {
    exec("DROP TABLE IF EXISTS " + quote_identifier(table));
    exec("CREATE TABLE " + quote_identifier(table) + " (" + definition + ")");
    Statement statement(db_, insert);
    sqlite3_stmt* s = statement.get();
    for (const auto& row : rows) {
      sqlite3_reset(s);
      sqlite3_clear_bindings(s);
      for (std::size_t i = 0; i < row.size(); ++i) {
        const int column = static_cast<int>(i) + 1;
        if (const auto* v = std::get_if<double>(&row[i])) {
          bind_number(s, column, *v);
        } else if (const auto* n = std::get_if<std::int64_t>(&row[i])) {
          sqlite3_bind_int64(s, column, static_cast<sqlite3_int64>(*n));
        } else {
          bind_text(s, column, std::get<std::string>(row[i]));
        }
      }
      step_done(s);
    }
  });
}

}  // namespace tandem::sweep
