#pragma once

#include "core/registry.hpp"

namespace tandem::derivatives {

// The "stability_derivatives" discipline (paper III.D): every derivative of Table 5 and the
// reference quantities of the equations of motion (Eq 75-78) from the converged geometry, for the
// cruise_dynamics discipline; runs once after convergence.
// Its registry entry: name "stability_derivatives" (also its config section), description, run
// position (120), factory and example section.
[[nodiscard]] DisciplineEntry discipline();

}  // namespace tandem::derivatives
