#pragma once

#include <string_view>

#include "core/config.hpp"

namespace tandem::wing {

// Cross-check of two numbers of a config section, made when the component is built, before the
// engine binds them (the engine checks each number only against its own range). When both keys
// hold numbers and section[lower_key] >= section[upper_key], throws InputError at upper_key
// naming both keys, their values and the unit; `reason` says why the order matters.
// A key that is absent or not a number is left to the engine's own check.
void require_increasing(const ConfigNode& section, std::string_view lower_key,
                        std::string_view upper_key, std::string_view unit, std::string_view reason);

}  // namespace tandem::wing
