#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"

namespace tandem::hover {

// Hover controllability (paper section IV and step 2 of section VII), built from the
// "hover_controllability" section: ACAI of the rotor layout at both CG extremes, with every
// single (optionally every pair of) rotor failure, and the smallest thrust-to-weight ratio that
// keeps the worst failure's ACAI above a threshold; the rotor mass items follow the sized thrust.
[[nodiscard]] std::unique_ptr<Component> make_hover_component(const ConfigNode& section);

// `tandem eval hover_controllability INPUT.json`: the ACAI of one explicit rotor set at one CG,
// its controllability rank and every single failure (keys: mass_kg, gravity_m_s2, cg_x_m, cg_y_m,
// rotors, optional pair_failures and inertias). Throws InputError naming the key.
[[nodiscard]] nlohmann::json evaluate_hover(const ConfigNode& input);

// A small valid section (the Wigeon's structure) for `tandem list`.
[[nodiscard]] nlohmann::json example_section();

}  // namespace tandem::hover
