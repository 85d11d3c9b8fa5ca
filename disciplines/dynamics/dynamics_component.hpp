#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"

namespace tandem::dynamics {

// Open-loop cruise dynamics from given stability and control derivatives (paper III.E): the
// "cruise_dynamics" section holds the derivatives by their Table 5 names (missing ones are 0) and
// the reference quantities muc, mub, KX2, KY2, KZ2, KXZ, CL, V0_m_s, chord_m, span_m.
[[nodiscard]] std::unique_ptr<Component> make_dynamics_component(const ConfigNode& section);

// `tandem eval cruise_dynamics`: A, B, eigenvalues, modes and channel zeros of both motions, and
// time responses when the input asks for them ("responses": {"dt_s", "duration_s"}).
[[nodiscard]] nlohmann::json evaluate_dynamics(const ConfigNode& input);

[[nodiscard]] nlohmann::json example_section();

}  // namespace tandem::dynamics
