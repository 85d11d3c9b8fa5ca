#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"

namespace tandem::control {

// Cruise flight control (paper III.F): pitch-attitude and heading controllers closed around the
// open-loop A, B built from the derivatives and reference quantities of cruise_dynamics, gains from
// the config or tuned, margins, closed-loop poles and step-response figures as outputs with
// constraints. Built from the "cruise_control" section.
[[nodiscard]] std::unique_ptr<Component> make_control_component(const ConfigNode& section);

// `tandem eval cruise_control`: the same analysis on given open-loop matrices ("open_loop") or on
// the derivative keys of cruise_dynamics, with poles, zeros, margins, Bode and step tables.
[[nodiscard]] nlohmann::json evaluate_control(const ConfigNode& input);

[[nodiscard]] nlohmann::json example_section();

}  // namespace tandem::control
