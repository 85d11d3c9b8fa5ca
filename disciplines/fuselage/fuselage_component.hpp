#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/registry.hpp"

namespace tandem::fuselage {

// The fuselage: the one owner of its length, width, height and bottom height (config section
// "fuselage"; the gear, the tail, the derivatives and the mass items read them by name) and of
// its mass and mass centre (Roskam's class-II law at the MTOM of the iterate, or given).
[[nodiscard]] std::unique_ptr<Component> make_fuselage_component(const ConfigNode& section);

// A small valid "fuselage" section (the Wigeon's), for `tandem list`.
[[nodiscard]] nlohmann::json example_section();

// The "fuselage" discipline: its name, description, run position (20) and factory.
[[nodiscard]] DisciplineEntry discipline();

}  // namespace tandem::fuselage
