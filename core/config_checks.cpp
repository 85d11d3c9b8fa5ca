#include "disciplines/wing/config_checks.hpp"

#include <string>

#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem::wing {

void require_increasing(const ConfigNode& section, std::string_view lower_key,
                        std::string_view upper_key, std::string_view unit,
                        std::string_view reason) {
  if (!section.has(lower_key) || !section.has(upper_key)) return;
  const auto& lower_json = section.json().at(std::string(lower_key));
  const auto& upper_json = section.json().at(std::string(upper_key));
  if (!lower_json.is_number() || !upper_json.is_number()) return;
  const double lower = lower_json.get<double>();
  const double upper = upper_json.get<double>();
  if (lower < upper) return;
  const std::string unit_text = unit == "-" ? "" : " " + std::string(unit);
  throw InputError(section.pointer_of(upper_key),
                   std::string(upper_key) + " = " + format_number(upper) + unit_text +
                       " must be greater than " + std::string(lower_key) + " = " +
                       format_number(lower) + unit_text + " (" + std::string(reason) + ")");
}

}  // namespace tandem::wing
