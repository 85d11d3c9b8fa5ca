#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/bounds.hpp"

namespace tandem {

// Every file the engine reads goes through read_input_file: it must be a regular file (not a
// directory, a device such as /dev/zero, a FIFO or a socket) of at most this many bytes.
inline constexpr std::uintmax_t kMaxInputFileBytes = 64ull << 20;

// The whole content of the input file at `path`. Throws InputError(pointer, "cannot open <what>
// <path>: <reason>") when the path is empty, does not exist, is not a regular file or is larger
// than kMaxInputFileBytes; a FIFO or a device is refused without being read.
[[nodiscard]] std::string read_input_file(const std::filesystem::path& path,
                                          std::string_view what = "config file",
                                          const std::string& pointer = "");

// Strict JSON: the text parsed with every error an InputError (exit 2) that names `source`, the
// JSON pointer, and for syntax errors the line and column. Refused besides malformed JSON: a
// number beyond the range of a double (1e400), a key given twice in one object, nesting deeper
// than kMaxJsonDepth. Invalid UTF-8 is malformed JSON. Does not resolve "extends".
inline constexpr std::size_t kMaxJsonDepth = 256;
[[nodiscard]] nlohmann::json parse_strict_json(std::string_view text, const std::string& source);

// read_input_file, then parse_strict_json (for files that are not configs: a study, a result).
[[nodiscard]] nlohmann::json read_json_file(const std::filesystem::path& path,
                                            std::string_view what, const std::string& pointer = "");

// One RFC 6901 reference token: "~" as "~0", "/" as "~1"; control characters (a NUL in a key)
// are shown as JSON escapes (backslash, u, four hex digits), so that no message is cut short.
[[nodiscard]] std::string pointer_token(std::string_view key);

// The hint of a message about an unknown `key`: "; did you mean "<closest of known>"?", or ""
// when none is close enough to be a likely typo.
[[nodiscard]] std::string did_you_mean(const std::string& key,
                                       const std::vector<std::string>& known);

// Whether `key` is free text: "note" or "note_..." (allowed anywhere in a config, never read).
[[nodiscard]] bool is_note_key(std::string_view key);

// A parsed JSON config that remembers which keys were read, so that every key nobody read can be
// reported as unknown (with the closest known key), and every error names its JSON pointer.
// Keys named "note" (or starting with "note_") are free text for the origin of values, allowed
// anywhere and never read.
//
// Composition (docs/config.md, "Composing configs"): a config with "extends": "base.json" (a path
// relative to the extending file) is its base, resolved recursively, with the extending file's
// keys merged over it (RFC 7396 merge patch, plus merging into arrays of named objects by name),
// then its "overrides" ({JSON pointer: value}) applied. json() is the resolved config, without
// "extends" and "overrides". Composition errors name the file and the pointer in it.
class ConfigDocument {
 public:
  // Throws InputError with line and column on malformed JSON; `source` names the file, and
  // "extends" is resolved relative to its directory.
  static std::shared_ptr<ConfigDocument> parse(std::string_view text, std::string source);
  // read_input_file (`what` and `pointer` name the file in messages), then parse.
  static std::shared_ptr<ConfigDocument> load(const std::filesystem::path& path,
                                              std::string_view what = "config file",
                                              const std::string& pointer = "");
  static std::shared_ptr<ConfigDocument> from_json(nlohmann::json json, std::string source);

  [[nodiscard]] const nlohmann::json& json() const { return json_; }
  [[nodiscard]] const std::string& source() const { return source_; }
  // The files of the extends chain, this one first, its base last (just `source` without one).
  [[nodiscard]] const std::vector<std::string>& files() const { return files_; }
  // The file of the chain that gave the value at `pointer` of json().
  [[nodiscard]] std::string origin(const std::string& pointer) const;

  // Throws InputError for the first key that was never read nor asked for. Top-level sections
  // in `skip` are left for a later call (a driver that reads its own section after assembly).
  void check_unknown_keys(const std::vector<std::string>& skip = {}) const;

  // Bookkeeping used by ConfigNode.
  void mark_read(const std::string& pointer) const;
  void mark_asked(const std::string& object_pointer, const std::string& key) const;

