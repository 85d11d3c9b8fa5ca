#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/registry.hpp"

namespace tandem::hover {

// The discipline's name (also its config section) and its one description.
inline constexpr const char* kName = "hover_controllability";
inline constexpr const char* kDescription =
    "hover ACAI with rotor failures, thrust-to-weight sizing (paper IV)";

// Its registry entry: name, description, run position (40: after the wing placement, before the
// mass build-up, paper VII step 2), factory and example.
[[nodiscard]] DisciplineEntry discipline();

// Hover controllability (paper section IV and step 2 of section VII), built from the
// "hover_controllability" section: ACAI of the rotor layout at both CG extremes, with every
// single (optionally every pair of) rotor failure, and the smallest thrust-to-weight ratio that
// keeps the worst failure's ACAI above a threshold; the rotor mass items follow the sized thrust.
[[nodiscard]] std::unique_ptr<Component> make_hover_component(const ConfigNode& section);


// A small valid section (the Wigeon's structure) for `tandem list`.
[[nodiscard]] nlohmann::json example_section();

}  // namespace tandem::hover
