#pragma once

#include "core/registry.hpp"

namespace tandem::gear {

// Landing-gear placement for ground stability (paper section VI, Eq 83-84, Fig 28), built from
// the "landing_gear" section.
// Its registry entry: name "landing_gear" (also its config section), description, run position
// (70), factory and example section.
[[nodiscard]] DisciplineEntry discipline();

}  // namespace tandem::gear
