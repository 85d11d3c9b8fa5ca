#pragma once

#include <vector>

#include "core/constraint.hpp"
#include "disciplines/gear/gear_placement.hpp"

namespace tandem::gear {

// The ground-stability requirements of paper section VI (criteria 1-5, Eq 83-84, Fig 28) on the
// landing gear's outputs, with the track-width limit and the feasibility flag. Skids (our
// extension): criterion 2 (gear.nose_load, gear.main_load) does not apply and is left out;
// gear.tip_forward is added; the track limit is on the one skid track.
[[nodiscard]] std::vector<ConstraintSpec> gear_constraints(GearType type = GearType::wheels);

}  // namespace tandem::gear
