#pragma once

#include "core/registry.hpp"

namespace tandem::fuselage {

// The fuselage: the one owner of its length, width, height and bottom height (config section
// "fuselage"; the gear, the tail, the derivatives and the mass items read them by name) and of
// its mass and mass centre (Roskam's class-II law at the MTOM of the iterate, or given).
// Its registry entry: name "fuselage" (also its config section), description, run position (20),
// factory and example section.
[[nodiscard]] DisciplineEntry discipline();

}  // namespace tandem::fuselage
