#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/registry.hpp"

namespace tandem::wing {

// The wing placement and sizing discipline (paper III.A-B, Eq 1-10), built from the
// "wing_placement" section: both wings' geometry, lift and drag slopes, downwash, neutral point,
// static margin at the aft CG, forward CG limit for pitch control at stall, wing masses.
[[nodiscard]] std::unique_ptr<Component> make_wing_placement_component(const ConfigNode& section);

// A small valid "wing_placement" section (the Wigeon), for `tandem list`.
[[nodiscard]] nlohmann::json wing_placement_example();

// The "wing_placement" discipline: its name, description, run position (30) and factory.
[[nodiscard]] DisciplineEntry wing_placement_discipline();

}  // namespace tandem::wing
