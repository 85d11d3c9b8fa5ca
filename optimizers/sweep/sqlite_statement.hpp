#pragma once

// The SQLite helpers of the study database (recorder*.cpp); not for use elsewhere.
#include <sqlite3.h>

#include <string>

namespace tandem::sweep::detail {

// An SQL identifier in double quotes, a quote inside doubled.
[[nodiscard]] std::string quote_identifier(const std::string& name);

// A prepared statement, finalized on scope exit; one that fails to prepare is an InputError.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  [[nodiscard]] sqlite3_stmt* get() const { return statement_; }

 private:
  sqlite3_stmt* statement_ = nullptr;
};

// Binds `text` without a copy (SQLITE_STATIC): it must stay unchanged until the statement has
// been stepped for the last time with this binding.
void bind_text(sqlite3_stmt* statement, int column, const std::string& text);
// NaN (a failed case's outputs) is stored as NULL.
void bind_number(sqlite3_stmt* statement, int column, double value);

}  // namespace tandem::sweep::detail
