#include "optimizers/sweep/recorder.hpp"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <limits>

#include "core/errors.hpp"
#include "core/output_file.hpp"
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

namespace {

// Takes the exclusive lock of the database at `path` (see recorder.hpp) and returns its file
// descriptor, writing this process id into the lock file for the message a second writer gets.
int lock_database(const std::filesystem::path& path, const std::string& key) {
  const auto lock = Recorder::lock_path(path);
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw InputError(key, "cannot open the study database " + path.string() +
                              ": cannot create its lock file " + lock.string() + ": " +
                              std::strerror(errno) + " (is the directory there and writable?)");
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char holder[32] = {};
    const ssize_t length = ::pread(fd, holder, sizeof holder - 1, 0);
    ::close(fd);
    if (error == EWOULDBLOCK) {
      const std::string pid =
          length > 0 ? std::string(holder, static_cast<std::size_t>(length)) : "";
      throw InputError(key, "the study database " + path.string() +
                                " is in use by another tandem sweep" +
                                (pid.empty() ? "" : " (process " + pid + ")") +
                                "; it was left untouched. Wait for that run to finish, or record "
                                "into another database (lock file " +
                                lock.string() + ")");
    }
    throw InputError(key, "cannot lock the study database " + path.string() + " (lock file " +
                              lock.string() + "): " + std::strerror(error));
  }
  const std::string pid = std::to_string(::getpid());
  // The pid is only for the message a second writer gets; the lock is what counts.
  const bool noted = ::ftruncate(fd, 0) == 0 && ::pwrite(fd, pid.data(), pid.size(), 0) >= 0;
  (void)noted;
  return fd;
}

// Removes the temporary files (and their SQLite journals) that a run killed while creating the
// database at `path` left behind; called with the lock held, so none is in use.
void remove_leftovers(const std::filesystem::path& path) {
  const auto directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const std::string prefix = TemporaryFile::prefix_for(path);
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    if (entry.path().filename().string().starts_with(prefix)) {
      std::filesystem::remove(entry.path(), error);
    }
  }
}

}  // namespace

std::filesystem::path Recorder::lock_path(const std::filesystem::path& path) {
  return path.string() + ".lock";
}

Recorder::Recorder(const std::filesystem::path& path, const Study& study, bool restart,
                   const std::string& key)
    : path_(path) {
  lock_fd_ = lock_database(path, key);
  try {
    remove_leftovers(path);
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
      exec("BEGIN IMMEDIATE");
      exec("DROP TABLE IF EXISTS cases; DROP TABLE IF EXISTS metadata;");
      create(study);
      exec("COMMIT");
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
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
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
}

// The schema and the study metadata go into a temporary file next to the database, which is
// renamed into place only once they are committed: the database is either absent or valid.
void Recorder::create_whole(const Study& study, const std::string& key) {
  TemporaryFile temporary(path_, key);
  if (sqlite3_open_v2(temporary.path().c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) !=
      SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(key, "cannot create the study database " + path_.string() + ": " + message);
  }
  try {
    exec("BEGIN IMMEDIATE");
    create(study);
    exec("COMMIT");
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

void Recorder::export_csv(std::ostream& out) const {
  Statement statement(db_, "SELECT * FROM cases ORDER BY case_index");
  sqlite3_stmt* s = statement.get();
  const int columns = sqlite3_column_count(s);
  for (int i = 0; i < columns; ++i) {
    out << (i > 0 ? "," : "") << csv_field(sqlite3_column_name(s, i));
  }
  out << "\n";
  char buffer[32];
  while (sqlite3_step(s) == SQLITE_ROW) {
    for (int i = 0; i < columns; ++i) {
      if (i > 0) out << ",";
      switch (sqlite3_column_type(s, i)) {
        case SQLITE_NULL:
          break;
        case SQLITE_INTEGER:
          out << sqlite3_column_int64(s, i);
          break;
        case SQLITE_FLOAT:
          std::snprintf(buffer, sizeof buffer, "%.17g", sqlite3_column_double(s, i));
          out << buffer;
          break;
        default:
          out << csv_field(reinterpret_cast<const char*>(sqlite3_column_text(s, i)));
      }
    }
    out << "\n";
  }
}

std::vector<CaseResult> Recorder::read_cases() const {
  Statement statement(db_, "SELECT * FROM cases ORDER BY case_index");
  sqlite3_stmt* s = statement.get();
  auto number = [s](int column) {
    return sqlite3_column_type(s, column) == SQLITE_NULL ? std::numeric_limits<double>::quiet_NaN()
                                                         : sqlite3_column_double(s, column);
  };
  auto text = [s](int column) {
    const auto* value = sqlite3_column_text(s, column);
    return value != nullptr ? std::string(reinterpret_cast<const char*>(value)) : std::string();
  };
  std::vector<CaseResult> cases;
  while (sqlite3_step(s) == SQLITE_ROW) {
    CaseResult c;
    c.index = static_cast<std::size_t>(sqlite3_column_int64(s, 0));
    c.hash = text(1);
    c.status = text(2);
    c.iterations = static_cast<std::size_t>(sqlite3_column_int64(s, 3));
    c.message = text(4);
    c.seconds = sqlite3_column_double(s, 5);
    int column = 7;  // after recorded_at, as create() lays the columns out
    for (std::size_t i = 0; i < input_columns_; ++i) c.inputs.push_back(number(column++));
    for (std::size_t i = 0; i < output_columns_; ++i) c.outputs.push_back(number(column++));
    for (std::size_t i = 0; i < constraint_count_; ++i) c.margins.push_back(number(column++));
    for (std::size_t i = 0; i < constraint_count_; ++i) {
      c.holds.push_back(sqlite3_column_int(s, column++));
    }
    cases.push_back(std::move(c));
  }
  return cases;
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
  exec("BEGIN IMMEDIATE");
  try {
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

}  // namespace tandem::sweep
