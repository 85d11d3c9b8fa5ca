#pragma once

#include "core/registry.hpp"

namespace tandem::dynamics {

// Open-loop cruise dynamics from given stability and control derivatives (paper III.E): the
// "cruise_dynamics" section holds the derivatives by their Table 5 names (missing ones are 0; in
// a full model stability_derivatives gives them) and the reference quantities muc, mub, KX2, KY2,
// KZ2, KXZ, CL, V0_m_s, chord_m, span_m. Outputs: eigenvalues of both motions, the asymmetric
// modes, the zeros of every input -> state channel, and with "responses" the Fig 17-19 time
// responses. `tandem eval cruise_dynamics` runs this component on such a section.
// Its registry entry: run position 130 (after stability_derivatives, whose outputs it reads),
// post-convergence.
[[nodiscard]] DisciplineEntry discipline();

}  // namespace tandem::dynamics
