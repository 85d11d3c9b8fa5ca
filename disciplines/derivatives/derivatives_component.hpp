#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/registry.hpp"

namespace tandem::derivatives {

// The "stability_derivatives" discipline (paper III.D): every derivative of Table 5 and the
// reference quantities of the equations of motion (Eq 75-78) from the converged geometry, for the
// cruise_dynamics discipline; runs once after convergence.
[[nodiscard]] std::unique_ptr<Component> make_derivatives_component(const ConfigNode& section);

[[nodiscard]] nlohmann::json example_section();

// The "stability_derivatives" discipline: its name, description, run position (120) and factory.
[[nodiscard]] DisciplineEntry discipline();

}  // namespace tandem::derivatives
