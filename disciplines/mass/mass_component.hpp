#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"

namespace tandem::mass {

// The mass, CG and loading discipline (paper section II, Fig 2), built from the "mass" section.
[[nodiscard]] std::unique_ptr<Component> make_mass_component(const ConfigNode& section);

// A small valid "mass" section (one empty item, a pilot, a passenger row, luggage) for listings.
[[nodiscard]] nlohmann::json example_section();

}  // namespace tandem::mass
