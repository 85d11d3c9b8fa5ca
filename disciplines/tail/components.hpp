#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/registry.hpp"
#include "core/units.hpp"

namespace tandem::tail {

// Vertical tail and rudder sizing (paper III.C.1, Eq 11-28), from the "vertical_tail" section:
// the tail area is the larger of the stability (C_n_beta target, Eq 21) and the engine-out
// controllability (Eq 28) requirement, each with the arm of the tail it sizes (Eq 14).
[[nodiscard]] std::unique_ptr<Component> make_vertical_tail_component(const ConfigNode& section);

// Elevon sizing (paper III.C.2, Eq 29-31, 37, 1), from the "elevon" section: the smallest chord
// ratio, up to the wing-box limit, that lets the aircraft pitch up at stall at the forward CG;
// produces the lift changes the wing placement's controllability limit (Eq 4) uses.
[[nodiscard]] std::unique_ptr<Component> make_elevon_component(const ConfigNode& section);

// Aileron sizing (paper III.C.3, Eq 32-38), from the "aileron" section: the inner edge and area
// ratio of an aileron inside the elevon that rolls 60 deg in 1.3 s at V_MC.
[[nodiscard]] std::unique_ptr<Component> make_aileron_component(const ConfigNode& section);

// Small valid sections for `tandem list`.
[[nodiscard]] nlohmann::json vertical_tail_example_section();
[[nodiscard]] nlohmann::json elevon_example_section();
[[nodiscard]] nlohmann::json aileron_example_section();

// The "vertical_tail" discipline: its name, description, run position (80) and factory.
[[nodiscard]] DisciplineEntry vertical_tail_discipline();

// The "elevon" discipline: its name, description, run position (90) and factory.
[[nodiscard]] DisciplineEntry elevon_discipline();

// The "aileron" discipline: its name, description, run position (110) and factory.
[[nodiscard]] DisciplineEntry aileron_discipline();

}  // namespace tandem::tail
