#pragma once

#include "core/registry.hpp"

namespace tandem::wing {

// The flight-condition discipline (ISA cruise air, Mach, dynamic pressure, V_MC), built from the
// "flight_condition" section. It runs first: every cruise discipline reads its outputs.
// Its registry entry: name "flight_condition" (also its config section), description, run position
// (10), factory and example section.
[[nodiscard]] DisciplineEntry flight_condition_discipline();

}  // namespace tandem::wing
