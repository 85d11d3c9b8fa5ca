#include "disciplines/all.hpp"

#include "disciplines/mass/mass_component.hpp"

namespace tandem {

Registry make_registry() {
  Registry registry;
  registry.add({.name = "mass",
                .description = "mass, CG and loading diagram (paper II, Fig 2)",
                .make = mass::make_mass_component,
                .example = mass::example_section()});
  return registry;
}

}  // namespace tandem
