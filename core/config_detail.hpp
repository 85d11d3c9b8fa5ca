#pragma once

// What the parts of the config reader share (config.cpp, config_node.cpp, config_compose.cpp,
// strict_json.cpp, input_file.cpp, config_text.cpp); not for use outside core/config*.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace tandem::config_detail {

// `text` with control characters as JSON escapes, and with `escape_non_ascii` every byte above
// 0x7f as \xNN (the parser's "last read" token can hold invalid UTF-8).
[[nodiscard]] std::string printable(std::string_view text, bool escape_non_ascii = false);
// printable(text) in double quotes.
[[nodiscard]] std::string quote_text(std::string_view text);
// A value as compact JSON for messages, cut to 60 characters.
[[nodiscard]] std::string value_text(const nlohmann::json& value);

// A config resolved through its "extends" chain (docs/config.md, "Composing configs").
struct Composed {
  nlohmann::json document;
  std::vector<std::string> files;  // this file first
  // Pointer of the document -> the file that set the value there (see ConfigDocument).
  std::map<std::string, std::string> origins;
};

// A file on the extends chain being resolved: its name for messages and its identity.
struct ChainLink {
  std::string name;
  std::string identity;
};

// The identity of a file for cycle detection: its canonical path where it exists.
[[nodiscard]] std::string file_identity(const std::filesystem::path& path);

// `raw` (the parsed file `source`) with its "extends" resolved recursively and its "overrides"
// applied; `chain` holds the files being resolved (for cycles), `source` last.
[[nodiscard]] Composed compose(nlohmann::json raw, const std::string& source,
                               std::vector<ChainLink>& chain);

}  // namespace tandem::config_detail
