#include "optimizers/sweep/sqlite_statement.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace tandem::sweep::detail {

std::string quote_identifier(const std::string& name) {
  std::string quoted = "\"";
  for (const char c : name) {
    quoted += c;
    if (c == '"') quoted += '"';
  }
  return quoted + "\"";
}

Statement::Statement(sqlite3* db, const std::string& sql) {
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
    const std::string message = sqlite3_errmsg(db);
    sqlite3_finalize(statement_);
    throw InputError("", "SQLite: " + message);
  }
}

Statement::~Statement() { sqlite3_finalize(statement_); }

void bind_text(sqlite3_stmt* statement, int column, const std::string& text) {
  sqlite3_bind_text(statement, column, text.c_str(), static_cast<int>(text.size()), SQLITE_STATIC);
}

void bind_number(sqlite3_stmt* statement, int column, double value) {
  if (std::isfinite(value)) {
    sqlite3_bind_double(statement, column, value);
  } else {
    sqlite3_bind_null(statement, column);
  }
}

}  // namespace tandem::sweep::detail
