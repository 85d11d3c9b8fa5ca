#pragma once

// The tables of docs/config.md as data, for the tests that compare them with the code: each
// "## `section`" with its rows (key, and each cell by its column's name), and the forms its
// default and range cells take ("1e-3", "2 pi", "[0, 1]", "(0, inf)", ">= 0", "any", ...).
#include <cmath>
#include <initializer_list>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/bounds.hpp"
#include "tests/support/run_cli.hpp"

namespace tandem::testing {

// One row of a Markdown table, by the header's column names.
struct DocRow {
  std::vector<std::string> keys;  // the backticked names of its first cell
  std::map<std::string, std::string> cells;
  int line = 0;
};

// Each "## `section`" of docs/config.md (its "###" subsections included): its table rows.
using DocSections = std::map<std::string, std::vector<DocRow>>;

inline std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

// The cells of a table line, split at "|" but not at an escaped "\|".
inline std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return cells;
}

inline std::vector<std::string> backticked(const std::string& text) {
  std::vector<std::string> names;
  for (std::size_t open = text.find('`'); open != std::string::npos;) {
    const std::size_t close = text.find('`', open + 1);
    if (close == std::string::npos) break;
    names.push_back(text.substr(open + 1, close - open - 1));
    open = text.find('`', close + 1);
  }
  return names;
}

inline DocSections read_doc_sections(const std::string& text,
                                     std::map<std::string, std::string>& prose) {
  DocSections sections;
  std::string section;
  std::vector<std::string> header;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.starts_with("## ")) {
      const auto names = backticked(line);
      section = line.starts_with("## `") && !names.empty() ? names.front() : "";
      header.clear();
      continue;
    }
    if (section.empty()) continue;
    prose[section] += line + "\n";
    if (!line.starts_with("|")) {
      header.clear();
      continue;
    }
    const auto cells = split_cells(line);
    if (header.empty()) {
      header = cells;
    } else if (!cells.empty() && !cells.front().starts_with("---")) {
      DocRow row{.keys = backticked(cells.front()), .cells = {}, .line = number};
      for (std::size_t i = 0; i < cells.size() && i < header.size(); ++i) {
        row.cells[header[i]] = cells[i];
      }
      if (header.front() == "key") sections[section].push_back(std::move(row));
    }
  }
  return sections;
}

inline DocSections& doc_sections(std::map<std::string, std::string>& prose) {
  static std::map<std::string, std::string> text_of;
  static DocSections sections = read_doc_sections(
      tandem::testing::read_file(tandem::testing::source_path("docs/config.md")), text_of);
  prose = text_of;
  return sections;
}

// The leading number of a cell ("0.95", "1.2 (Table 2)", "1e-3", "2 pi"); std::nullopt for text.
inline std::optional<double> leading_number(const std::string& cell) {
  const std::string text = trim(cell);
  if (text.empty()) return std::nullopt;
  std::size_t used = 0;
  try {
    const double value = std::stod(text, &used);
    if (text.substr(used) == " pi") return value * std::numbers::pi;
    const bool ends = used == text.size() || text[used] == ' ' || text[used] == ',' ||
                      text[used] == ';' || text[used] == '(';
    if (ends) return value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// A range cell's interval: "[0, 1]", "(0, inf)", "(-90, 90)", ">= 0", "> 1", "any", "integer 1 to
// 8", "each (0, inf)", optionally followed by more text; std::nullopt when it gives none.
inline std::optional<Bounds> documented_range(const std::string& cell) {
  std::string text = trim(cell);
  for (const char* prefix : {"each ", "optional, ", "y in "}) {
    if (text.starts_with(prefix)) text = text.substr(std::string(prefix).size());
  }
  if (text == "any" || text.starts_with("any;") || text.starts_with("any,") ||
      text.starts_with("any finite") || text.starts_with("any ")) {
    return Bounds{};
  }
  const auto number = [](const std::string& word) {
    if (word == "inf") return std::numeric_limits<double>::infinity();
    if (word == "-inf") return -std::numeric_limits<double>::infinity();
    return std::stod(word);
  };
  try {
    if (text.starts_with("integer ")) {
      const auto to = text.find(" to ");
      if (to == std::string::npos) return std::nullopt;
      return Bounds{.lower = number(text.substr(8, to - 8)),
                    .upper = number(text.substr(to + 4, text.find_first_of(" ;,", to + 4)))};
    }
    if (text.starts_with(">= ") || text.starts_with("> ")) {
      const bool open = text[1] == ' ';
      const std::string rest = text.substr(open ? 2 : 3);
      return Bounds{.lower = number(rest.substr(0, rest.find_first_of(" ;,"))), .lower_open = open};
    }
    if (text.starts_with("[") || text.starts_with("(")) {
      const auto comma = text.find(',');
      const auto close = text.find_first_of("])", comma);
      if (comma == std::string::npos || close == std::string::npos) return std::nullopt;
      return Bounds{.lower = number(trim(text.substr(1, comma - 1))),
                    .upper = number(trim(text.substr(comma + 1, close - comma - 1))),
                    .lower_open = text[0] == '(',
                    .upper_open = text[close] == ')'};
    }
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

inline bool same_number(double a, double b) {
  return a == b || std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

inline bool same_bounds(const Bounds& a, const Bounds& b) {
  const auto end_equal = [](double x, bool x_open, double y, bool y_open) {
    return std::isinf(x) ? x == y : same_number(x, y) && x_open == y_open;
  };
  return end_equal(a.lower, a.lower_open, b.lower, b.lower_open) &&
         end_equal(a.upper, a.upper_open, b.upper, b.upper_open);
}

inline const DocRow* find_row(const std::vector<DocRow>& rows, const std::string& key) {
  for (const auto& row : rows) {
    for (const auto& name : row.keys) {
      if (name == key) return &row;
    }
  }
  return nullptr;
}

inline std::string cell(const DocRow& row, std::initializer_list<const char*> names) {
  for (const char* name : names) {
    if (const auto it = row.cells.find(name); it != row.cells.end()) return it->second;
  }
  return "";
}

}  // namespace tandem::testing
