#include "core/config_checks.hpp"

#include <string>

#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem {

std::optional<double> given_number(const nlohmann::json& object, std::string_view key) {
  const std::string name(key);
  if (!object.is_object() || !object.contains(name) || !object[name].is_number()) {
    return std::nullopt;
  }
  return object[name].get<double>();
}

void require_increasing(const ConfigNode& section, std::string_view lower_key,
                        std::string_view upper_key, std::string_view unit,
                        std::string_view reason) {
  const auto lower_given = given_number(section.json(), lower_key);
  const auto upper_given = given_number(section.json(), upper_key);
  if (!lower_given || !upper_given) return;
  const double lower = *lower_given;
  const double upper = *upper_given;
  if (lower < upper) return;
  const std::string unit_text = unit == "-" ? "" : " " + std::string(unit);
  throw InputError(section.pointer_of(upper_key),
                   std::string(upper_key) + " = " + format_number(upper) + unit_text +
                       " must be greater than " + std::string(lower_key) + " = " +
                       format_number(lower) + unit_text + " (" + std::string(reason) + ")");
}

}  // namespace tandem
