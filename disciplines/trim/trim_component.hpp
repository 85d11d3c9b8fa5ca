#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/registry.hpp"

namespace tandem::trim {

// The cruise trim in the coupled loop (config section "cruise_trim"): lift equals weight, Eq 1
// about the CG is zero and thrust equals drag, at MTOM and at each end of the CG envelope with
// that loading state's own mass. It owns the cruise lift split, the drag, the thrust per engine
// and the cruise shaft power, which the wing placement (Eq 1, 5, 7, 9), the vertical tail
// (Eq 17, 23) and the derivatives read by name.
[[nodiscard]] std::unique_ptr<Component> make_cruise_trim_component(const ConfigNode& section);

// A small valid "cruise_trim" section (per-wing polars), for `tandem list`.
[[nodiscard]] nlohmann::json example_section();

// The "cruise_trim" discipline: its name, description, run position (100) and factory.
[[nodiscard]] DisciplineEntry discipline();

}  // namespace tandem::trim