 private:
  ConfigDocument(nlohmann::json json, std::string source);
  void check_object(const nlohmann::json& object, const std::string& pointer,
                    const std::vector<std::string>& skip) const;

  nlohmann::json json_;
  std::string source_;
  std::vector<std::string> files_;
  // Pointer of json() -> the file that set the value there (and below, unless a longer pointer
  // says otherwise); the root maps to the last base.
  std::map<std::string, std::string> origins_;
  mutable std::set<std::string> read_;
  mutable std::map<std::string, std::set<std::string>> asked_;
};

// A node of a config document with its JSON pointer. Typed getters check the type and range and
// throw InputError naming the pointer, the value, the unit and the allowed range.
class ConfigNode {
 public:
  ConfigNode(std::shared_ptr<const ConfigDocument> document, const nlohmann::json* node,
             std::string pointer);
  static ConfigNode root(const std::shared_ptr<const ConfigDocument>& document);

  [[nodiscard]] const std::string& pointer() const { return pointer_; }
  [[nodiscard]] const std::shared_ptr<const ConfigDocument>& document() const { return document_; }
  [[nodiscard]] const nlohmann::json& json() const { return *node_; }
  [[nodiscard]] std::string pointer_of(std::string_view key) const;
  [[nodiscard]] bool has(std::string_view key) const;

  [[nodiscard]] ConfigNode object(std::string_view key) const;
  [[nodiscard]] std::optional<ConfigNode> optional_object(std::string_view key) const;
  // The elements of the array at `key`; `min_size` elements at least.
  [[nodiscard]] std::vector<ConfigNode> array(std::string_view key, std::size_t min_size = 0) const;
  [[nodiscard]] std::string string(std::string_view key) const;
  [[nodiscard]] std::string string(std::string_view key, std::string fallback) const;
  // One of `choices`; the message lists them.
  [[nodiscard]] std::string choice(std::string_view key, const std::vector<std::string>& choices,
                                   std::optional<std::string> fallback = std::nullopt) const;
  [[nodiscard]] double number(std::string_view key, std::string_view unit,
                              const Bounds& bounds) const;
  [[nodiscard]] double number(std::string_view key, std::string_view unit, const Bounds& bounds,
                              double fallback) const;
  [[nodiscard]] std::vector<double> numbers(std::string_view key, std::string_view unit,
                                            const Bounds& bounds, std::size_t size) const;
  [[nodiscard]] long integer(std::string_view key, long lower, long upper) const;
  [[nodiscard]] long integer(std::string_view key, long lower, long upper, long fallback) const;
  [[nodiscard]] bool boolean(std::string_view key, bool fallback) const;

  // Marks this node and everything below it as read (for sections handled as a whole).
  void mark_read() const;

 private:
  [[nodiscard]] const nlohmann::json* find(std::string_view key) const;
  [[nodiscard]] const nlohmann::json& require(std::string_view key) const;

  std::shared_ptr<const ConfigDocument> document_;
  const nlohmann::json* node_;
  std::string pointer_;
};

// The JSON type of a value for messages: "a string", "an array", ...
[[nodiscard]] std::string describe_json_type(const nlohmann::json& value);

// One entry of an options table (the solver's, an optimiser backend's) read into its field, by
// the field's type: a boolean, a number in `bounds`, or a whole number in `bounds`. The field's
// value is the default.
template <class Field>
void read_option(const ConfigNode& section, std::string_view key, std::string_view unit,
                 const Bounds& bounds, Field& field) {
  if constexpr (std::is_same_v<Field, bool>) {
    field = section.boolean(key, field);
  } else if constexpr (std::is_same_v<Field, double>) {
    field = section.number(key, unit, bounds, field);
  } else {
    field = static_cast<Field>(section.integer(key, static_cast<long>(bounds.lower),
                                               static_cast<long>(bounds.upper),
                                               static_cast<long>(field)));
  }
}

// Checks one number against its range; throws InputError naming pointer, value, unit, range.
void check_number(const std::string& pointer, const nlohmann::json& value, std::string_view unit,
                  const Bounds& bounds);

}  // namespace tandem
