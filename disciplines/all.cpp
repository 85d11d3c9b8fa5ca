#include "disciplines/all.hpp"

#include "disciplines/control/control_component.hpp"
#include "disciplines/derivatives/derivatives_component.hpp"
#include "disciplines/dynamics/dynamics_component.hpp"
#include "disciplines/fuselage/fuselage_component.hpp"
#include "disciplines/gear/gear_component.hpp"
#include "disciplines/hover/hover_component.hpp"
#include "disciplines/mass/cg_excursion_component.hpp"
#include "disciplines/mass/mass_component.hpp"
#include "disciplines/tail/components.hpp"
#include "disciplines/trim/trim_component.hpp"
#include "disciplines/wing/flight_condition_component.hpp"
#include "disciplines/wing/wing_placement_component.hpp"

namespace tandem {

Registry make_registry() {
  Registry registry;
  registry.add(wing::flight_condition_discipline());
  registry.add(fuselage::discipline());
  registry.add(wing::wing_placement_discipline());
  registry.add({.name = "hover_controllability",
                .description = "hover ACAI with rotor failures, thrust-to-weight sizing (paper IV)",
                .run_position = 40,
                .make = hover::make_hover_component,
                .evaluate = hover::evaluate_hover,
                .example = hover::example_section()});
  registry.add(mass::mass_discipline());
  registry.add(mass::cg_excursion_discipline());
  registry.add(gear::discipline());
  registry.add(tail::vertical_tail_discipline());
  registry.add(tail::elevon_discipline());
  registry.add(trim::discipline());
  registry.add(tail::aileron_discipline());
  registry.add(derivatives::discipline());
  registry.add({.name = "cruise_dynamics",
                .description = "open-loop cruise eigenmotions, zeros and responses (paper III.E)",
                .run_position = 130,
                .make = dynamics::make_dynamics_component,
                .evaluate = dynamics::evaluate_dynamics,
                .post_convergence = true,
                .example = dynamics::example_section()});
  registry.add({.name = "cruise_control",
                .description = "cruise pitch-attitude and heading controllers: tuning, margins, "
                               "closed-loop poles and step responses (paper III.F)",
                .run_position = 140,
                .make = control::make_control_component,
                .evaluate = control::evaluate_control,
                .post_convergence = true,
                .example = control::example_section()});
  return registry;
}

}  // namespace tandem
