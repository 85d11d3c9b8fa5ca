#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "core/config.hpp"

namespace tandem {

// Cross-checks of config numbers that ranges cannot express (one number against another), made
// when a component is built, before the engine binds the numbers.

// The number `object` gives at `key` (not marked as read: the engine binds it later), or none
// when absent or not a number (the binder then reports the type).
[[nodiscard]] std::optional<double> given_number(const nlohmann::json& object,
                                                 std::string_view key);

// Cross-check of two numbers of a config section, made when the component is built, before the
// engine binds them (the engine checks each number only against its own range). When both keys
// hold numbers and section[lower_key] >= section[upper_key], throws InputError at upper_key
// naming both keys, their values and the unit; `reason` says why the order matters.
// A key that is absent or not a number is left to the engine's own check.
void require_increasing(const ConfigNode& section, std::string_view lower_key,
                        std::string_view upper_key, std::string_view unit, std::string_view reason);

}  // namespace tandem
