#pragma once

#include "core/registry.hpp"

namespace tandem::hover {

// Hover controllability (paper section IV and step 2 of section VII), built from the
// "hover_controllability" section: ACAI of the rotor layout at both CG extremes, with every
// single (optionally every pair of) rotor failure, and the smallest thrust-to-weight ratio that
// keeps the worst failure's ACAI above a threshold; the rotor mass items follow the sized thrust.
// Its registry entry: name, description, run position (40: after the wing placement, before the
// mass build-up, paper VII step 2), factory and example.
[[nodiscard]] DisciplineEntry discipline();

}  // namespace tandem::hover
