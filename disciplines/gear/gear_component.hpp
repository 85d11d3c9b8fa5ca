#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/registry.hpp"

namespace tandem::gear {

// Landing-gear placement for ground stability (paper section VI, Eq 83-84, Fig 28), built from
// the "landing_gear" section.
[[nodiscard]] std::unique_ptr<Component> make_landing_gear_component(const ConfigNode& section);

// A small valid "landing_gear" section (the Wigeon's) for listings.
[[nodiscard]] nlohmann::json example_section();

// The "landing_gear" discipline: its name, description, run position (70) and factory.
[[nodiscard]] DisciplineEntry discipline();

}  // namespace tandem::gear
