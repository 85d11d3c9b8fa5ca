#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/registry.hpp"

namespace tandem::control {

// The discipline's name (also its config section) and its one description.
inline constexpr const char* kName = "cruise_control";
inline constexpr const char* kDescription =
    "cruise pitch-attitude and heading controllers: tuning, margins, closed-loop poles and step "
    "responses (paper III.F)";

// Its registry entry: run position 140 (after cruise_dynamics), post-convergence.
[[nodiscard]] DisciplineEntry discipline();

// Cruise flight control (paper III.F): pitch-attitude and heading controllers closed around the
// open-loop A, B built from the derivatives and reference quantities of cruise_dynamics, gains from
// the config or tuned, margins, closed-loop poles and step-response figures as outputs with
// constraints. Built from the "cruise_control" section; `tandem eval cruise_control` runs it on a
// section whose "coupled" object gives the derivatives and reference quantities by name.
[[nodiscard]] std::unique_ptr<Component> make_control_component(const ConfigNode& section);


[[nodiscard]] nlohmann::json example_section();

}  // namespace tandem::control
