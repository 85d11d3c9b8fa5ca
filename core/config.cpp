#include "core/config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem {

namespace {

bool is_note(const std::string& key) { return key == "note" || key.rfind("note_", 0) == 0; }

std::string line_and_column(std::string_view text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < std::min(byte, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  // nlohmann reports the byte after the offending token; step back one column when possible.
  if (column > 1) --column;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string value_text(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

std::string unit_text(std::string_view unit) {
  return unit.empty() || unit == "-" ? std::string() : " " + std::string(unit);
}

}  // namespace

std::string describe_json_type(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

void check_number(const std::string& pointer, const nlohmann::json& value, std::string_view unit,
                  const Bounds& bounds) {
  if (value.is_string()) {
    // JSON has no NaN or infinity; accept their usual spellings only to reject them clearly.
    const auto text = value.get<std::string>();
    if (text == "NaN" || text == "nan" || text == "inf" || text == "-inf" || text == "Infinity") {
      throw InputError(pointer, "value " + text + " is not a finite number; expected" +
                                    unit_text(unit) + " in " + bounds.describe());
    }
  }
  if (!value.is_number()) {
    throw InputError(pointer, "expected a number" + unit_text(unit) + ", got " +
                                  describe_json_type(value) + " " + value_text(value));
  }
  const double number = value.get<double>();
  if (!bounds.contains(number)) {
    throw InputError(pointer, "value " + format_number(number) + unit_text(unit) +
                                  " is outside the allowed range " + bounds.describe() +
                                  unit_text(unit));
  }
}

ConfigDocument::ConfigDocument(nlohmann::json json, std::string source)
    : json_(std::move(json)), source_(std::move(source)) {}

std::shared_ptr<ConfigDocument> ConfigDocument::from_json(nlohmann::json json, std::string source) {
  if (!json.is_object()) {
    throw InputError(
        "", source + ": the config must be a JSON object, got " + describe_json_type(json));
  }
  return std::shared_ptr<ConfigDocument>(new ConfigDocument(std::move(json), std::move(source)));
}

std::shared_ptr<ConfigDocument> ConfigDocument::parse(std::string_view text, std::string source) {
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    std::string reason = error.what();
    const auto colon = reason.find(": ", reason.find("parse error"));
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    throw InputError(
        "", source + ": malformed JSON at " + line_and_column(text, error.byte) + ": " + reason);
  }
  return from_json(std::move(json), std::move(source));
}

std::shared_ptr<ConfigDocument> ConfigDocument::load(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw InputError("", "cannot open config file " + path.string());
  std::stringstream text;
  text << file.rdbuf();
  return parse(text.str(), path.string());
}

void ConfigDocument::mark_read(const std::string& pointer) const { read_.insert(pointer); }

void ConfigDocument::mark_asked(const std::string& object_pointer, const std::string& key) const {
  asked_[object_pointer].insert(key);
}

void ConfigDocument::check_unknown_keys(const std::vector<std::string>& skip) const {
  check_object(json_, "", skip);
}

void ConfigDocument::check_object(const nlohmann::json& object, const std::string& pointer,
                                  const std::vector<std::string>& skip) const {
  const auto asked = asked_.find(pointer);
  for (const auto& [key, value] : object.items()) {
    const std::string child = pointer + "/" + key;
    if (is_note(key) || read_.count(child) > 0) continue;
    if (pointer.empty() && std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    const bool entered = asked_.count(child) > 0;
    if (entered && value.is_object()) {
      check_object(value, child, skip);
      continue;
    }
    if (entered && value.is_array()) {
      for (std::size_t i = 0; i < value.size(); ++i) {
        const std::string element = child + "/" + std::to_string(i);
        if (value[i].is_object() && read_.count(element) == 0)
          check_object(value[i], element, skip);
      }
      continue;
    }
    std::vector<std::string> known;
    if (asked != asked_.end()) known.assign(asked->second.begin(), asked->second.end());
    const std::string suggestion = closest_match(key, known);
    throw InputError(
        child, "unknown key \"" + key + "\"" +
                   (suggestion.empty() ? std::string() : "; did you mean \"" + suggestion + "\"?"));
  }
}

ConfigNode::ConfigNode(std::shared_ptr<const ConfigDocument> document, const nlohmann::json* node,
                       std::string pointer)
    : document_(std::move(document)), node_(node), pointer_(std::move(pointer)) {}

ConfigNode ConfigNode::root(const std::shared_ptr<const ConfigDocument>& document) {
  return ConfigNode(document, &document->json(), "");
}

std::string ConfigNode::pointer_of(std::string_view key) const {
  return pointer_ + "/" + std::string(key);
}

const nlohmann::json* ConfigNode::find(std::string_view key) const {
  document_->mark_asked(pointer_, std::string(key));
  if (!node_->is_object()) return nullptr;
  const auto it = node_->find(std::string(key));
  return it == node_->end() ? nullptr : &*it;
}

bool ConfigNode::has(std::string_view key) const { return find(key) != nullptr; }

const nlohmann::json& ConfigNode::require(std::string_view key) const {
  const nlohmann::json* value = find(key);
  if (value == nullptr) {
    throw InputError(pointer_of(key), "missing required key \"" + std::string(key) + "\"");
  }
  return *value;
}

ConfigNode ConfigNode::object(std::string_view key) const {
  const nlohmann::json& value = require(key);
  if (!value.is_object()) {
    throw InputError(pointer_of(key), "expected an object, got " + describe_json_type(value));
  }
  document_->mark_asked(pointer_of(key), "");
  return ConfigNode(document_, &value, pointer_of(key));
}

std::optional<ConfigNode> ConfigNode::optional_object(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return object(key);
}

std::vector<ConfigNode> ConfigNode::array(std::string_view key, std::size_t min_size) const {
  const nlohmann::json& value = require(key);
  if (!value.is_array()) {
    throw InputError(pointer_of(key), "expected an array, got " + describe_json_type(value));
  }
  if (value.size() < min_size) {
    throw InputError(pointer_of(key), "expected at least " + std::to_string(min_size) + " element" +
                                          (min_size == 1 ? "" : "s") + ", got " +
                                          std::to_string(value.size()));
  }
  document_->mark_asked(pointer_of(key), "");
  std::vector<ConfigNode> elements;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string element = pointer_of(key) + "/" + std::to_string(i);
    if (!value[i].is_object()) document_->mark_read(element);
    elements.emplace_back(document_, &value[i], element);
  }
  return elements;
}

std::string ConfigNode::string(std::string_view key) const {
  const nlohmann::json& value = require(key);
  if (!value.is_string()) {
    throw InputError(pointer_of(key), "expected a string, got " + describe_json_type(value) + " " +
                                          value_text(value));
  }
  document_->mark_read(pointer_of(key));
  return value.get<std::string>();
}

std::string ConfigNode::string(std::string_view key, std::string fallback) const {
  return has(key) ? string(key) : fallback;
}

std::string ConfigNode::choice(std::string_view key, const std::vector<std::string>& choices,
                               std::optional<std::string> fallback) const {
  if (fallback && !has(key)) return *fallback;
  const std::string value = string(key);
  for (const auto& c : choices) {
    if (c == value) return value;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  const std::string suggestion = closest_match(value, choices);
  throw InputError(pointer_of(key),
                   "\"" + value + "\" is not one of " + list +
                       (suggestion.empty() ? "" : "; did you mean \"" + suggestion + "\"?"));
}

double ConfigNode::number(std::string_view key, std::string_view unit, const Bounds& bounds) const {
  const nlohmann::json& value = require(key);
  check_number(pointer_of(key), value, unit, bounds);
  document_->mark_read(pointer_of(key));
  return value.get<double>();
}

double ConfigNode::number(std::string_view key, std::string_view unit, const Bounds& bounds,
                          double fallback) const {
  return has(key) ? number(key, unit, bounds) : fallback;
}

std::vector<double> ConfigNode::numbers(std::string_view key, std::string_view unit,
                                        const Bounds& bounds, std::size_t size) const {
  const nlohmann::json& value = require(key);
  if (!value.is_array() || value.size() != size) {
    throw InputError(pointer_of(key), "expected an array of " + std::to_string(size) +
                                          " numbers, got " + describe_json_type(value) + " " +
                                          value_text(value));
  }
  std::vector<double> result;
  for (std::size_t i = 0; i < size; ++i) {
    check_number(pointer_of(key) + "/" + std::to_string(i), value[i], unit, bounds);
    result.push_back(value[i].get<double>());
  }
  document_->mark_read(pointer_of(key));
  return result;
}

long ConfigNode::integer(std::string_view key, long lower, long upper) const {
  const nlohmann::json& value = require(key);
  if (!value.is_number_integer()) {
    throw InputError(pointer_of(key), "expected a whole number in [" + std::to_string(lower) +
                                          ", " + std::to_string(upper) + "], got " +
                                          describe_json_type(value) + " " + value_text(value));
  }
  const long number = value.get<long>();
  if (number < lower || number > upper) {
    throw InputError(pointer_of(key),
                     "value " + std::to_string(number) + " is outside the allowed range [" +
                         std::to_string(lower) + ", " + std::to_string(upper) + "]");
  }
  document_->mark_read(pointer_of(key));
  return number;
}

long ConfigNode::integer(std::string_view key, long lower, long upper, long fallback) const {
  return has(key) ? integer(key, lower, upper) : fallback;
}

bool ConfigNode::boolean(std::string_view key, bool fallback) const {
  if (!has(key)) return fallback;
  const nlohmann::json& value = require(key);
  if (!value.is_boolean()) {
    throw InputError(pointer_of(key), "expected true or false, got " + describe_json_type(value) +
                                          " " + value_text(value));
  }
  document_->mark_read(pointer_of(key));
  return value.get<bool>();
}

void ConfigNode::mark_read() const { document_->mark_read(pointer_); }

}  // namespace tandem
