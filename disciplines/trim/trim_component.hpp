#pragma once

#include "core/registry.hpp"

namespace tandem::trim {

// The cruise trim in the coupled loop (config section "cruise_trim"): lift equals weight, Eq 1
// about the CG is zero and thrust equals drag, at MTOM and at each end of the CG envelope with
// that loading state's own mass. It owns the cruise lift split, the drag, the thrust per engine
// and the cruise shaft power, which the wing placement (Eq 1, 5, 7, 9), the vertical tail
// (Eq 17, 23) and the derivatives read by name.
// Its registry entry: name "cruise_trim" (also its config section), description, run position
// (100), factory and example section.
[[nodiscard]] DisciplineEntry discipline();

}  // namespace tandem::trim
