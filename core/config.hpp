#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/bounds.hpp"

namespace tandem {

// A parsed JSON config that remembers which keys were read, so that every key nobody read can be
// reported as unknown (with the closest known key), and every error names its JSON pointer.
// Keys named "note" (or starting with "note_") are free text for the origin of values, allowed
// anywhere and never read.
class ConfigDocument {
 public:
  // Throws InputError with line and column on malformed JSON; `source` names the file.
  static std::shared_ptr<ConfigDocument> parse(std::string_view text, std::string source);
  static std::shared_ptr<ConfigDocument> load(const std::filesystem::path& path);
  static std::shared_ptr<ConfigDocument> from_json(nlohmann::json json, std::string source);

  [[nodiscard]] const nlohmann::json& json() const { return json_; }
  [[nodiscard]] const std::string& source() const { return source_; }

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

// Checks one number against its range; throws InputError naming pointer, value, unit, range.
void check_number(const std::string& pointer, const nlohmann::json& value, std::string_view unit,
                  const Bounds& bounds);

}  // namespace tandem
