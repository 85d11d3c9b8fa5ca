#include <cstdio>

#include "core/config.hpp"
#include "core/config_detail.hpp"
#include "core/text.hpp"

namespace tandem {

namespace config_detail {

std::string printable(std::string_view text, bool escape_non_ascii) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    char buffer[8];
    if (byte < 0x20 || byte == 0x7f) {
      std::snprintf(buffer, sizeof buffer, "\\u%04x", byte);
      out += buffer;
    } else if (escape_non_ascii && byte > 0x7f) {
      std::snprintf(buffer, sizeof buffer, "\\x%02x", byte);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out;
}

std::string quote_text(std::string_view text) { return "\"" + printable(text) + "\""; }

std::string value_text(const nlohmann::json& value) {
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

}  // namespace config_detail

std::string did_you_mean(const std::string& key, const std::vector<std::string>& known) {
  const std::string suggestion = closest_match(key, known);
  return suggestion.empty() ? std::string()
                            : "; did you mean " + config_detail::quote_text(suggestion) + "?";
}

bool is_note_key(std::string_view key) { return key == "note" || key.starts_with("note_"); }

std::string pointer_token(std::string_view key) {
  std::string token;
  token.reserve(key.size());
  for (const char c : key) {
    if (c == '~') {
      token += "~0";
    } else if (c == '/') {
      token += "~1";
    } else {
      token += c;
    }
  }
  return config_detail::printable(token);
}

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

}  // namespace tandem
