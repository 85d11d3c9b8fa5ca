#pragma once

#include "core/registry.hpp"
#include "core/units.hpp"

namespace tandem::tail {

// Vertical tail and rudder sizing (paper III.C.1, Eq 11-28), from the "vertical_tail" section:
// the tail area is the larger of the stability (C_n_beta target, Eq 21) and the engine-out
// controllability (Eq 28) requirement, each with the arm of the tail it sizes (Eq 14).
// Its registry entry: name "vertical_tail" (also its config section), description, run position
// (80), factory and example section.
[[nodiscard]] DisciplineEntry vertical_tail_discipline();

// Elevon sizing (paper III.C.2, Eq 29-31, 37, 1), from the "elevon" section: the smallest chord
// ratio, up to the wing-box limit, that lets the aircraft pitch up at stall at the forward CG;
// produces the lift changes the wing placement's controllability limit (Eq 4) uses.
// Its registry entry: name "elevon" (also its config section), description, run position (90),
// factory and example section.
[[nodiscard]] DisciplineEntry elevon_discipline();

// Aileron sizing (paper III.C.3, Eq 32-38), from the "aileron" section: the inner edge and area
// ratio of an aileron inside the elevon that rolls 60 deg in 1.3 s at V_MC.
// Its registry entry: name "aileron" (also its config section), description, run position (110),
// factory and example section.
[[nodiscard]] DisciplineEntry aileron_discipline();

}  // namespace tandem::tail
