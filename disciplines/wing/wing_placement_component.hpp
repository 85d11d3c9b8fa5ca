#pragma once

#include "core/registry.hpp"

namespace tandem::wing {

// The wing placement and sizing discipline (paper III.A-B, Eq 1-10), built from the
// "wing_placement" section: both wings' geometry, lift and drag slopes, downwash, neutral point,
// static margin at the aft CG, forward CG limit for pitch control at stall, wing masses.
// Its registry entry: name "wing_placement" (also its config section), description, run position
// (30), factory and example section.
[[nodiscard]] DisciplineEntry wing_placement_discipline();

}  // namespace tandem::wing
