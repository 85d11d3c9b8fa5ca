#pragma once

#include "core/registry.hpp"

namespace tandem::mass {

// The CG excursion (paper section II, Fig 2; section VII step 3 after the mass build-up): the
// loading diagram of each boarding order, the CG envelope with its margin, the highest CG, the CG
// at OEM and at MTOM, in cruise and in hover. Built from the "cg_excursion" section. The items are
// those of the "mass" section (names, categories and rows read from it at assembly; masses and
// positions from the mass discipline's mass.items.* outputs), unless the section gives its own
// "items" with mass and position (a stand-alone evaluation, `tandem eval cg_excursion`).
// Its registry entry: name "cg_excursion" (also its config section), description, run position
// (60), factory and example section.
[[nodiscard]] DisciplineEntry cg_excursion_discipline();

}  // namespace tandem::mass
