#include "optimizers/sweep/recorder.hpp"

#include <sqlite3.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>

#include "core/errors.hpp"
#include "core/version.hpp"

namespace tandem::sweep {

namespace {

constexpr const char* kSchemaVersion = "1";

std::string quote_identifier(const std::string& name) {
  std::string quoted = "\"";
  for (const char c : name) {
    quoted += c;
    if (c == '"') quoted += '"';
  }
  return quoted + "\"";
}

// A prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
      const std::string message = sqlite3_errmsg(db);
      sqlite3_finalize(statement_);
      throw InputError("", "SQLite: " + message);
    }
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const { return statement_; }

 private:
  sqlite3_stmt* statement_ = nullptr;
};

void bind_text(sqlite3_stmt* statement, int column, const std::string& text) {
  sqlite3_bind_text(statement, column, text.c_str(), static_cast<int>(text.size()),
                    SQLITE_TRANSIENT);
}

// NaN (a failed case's outputs) is stored as NULL.
void bind_number(sqlite3_stmt* statement, int column, double value) {
  if (std::isfinite(value)) {
    sqlite3_bind_double(statement, column, value);
  } else {
    sqlite3_bind_null(statement, column);
  }
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    quoted += c;
    if (c == '"') quoted += '"';
  }
  return quoted + "\"";
}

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
  const bool existed = std::filesystem::exists(path);
  const int flags = existed ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(key, "cannot open the study database " + path.string() + ": " + message +
                              " (is the directory there and writable?)");
  }
  if (sqlite3_db_readonly(db_, "main") == 1) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(key, "the study database " + path.string() + " is read-only");
  }
  sqlite3_busy_timeout(db_, 5000);
  try {
    if (existed) {
      std::string recorded;
      try {
        recorded = metadata("study_hash");
      } catch (const InputError&) {
        throw InputError(key, path.string() +
                                  " exists and is not a tandem study database; it was left "
                                  "untouched (choose another path)");
      }
      if (recorded != study.study_hash) {
        if (!restart) {
          throw InputError(key, path.string() + " holds the cases of a different study (" +
                                    metadata("study_file") +
                                    "), or the study or its base config has changed since; it "
                                    "was left untouched. Use --restart to delete its cases and "
                                    "start over, or another database path");
        }
      }
      if (restart) {
        exec("BEGIN IMMEDIATE");
        exec("DROP TABLE IF EXISTS cases; DROP TABLE IF EXISTS metadata;");
        create(study);
        exec("COMMIT");
      } else {
        create(study);  // prepares the insert statement; the tables exist
      }
    } else {
      exec("BEGIN IMMEDIATE");
      create(study);
      exec("COMMIT");
    }
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    if (!existed) std::filesystem::remove(path);
    throw;
  }
}

Recorder::~Recorder() { sqlite3_close(db_); }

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
  for (const auto& output : study.outputs) add(output.column);
  for (const auto& constraint : study.constraints) add("margin:" + constraint);
  for (const auto& constraint : study.constraints) add("holds:" + constraint);
  exec("CREATE TABLE IF NOT EXISTS metadata (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
  exec("CREATE TABLE IF NOT EXISTS cases (" + columns + ")");
  insert_sql_ = "INSERT INTO cases (" + names + ") VALUES (?";
  for (std::size_t i = 1; i < count; ++i) insert_sql_ += ", ?";
  insert_sql_ += ")";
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
    set_metadata("case_count", std::to_string(study.cases.size()));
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
  if (sqlite3_step(statement.get()) != SQLITE_DONE) {
    throw InputError("", "SQLite on " + path_.string() + ": " + sqlite3_errmsg(db_));
  }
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
  exec("BEGIN IMMEDIATE");
  try {
    Statement statement(db_, insert_sql_);
    sqlite3_stmt* s = statement.get();
    for (const CaseResult& c : cases) {
      sqlite3_reset(s);
      sqlite3_clear_bindings(s);
      int column = 1;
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
      if (sqlite3_step(s) != SQLITE_DONE) {
        throw InputError("", "SQLite on " + path_.string() + ": " + sqlite3_errmsg(db_));
      }
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void Recorder::export_csv(const std::filesystem::path& path, const std::string& key) const {
  const auto temporary = path.string() + ".part";
  {
    std::ofstream file(temporary);
    if (!file) throw InputError(key, "cannot write the CSV file " + path.string());
    Statement statement(db_, "SELECT * FROM cases ORDER BY case_index");
    sqlite3_stmt* s = statement.get();
    const int columns = sqlite3_column_count(s);
    for (int i = 0; i < columns; ++i) {
      file << (i > 0 ? "," : "") << csv_field(sqlite3_column_name(s, i));
    }
    file << "\n";
    char buffer[32];
    while (sqlite3_step(s) == SQLITE_ROW) {
      for (int i = 0; i < columns; ++i) {
        if (i > 0) file << ",";
        switch (sqlite3_column_type(s, i)) {
          case SQLITE_NULL:
            break;
          case SQLITE_INTEGER:
            file << sqlite3_column_int64(s, i);
            break;
          case SQLITE_FLOAT:
            std::snprintf(buffer, sizeof buffer, "%.17g", sqlite3_column_double(s, i));
            file << buffer;
            break;
          default:
            file << csv_field(reinterpret_cast<const char*>(sqlite3_column_text(s, i)));
        }
      }
      file << "\n";
    }
    if (!file) throw InputError(key, "writing the CSV file " + path.string() + " failed");
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace tandem::sweep
