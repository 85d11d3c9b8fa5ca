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
  registry.add(hover::discipline());
  registry.add(mass::mass_discipline());
  registry.add(mass::cg_excursion_discipline());
  registry.add(gear::discipline());
  registry.add(tail::vertical_tail_discipline());
  registry.add(tail::elevon_discipline());
  registry.add(trim::discipline());
  registry.add(tail::aileron_discipline());
  registry.add(derivatives::discipline());
  registry.add(dynamics::discipline());
  registry.add(control::discipline());
  return registry;
}

}  // namespace tandem
