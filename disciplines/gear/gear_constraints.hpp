#pragma once

#include <vector>

#include "core/constraint.hpp"

namespace tandem::gear {

// The ground-stability requirements of paper section VI (criteria 1-5, Eq 83-84, Fig 28) on the
// landing gear's outputs, with the track-width limit and the feasibility flag.
[[nodiscard]] std::vector<ConstraintSpec> gear_constraints();

}  // namespace tandem::gear
