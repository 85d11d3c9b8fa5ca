#include <cstdio>
#include <limits>

#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/sqlite_statement.hpp"

namespace tandem::sweep {

namespace {

using detail::Statement;

// A CSV field, quoted as an SQL identifier is (in double quotes, a quote doubled) where it
// holds a separator, a quote or a line break.
std::string csv_field(const std::string& text) {
  return text.find_first_of(",\"\n\r") == std::string::npos ? text : detail::quote_identifier(text);
}

}  // namespace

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

}  // namespace tandem::sweep
