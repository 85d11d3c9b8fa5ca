#include "disciplines/gear/gear_constraints.hpp"

#include <string>

namespace tandem::gear {

std::vector<ConstraintSpec> gear_constraints(GearType type) {
  const bool skids = type == GearType::skids;
  std::vector<ConstraintSpec> specs;
  // sized: the gear height is the largest of the clearance heights, and the track the
  // turn-over one, so the requirement that sets each holds with margin 0 by construction.
  const auto at_least = [&specs](std::string name, std::string variable, std::string lower,
                                 std::string description, bool sized = false) {
    specs.push_back({.name = std::move(name),
                     .variable = std::move(variable),
                     .description = std::move(description),
                     .lower = limit(std::move(lower)),
                     .sized = sized});
  };
  at_least("gear.turnover", "gear.cg_distance_m", "gear.turnover_required_distance_m",
           skids ? "criterion 1, Eq 83 about the skid: turn-over angle at most "
                   "max_turnover_angle_deg (highest CG, half the skid track)"
                 : "criterion 1, Eq 83: turn-over angle at most max_turnover_angle_deg (highest "
                   "CG, most critical x_cg)",
           true);
  if (!skids) {
    at_least("gear.nose_load", "gear.nose_load_fraction_min", "gear.min_nose_load_fraction",
             "criterion 2: weight share on the steering wheels over the whole CG envelope");
    at_least("gear.main_load", "gear.main_load_fraction_min", "gear.min_main_load_fraction",
             "criterion 2: weight share on the main wheels at the forward CG");
  }
  at_least("gear.wing_clearance", "gear.height_m", "gear.wing_clearance_height_m",
           "criterion 3, Eq 84: front wing rotated vertical clears the ground by the extra "
           "clearance, rolled by the clearance angle",
           true);
  at_least("gear.rotor_clearance", "gear.height_m", "gear.rotor_clearance_height_m",
           "criterion 4: rotor discs clear the ground with the wings horizontal, rolled by the "
           "rotor clearance angle",
           true);
  at_least("gear.tail_strike", "gear.height_m", "gear.tail_strike_height_m",
           "criterion 5: tip-back angle at least min_tip_back_angle_deg", true);
  at_least("gear.tip_back", "gear.cg_angle_from_vertical_rad", "gear.required_cg_angle_rad",
           skids ? "criterion 5: aft CG ahead of the rear end of the skid contact by at least "
                   "the tip-back angle"
                 : "criterion 5: aft CG ahead of the main wheels by at least the tip-back angle");
  if (skids) {
    at_least("gear.tip_forward", "gear.front_cg_angle_from_vertical_rad",
             "gear.required_front_cg_angle_rad",
             "skids (our extension): forward CG behind the front end of the skid contact by at "
             "least min_tip_forward_angle_deg");
  }
  specs.push_back({.name = "gear.max_track_width",
                   .variable = skids ? "gear.track_width_m" : "gear.widest_track_width_m",
                   .description = "track width within max_track_width_m",
                   .upper = limit("gear.max_track_width_m")});
  specs.push_back({.name = "gear.placement_feasible",
                   .variable = "gear.placement_feasible",
                   .description = "a gear height and track width meet every criterion; when 0, "
                                  "none does: the violated gear constraints say which",
                   .lower = limit(1.0)});
  return specs;
}

}  // namespace tandem::gear
