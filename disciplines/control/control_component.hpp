#pragma once

#include "core/registry.hpp"

namespace tandem::control {

// Cruise flight control (paper III.F): pitch-attitude and heading controllers closed around the
// open-loop A, B built from the derivatives and reference quantities of cruise_dynamics, gains from
// the config or tuned, margins, closed-loop poles and step-response figures as outputs with
// constraints. Built from the "cruise_control" section; `tandem eval cruise_control` runs it on a
// section whose "coupled" object gives the derivatives and reference quantities by name.
// Its registry entry: run position 140 (after cruise_dynamics), post-convergence.
[[nodiscard]] DisciplineEntry discipline();

}  // namespace tandem::control
