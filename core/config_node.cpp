#include "core/config.hpp"
#include "core/config_detail.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem {

namespace {

using config_detail::quote_text;
using config_detail::value_text;

std::string unit_text(std::string_view unit) {
  return unit.empty() || unit == "-" ? std::string() : " " + std::string(unit);
}

}  // namespace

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

ConfigNode::ConfigNode(std::shared_ptr<const ConfigDocument> document, const nlohmann::json* node,
                       std::string pointer)
    : document_(std::move(document)), node_(node), pointer_(std::move(pointer)) {}

ConfigNode ConfigNode::root(const std::shared_ptr<const ConfigDocument>& document) {
  return ConfigNode(document, &document->json(), "");
}

std::string ConfigNode::pointer_of(std::string_view key) const {
  return pointer_ + "/" + pointer_token(key);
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
  throw InputError(pointer_of(key),
                   quote_text(value) + " is not one of " + list + did_you_mean(value, choices));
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
