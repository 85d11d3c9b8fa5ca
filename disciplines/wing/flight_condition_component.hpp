#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/registry.hpp"

namespace tandem::wing {

// The flight-condition discipline (ISA cruise air, Mach, dynamic pressure, V_MC), built from the
// "flight_condition" section. It runs first: every cruise discipline reads its outputs.
[[nodiscard]] std::unique_ptr<Component> make_flight_condition_component(const ConfigNode& section);

// A small valid "flight_condition" section (the Wigeon cruise), for `tandem list`.
[[nodiscard]] nlohmann::json flight_condition_example();

// The "flight_condition" discipline: its name, description, run position (10) and factory.
[[nodiscard]] DisciplineEntry flight_condition_discipline();

}  // namespace tandem::wing
