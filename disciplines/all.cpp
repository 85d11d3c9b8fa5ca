#include "disciplines/all.hpp"

#include "disciplines/dynamics/dynamics_component.hpp"
#include "disciplines/mass/mass_component.hpp"

namespace tandem {

Registry make_registry() {
  Registry registry;
  registry.add({.name = "mass",
                .description = "mass, CG and loading diagram (paper II, Fig 2)",
                .make = mass::make_mass_component,
                .example = mass::example_section()});
  registry.add({.name = "cruise_dynamics",
                .description = "open-loop cruise eigenmotions, zeros and responses (paper III.E)",
                .make = dynamics::make_dynamics_component,
                .evaluate = dynamics::evaluate_dynamics,
                .example = dynamics::example_section()});
  return registry;
}

}  // namespace tandem
