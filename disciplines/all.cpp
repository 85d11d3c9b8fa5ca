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
  registry.add({.name = "flight_condition",
                .description = "ISA cruise air, Mach, dynamic pressure, V_MC (paper Table 1-2)",
                .make = wing::make_flight_condition_component,
                .example = wing::flight_condition_example()});
  registry.add({.name = "fuselage",
                .description = "fuselage geometry (the one owner of its dimensions) and class-II "
                               "mass (reference section 5.2)",
                .make = fuselage::make_fuselage_component,
                .example = fuselage::example_section()});
  registry.add({.name = "wing_placement",
                .description = "wing placement and sizing: neutral point, static margin, "
                               "pitch-control CG limit (paper III.A-B, Eq 1-10)",
                .make = wing::make_wing_placement_component,
                .example = wing::wing_placement_example()});
  registry.add({.name = "hover_controllability",
                .description = "hover ACAI with rotor failures, thrust-to-weight sizing (paper IV)",
                .make = hover::make_hover_component,
                .evaluate = hover::evaluate_hover,
                .example = hover::example_section()});
  registry.add({.name = "mass",
                .description = "mass build-up: OEM, MTOM, inertia, the items with their hover "
                               "and cruise positions (paper II)",
                .make = mass::make_mass_component,
                .example = mass::example_section()});
  // After the mass build-up, whose item list and positions it reads (paper section VII).
  registry.add({.name = "cg_excursion",
                .description = "CG excursion: loading diagram of each boarding order, CG "
                               "envelope, CG at OEM and MTOM (paper II, Fig 2)",
                .make = mass::make_cg_excursion_component,
                .example = mass::cg_excursion_example()});
  registry.add({.name = "landing_gear",
                .description = "landing-gear placement: height and track width from turn-over, "
                               "clearance and tip-back (paper VI, Eq 83-84)",
                .make = gear::make_landing_gear_component,
                .example = gear::example_section()});
  registry.add({.name = "vertical_tail",
                .description = "vertical tail and rudder sizing: C_n_beta target and engine-out "
                               "yaw trim (paper III.C.1, Eq 11-28)",
                .make = tail::make_vertical_tail_component,
                .example = tail::vertical_tail_example_section()});
  registry.add({.name = "elevon",
                .description = "elevon sizing: pitch-up at stall at the forward CG "
                               "(paper III.C.2, Eq 29-31, 37)",
                .make = tail::make_elevon_component,
                .example = tail::elevon_example_section()});
  // After the elevon, whose lift per radian it reads; the wing placement and the tail read its
  // cruise state in the next pass (starting values in solver.initial_values).
  registry.add({.name = "cruise_trim",
                .description = "cruise trim: lift = weight, C_m = 0 (Eq 1), thrust = drag at MTOM "
                               "and both CG extremes; alpha, elevon, thrust, power",
                .make = trim::make_cruise_trim_component,
                .example = trim::example_section()});
  registry.add({.name = "aileron",
                .description = "aileron sizing inside the elevon: roll rate at V_MC "
                               "(paper III.C.3, Eq 32-38)",
                .make = tail::make_aileron_component,
                .example = tail::aileron_example_section()});
  registry.add({.name = "stability_derivatives",
                .description = "stability and control derivatives of Table 5, lateral criteria "
                               "(paper III.D, Eq 39-65)",
                .make = derivatives::make_derivatives_component,
                .post_convergence = true,
                .example = derivatives::example_section()});
  registry.add({.name = "cruise_dynamics",
                .description = "open-loop cruise eigenmotions, zeros and responses (paper III.E)",
                .make = dynamics::make_dynamics_component,
                .evaluate = dynamics::evaluate_dynamics,
                .post_convergence = true,
                .example = dynamics::example_section()});
  registry.add({.name = "cruise_control",
                .description = "cruise pitch-attitude and heading controllers: tuning, margins, "
                               "closed-loop poles and step responses (paper III.F)",
                .make = control::make_control_component,
                .evaluate = control::evaluate_control,
                .post_convergence = true,
                .example = control::example_section()});
  return registry;
}

}  // namespace tandem
