#pragma once

#include "core/registry.hpp"

namespace tandem::mass {

// The mass build-up (paper section II; section VII step 3), built from the "mass" section: the
// items' masses (given, from their sizing discipline, or a fraction of MTOM), their hover and
// cruise positions and their own inertia (given, or from a shape), summed into OEM, battery,
// payload, MTOM and the inertia about the cruise CG at MTOM. Publishes the item list as vectors in
// item order (mass.items.mass_kg, mass.items.hover_x_m ..., mass.items.cruise_x_m ...), which the
// CG excursion (cg_excursion_component.hpp) turns into the loading diagram and the CG envelope.
// Its registry entry: name "mass" (also its config section), description, run position (50),
// factory and example section.
[[nodiscard]] DisciplineEntry mass_discipline();

}  // namespace tandem::mass
