#include "disciplines/gear/gear_component.hpp"

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "disciplines/gear/gear_config_checks.hpp"
#include "disciplines/gear/gear_constraints.hpp"
#include "disciplines/gear/gear_placement.hpp"

namespace tandem::gear {

namespace {

// The gear's component describes the wheels or the skids it places; its registry entry both.
constexpr DisciplineDeclaration declaration(const char* description) {
  return {.name = "landing_gear",
          .description = description,
          .variable_prefix = "gear.",
          .run_position = 70};
}

constexpr const char* kWheelsDescription =
    "landing-gear placement: height and track width from turn-over (Eq 83), wing clearance (Eq "
    "84), rotor clearance, tip-back and nose-wheel load (paper VI, Fig 28)";
constexpr const char* kSkidsDescription =
    "landing-gear placement, skids (our extension of paper VI): height and skid track from "
    "turn-over about the skid (Eq 83), wing clearance (Eq 84), rotor clearance, tip-back about the "
    "rear and tip-forward about the front end of the skid contact; not applicable to skids: the "
    "nose and main wheel load fractions (criterion 2), the nose track ratio and the nose/main "
    "gear mass split";
constexpr const char* kRegistryDescription =
    "landing-gear placement: height and track width from turn-over (Eq 83), wing clearance (Eq "
    "84), rotor clearance, tip-back and nose-wheel load (paper VI, Fig 28); \"type\": \"skids\" "
    "for skids (no wheel loads; tip-forward about the skid front end)";

const Bounds kAngleDeg = open(0.0, 90.0);

class LandingGearComponent final : public Component {
 public:
  explicit LandingGearComponent(const ConfigNode& section)
      : LandingGearComponent(section, read_gear_type(section)) {}

 private:
  LandingGearComponent(const ConfigNode& section, GearType type)
      : Component(declaration(type == GearType::skids ? kSkidsDescription : kWheelsDescription)),
        skids_(type == GearType::skids) {
    check_given_relations(section, type);
    // The rotor discs come from the layout (hover_controllability owns it); given lists of
    // stations are for one-discipline evals that reproduce the paper's case.
    given_rotors_ = section.has("front_rotors") || section.has("rear_rotors");
    const std::size_t front_rotors = given_rotors_ ? section.array("front_rotors", 1).size() : 0;
    const std::size_t rear_rotors = given_rotors_ ? section.array("rear_rotors", 1).size() : 0;
    declare_wheels(section);
    declare_criteria();
    declare_bodies(section, front_rotors, rear_rotors);
    declare_mass();
    declare_coupled();
    declare_outputs();
    declare_constraints();
  }

  void declare_wheels(const ConfigNode& section) {
    if (skids_) {
      // The skid contact's ends take the places of the nose and main wheel stations (a
      // quadricycle with one track width, gear_placement.hpp).
      nose_x_ = parameter("skid_front_x_m", "m", "x of the front end of the skids' ground contact",
                          any_value());
      main_x_ = parameter("skid_rear_x_m", "m", "x of the rear end of the skids' ground contact",
                          any_value());
      max_track_ =
          parameter("max_track_width_m", "m",
                    "widest skid track allowed; beyond it no placement exists", positive());
    } else {
      nose_x_ =
          parameter("nose_wheel_x_m", "m", "x of the two nose (steering) wheels", any_value());
      main_x_ = parameter("main_wheel_x_m", "m", "x of the two main wheels", any_value());
      track_ratio_ = parameter("nose_track_ratio", "-",
                               "nose track width / main track width (1: one track width, paper "
                               "VI; 0: a single nose wheel)",
                               non_negative());
      max_track_ = parameter(
          "max_track_width_m", "m",
          "widest track width allowed (nose or main); beyond it no placement exists", positive());
    }
    // The fuselage section owns these; an eval of the gear alone may give them.
    fuselage_width_ = owned_input({.name = "fuselage.width_m",
                                   .unit = "m",
                                   .description = "fuselage width (the gear stands outboard of it)",
                                   .bounds = positive(),
                                   .config_key = "fuselage_width_m"},
                                  section.has("fuselage_width_m"));
    fuselage_length_ =
        owned_input({.name = "fuselage.length_m",
                     .unit = "m",
                     .description = "fuselage length: its end is the tail-strike point",
                     .bounds = positive(),
                     .config_key = "fuselage_length_m"},
                    section.has("fuselage_length_m"));
  }

  void declare_criteria() {
    max_turnover_ = parameter("max_turnover_angle_deg", "deg", "largest turn-over angle (Eq 83)",
                              kAngleDeg, 55.0);
    if (!skids_) {
      min_nose_load_ = parameter("min_nose_load_fraction", "-",
                                 "smallest share of the weight on the steering (nose) wheels",
                                 unit_interval(), 0.08);
      min_main_load_ =
          parameter("min_main_load_fraction", "-",
                    "smallest share of the weight on the main wheels (at the forward CG)",
                    unit_interval(), 0.08);
    }
    wing_angle_ = parameter("min_wing_clearance_angle_deg", "deg",
                            "clearance angle phi_cl of the front wing rotated vertical (Eq 84)",
                            kAngleDeg, 5.0);
    wing_extra_ = parameter("wing_extra_clearance_m", "m",
                            "extra clearance of the rotated wing (z_f decreased by it, Eq 84)",
                            non_negative(), 0.1);
    rotor_angle_ = parameter("min_rotor_clearance_angle_deg", "deg",
                             "roll angle about the tipping line the rotor discs must clear, wings "
                             "horizontal",
                             kAngleDeg, 5.0);
    rotor_ground_ = parameter("rotor_ground_clearance_m", "m",
                              "distance the rotor discs keep from the ground at that roll angle",
                              non_negative(), 0.0);
    tail_z_ =
        parameter("tail_strike_z_m", "m",
                  "height of the fuselage end above the fuselage bottom (the tail-strike point)",
                  any_value());
    min_tip_back_ = parameter("min_tip_back_angle_deg", "deg",
                              skids_ ? "smallest tip-back angle (nose-up pitch about the rear end "
                                       "of the skid contact before the tail strikes) and smallest "
                                       "CG angle from the vertical there"
                                     : "smallest tip-back angle (nose-up pitch about the main "
                                       "wheels before the tail strikes) and smallest CG angle "
                                       "from the vertical there",
                              kAngleDeg, 15.0);
    if (skids_) {
      min_tip_forward_ = parameter("min_tip_forward_angle_deg", "deg",
                                   "smallest angle from the vertical at the front end of the skid "
                                   "contact to the forward, highest CG (our extension)",
                                   kAngleDeg, 15.0);
    }
  }

  void declare_bodies(const ConfigNode& section, std::size_t front_rotors,
                      std::size_t rear_rotors) {
    // Default: the pivot fittings at the fuselage sides, y = fuselage width / 2.
    if (section.has("wing_pivot_y_m")) {
      pivot_y_ =
          parameter("wing_pivot_y_m", "m",
                    "spanwise station y_rot of the front wing's pivot (Eq 84)", non_negative());
    }
    chord_behind_ =
        parameter("wing_chord_behind_pivot_fraction", "-",
                  "share of the root chord behind the pivot: r_rot / root chord, how far "
                  "the vertical wing reaches below its pivot line (Eq 84)",
                  unit_interval());
    rotor_radius_ = parameter({.name = "rotor.radius_m",
                               .unit = "m",
                               .description = "rotor radius",
                               .bounds = positive(),
                               .config_key = "rotor_radius_m"});
    const auto rotors = [&](const std::string& wing, std::size_t count) {
      std::vector<InputId> ids;
      for (std::size_t i = 0; i < count; ++i) {
        ids.push_back(add_input(
            {.name = "gear." + wing + "_rotor_" + std::to_string(i + 1) + "_y_m",
             .unit = "m",
             .description = "spanwise station of a " + wing + " wing rotor (mirrored to port)",
             .bounds = non_negative(),
             .config_key = wing + "_rotors/" + std::to_string(i) + "/y_m",
             .owner = "hover.rotor_y_m"}));
      }
      return ids;
    };
    front_rotor_y_ = rotors("front", front_rotors);
    rear_rotor_y_ = rotors("rear", rear_rotors);
    if (given_rotors_) return;
    const auto layout = [&](const std::string& quantity, const std::string& what) {
      return add_input({.name = "hover.rotor_" + quantity,
                        .unit = "m",
                        .description = what + " of each rotor (the layout, in cruise: wings "
                                              "horizontal)",
                        .size = kSizeOfProducer,
                        .bounds = any_value()});
    };
    layout_x_ = layout("cruise_x_m", "cruise x");
    layout_y_ = layout("y_m", "y");
    layout_z_ = layout("cruise_z_m", "cruise z");
  }

  void declare_mass() {
    mtom_fraction_ = parameter("mtom_fraction", "-", "gear mass as a fraction of MTOM",
                               {.lower = 0.0, .upper = 1.0, .upper_open = true});
    if (skids_) return;
    nose_mass_fraction_ = parameter("nose_mass_fraction", "-",
                                    "share of the gear mass in the nose gears", unit_interval());
  }

  void declare_coupled() {
    x_fwd_ = coupled("cg.x_fwd_m", "m", "forward end of the CG envelope", any_value());
    x_aft_ = coupled("cg.x_aft_m", "m", "aft end of the CG envelope", any_value());
    z_cg_ = coupled("cg.z_m", "m", "highest CG over the loading states, above the fuselage bottom",
                    positive());
    mtom_ = coupled("mass.mtom_kg", "kg", "maximum take-off mass", positive());
    root_chord_ = coupled("wing.front_root_chord_m", "m", "front wing root chord", positive());
    front_z_ = coupled("wing.front_z_m", "m",
                       "z_f: front wing root chord above the fuselage bottom", any_value());
    rear_z_ = coupled("wing.rear_z_m", "m", "rear wing root chord above the fuselage bottom",
                      any_value());
    front_dihedral_ = coupled("wing.front_dihedral_deg", "deg", "front wing dihedral Gamma (Eq 84)",
                              open(-90.0, 90.0));
    rear_dihedral_ =
        coupled("wing.rear_dihedral_deg", "deg", "rear wing dihedral", open(-90.0, 90.0));
    front_x_ = coupled("wing.front_x_ac_m", "m",
                       "x of the front wing (its pivot and rotors; matters for unequal tracks)",
                       any_value());
    rear_x_ = coupled("wing.rear_x_ac_m", "m",
                      "x of the rear wing (its rotors; matters for unequal tracks)", any_value());
  }

  // Skids have no nose track, no wheel loads and no nose/main split of the mass (not
  // applicable), and add the tip-forward angle; the other outputs are the wheels', with the skid
  // and the ends of its contact where the wheels have the tipping line and the main wheels.
  void declare_outputs() {
    const auto wheels_or_skids = [&](std::string wheels, std::string skids) {
      return skids_ ? std::move(skids) : std::move(wheels);
    };
    height_ = prefixed_output(
        "height_m", "m",
        wheels_or_skids("gear height: fuselage bottom above the ground",
                        "gear height: fuselage bottom above the ground (skid height)"),
        true);
    track_ = prefixed_output(
        "track_width_m", "m",
        wheels_or_skids("main-wheel track width", "skid track width (centreline to centreline)"),
        true);
    if (!skids_) {
      nose_track_ = prefixed_output("nose_track_width_m", "m", "nose-wheel track width");
      widest_track_ =
          prefixed_output("widest_track_width_m", "m", "the wider of the two track widths");
    }
    outboard_ = prefixed_output("outboard_m", "m",
                                "how far the " + wheels_or_skids("main gears", "skids") +
                                    " stand outboard of the fuselage side",
                                true);
    if (!skids_) {
      nose_outboard_ = prefixed_output(
          "nose_outboard_m", "m", "how far the nose gears stand outboard of the fuselage side");
    }
    height_driver_ =
        prefixed_output("height_driver", "-",
                        "requirement setting the height: 0 none (fuselage on the ground), 1 wing "
                        "clearance (Eq 84), 2 rotor clearance, 3 tail strike (tip-back angle)",
                        true);
    track_driver_ = prefixed_output(
        "track_driver", "-",
        "requirement setting the track: 1 turn-over (Eq 83), 2 " +
            wheels_or_skids("tip-back (widened so a lower gear keeps the CG ahead)",
                            "tip-back or tip-forward (widened so a lower gear keeps the CG "
                            "inside the skid contact)") +
            ", 3 maximum track (turn-over not met)",
        true);
    feasible_ = prefixed_output(
        "placement_feasible", "-",
        "1 when the placement meets every criterion, 0 when no placement does", true);
    cg_distance_ =
        prefixed_output("cg_distance_m", "m",
                        wheels_or_skids("CG distance inboard of the tipping line (most critical "
                                        "x_cg)",
                                        "CG distance inboard of the skid (half the track)"));
    turnover_distance_ =
        prefixed_output("turnover_required_distance_m", "m",
                        "distance the maximum turn-over angle needs, (z_cg + h) / tan(psi) "
                        "(Eq 83)");
    turnover_angle_ = prefixed_output("turnover_angle_rad", "rad",
                                      wheels_or_skids("turn-over angle (Eq 83, Fig 28)",
                                                      "turn-over angle about the skid (Eq 83)"));
    if (!skids_) {
      nose_load_min_ = prefixed_output("nose_load_fraction_min", "-",
                                       "share of the weight on the nose wheels at the aft CG");
      nose_load_max_ = prefixed_output("nose_load_fraction_max", "-",
                                       "share of the weight on the nose wheels at the forward CG");
      main_load_min_ = prefixed_output("main_load_fraction_min", "-",
                                       "share of the weight on the main wheels at the forward CG");
    }
    const std::string pivot =
        wheels_or_skids("the main wheels", "the rear end of the skid contact");
    wing_height_ =
        prefixed_output("wing_clearance_height_m", "m",
                        "gear height the front wing rotated vertical needs at this track (Eq 84)");
    wing_outboard_ = prefixed_output("wing_point_outboard_m", "m",
                                     "lowest point of the rotated wing outboard of the " +
                                         wheels_or_skids("tipping line", "skid") +
                                         " (<= 0: inboard, only its height counts)");
    rotor_height_ =
        prefixed_output("rotor_clearance_height_m", "m",
                        "gear height the rotor discs need at this track, wings horizontal");
    tail_height_ = prefixed_output("tail_strike_height_m", "m",
                                   "gear height the minimum tip-back angle needs");
    tip_back_ =
        prefixed_output("tip_back_angle_rad", "rad",
                        "tip-back angle: nose-up pitch about " + pivot + " until the tail strikes");
    cg_angle_ = prefixed_output("cg_angle_from_vertical_rad", "rad",
                                "angle from the vertical at " + pivot + " to the aft, highest CG");
    required_cg_angle_ =
        prefixed_output("required_cg_angle_rad", "rad",
                        "the larger of the tip-back angle and the minimum tip-back angle");
    if (skids_) {
      front_cg_angle_ =
          prefixed_output("front_cg_angle_from_vertical_rad", "rad",
                          "angle from the vertical at the front end of the skid contact to the "
                          "forward, highest CG (tip-forward; negative: CG ahead of the contact)");
      required_front_cg_angle_ = prefixed_output("required_front_cg_angle_rad", "rad",
                                                 "min_tip_forward_angle_deg in radians");
    }
    mass_ = prefixed_output(
        "mass_kg", "kg", wheels_or_skids("gear mass", "skid mass") + " (fraction of MTOM)", true);
    if (!skids_) {
      nose_mass_ = prefixed_output("nose_mass_kg", "kg", "mass of the two nose gears");
      main_mass_ = prefixed_output("main_mass_kg", "kg", "mass of the two main gears");
      nose_item_x_ = prefixed_output("nose_x_m", "m", "x of the nose gears");
      main_item_x_ = prefixed_output("main_x_m", "m", "x of the main gears");
    }
    item_x_ = prefixed_output(
        "x_m", "m",
        wheels_or_skids("x of the whole gear's mass centre (mass-weighted)",
                        "x of the skids' mass centre: mid-contact (our assumption)"));
    item_z_ =
        prefixed_output("z_m", "m",
                        "z of the " + wheels_or_skids("gear's", "skids'") +
                            " mass centre: half the gear height below the fuselage bottom (our "
                            "assumption)");
  }

  void declare_constraints() {
    for (ConstraintSpec& spec : gear_constraints(skids_ ? GearType::skids : GearType::wheels)) {
      add_constraint(std::move(spec));
    }
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    // Skids: one track width, the contact's ends as the two stations (gear_placement.hpp).
    const WheelBase wheels{.nose_x_m = in[nose_x_],
                           .main_x_m = in[main_x_],
                           .nose_track_ratio = skids_ ? 1.0 : in[track_ratio_]};
    if (skids_ && !(wheels.nose_x_m < wheels.main_x_m)) {
      fail("the front end of the skid contact (gear.skid_front_x_m = " + metres(wheels.nose_x_m) +
           ") must lie ahead of its rear end (gear.skid_rear_x_m = " + metres(wheels.main_x_m) +
           ")");
    }
    if (!(wheels.nose_x_m < wheels.main_x_m)) {
      fail("the nose wheels (gear.nose_wheel_x_m = " + metres(wheels.nose_x_m) +
           ") must stand ahead of the main wheels (gear.main_wheel_x_m = " +
           metres(wheels.main_x_m) + ")");
    }
    if (!(in[x_fwd_] <= in[x_aft_])) {
      fail("the CG envelope is reversed: cg.x_fwd_m = " + metres(in[x_fwd_]) +
           " lies behind cg.x_aft_m = " + metres(in[x_aft_]));
    }
    const TailPoint tail{.x_m = in[fuselage_length_], .z_m = in[tail_z_]};
    if (skids_ && !(tail.x_m > wheels.main_x_m)) {
      fail("the fuselage (fuselage.length_m = " + metres(tail.x_m) +
           ") must end behind the skids (gear.skid_rear_x_m = " + metres(wheels.main_x_m) + ")");
    }
    if (!(tail.x_m > wheels.main_x_m)) {
      fail("the fuselage (fuselage.length_m = " + metres(tail.x_m) +
           ") must end behind the main wheels (gear.main_wheel_x_m = " + metres(wheels.main_x_m) +
           ")");
    }

    const ClearanceBody wing = rotated_wing_lowest_point(
        {.pivot_x_m = in[front_x_],
         .pivot_y_m = pivot_y_ ? in[*pivot_y_] : 0.5 * in[fuselage_width_],
         .root_z_m = in[front_z_],
         .dihedral_rad = in[front_dihedral_] * kRadPerDeg,
         .chord_behind_pivot_m = in[chord_behind_] * in[root_chord_],
         .extra_clearance_m = in[wing_extra_],
         .clearance_angle_rad = in[wing_angle_] * kRadPerDeg});
    const double disc_radius_m = in[rotor_radius_] + in[rotor_ground_];
    const double rotor_angle_rad = in[rotor_angle_] * kRadPerDeg;
    std::vector<ClearanceBody> rotors;
    rotors.reserve(front_rotor_y_.size() + rear_rotor_y_.size());
    for (const InputId y : front_rotor_y_) {
      rotors.push_back(rotor_disc(in[front_x_], in[y], in[front_z_],
                                  in[front_dihedral_] * kRadPerDeg, disc_radius_m,
                                  rotor_angle_rad));
    }
    for (const InputId y : rear_rotor_y_) {
      rotors.push_back(rotor_disc(in[rear_x_], in[y], in[rear_z_], in[rear_dihedral_] * kRadPerDeg,
                                  disc_radius_m, rotor_angle_rad));
    }
    if (!given_rotors_) {
      // The layout's hubs, mirrored to starboard (the criterion is symmetric); z already on the
      // dihedral line.
      const auto xs = in.vector(layout_x_), ys = in.vector(layout_y_), zs = in.vector(layout_z_);
      for (std::size_t i = 0; i < ys.size(); ++i) {
        rotors.push_back(
            rotor_disc(xs[i], std::abs(ys[i]), zs[i], 0.0, disc_radius_m, rotor_angle_rad));
      }
    }

    const GearRequirements requirements{
        .wheels = wheels,
        .x_cg_fwd_m = in[x_fwd_],
        .x_cg_aft_m = in[x_aft_],
        .z_cg_m = in[z_cg_],
        .max_turnover_angle_rad = in[max_turnover_] * kRadPerDeg,
        .min_nose_load_fraction = skids_ ? 0.0 : in[min_nose_load_],
        .min_main_load_fraction = skids_ ? 0.0 : in[min_main_load_],
        .wing = wing,
        .rotors = rotors,
        .tail = tail,
        .min_tip_back_angle_rad = in[min_tip_back_] * kRadPerDeg,
        .max_track_width_m = in[max_track_],
        .type = skids_ ? GearType::skids : GearType::wheels,
        .min_tip_forward_angle_rad = skids_ ? in[min_tip_forward_] * kRadPerDeg : 0.0};
    const Placement placement = place_gear(requirements);
    const GearAssessment a = assess(requirements, placement);
    write_shared_outputs(in, placement, a, out);
    if (skids_) {
      write_skid_outputs(in, a, out);
    } else {
      write_wheel_outputs(in, a, out);
    }
  }

  // The outputs of every gear type: the placement and the criteria that apply to both.
  void write_shared_outputs(const Inputs& in, const Placement& placement, const GearAssessment& a,
                            Outputs& out) const {
    out[height_] = placement.height_m;
    out[track_] = a.track_width_m;
    out[outboard_] = 0.5 * a.track_width_m - 0.5 * in[fuselage_width_];
    out[height_driver_] = static_cast<double>(placement.height_driver);
    out[track_driver_] = static_cast<double>(placement.track_driver);
    out[feasible_] = a.feasible ? 1.0 : 0.0;
    out[cg_distance_] = a.cg_distance_m;
    out[turnover_distance_] = a.turnover_required_distance_m;
    out[turnover_angle_] = a.turnover_angle_rad;
    out[wing_height_] = a.wing_clearance_height_m;
    out[wing_outboard_] = a.wing_point_distance_outboard_m;
    out[rotor_height_] = a.rotor_clearance_height_m;
    out[tail_height_] = a.tail_strike_height_m;
    out[tip_back_] = a.tip_back_angle_rad;
    out[cg_angle_] = a.cg_angle_from_vertical_rad;
    out[required_cg_angle_] = a.required_cg_angle_rad;
    out[item_z_] = -0.5 * placement.height_m;
  }

  // Wheels: the nose track, the wheel loads, and the mass split between nose and main gears.
  void write_wheel_outputs(const Inputs& in, const GearAssessment& a, Outputs& out) const {
    out[nose_track_] = a.nose_track_width_m;
    out[widest_track_] = a.widest_track_width_m;
    out[nose_outboard_] = 0.5 * a.nose_track_width_m - 0.5 * in[fuselage_width_];
    out[nose_load_min_] = a.nose_load_fraction_min.value();
    out[nose_load_max_] = a.nose_load_fraction_max.value();
    out[main_load_min_] = a.main_load_fraction_min.value();
    const double mass_kg = in[mtom_fraction_] * in[mtom_];
    const double nose_mass_kg = in[nose_mass_fraction_] * mass_kg;
    out[mass_] = mass_kg;
    out[nose_mass_] = nose_mass_kg;
    out[main_mass_] = mass_kg - nose_mass_kg;
    out[nose_item_x_] = in[nose_x_];
    out[main_item_x_] = in[main_x_];
    out[item_x_] = in[nose_x_] + (1.0 - in[nose_mass_fraction_]) * (in[main_x_] - in[nose_x_]);
  }

  // Skids: tip-forward, and the mass.
  void write_skid_outputs(const Inputs& in, const GearAssessment& a, Outputs& out) const {
    out[front_cg_angle_] = a.front_cg_angle_from_vertical_rad.value();
    out[required_front_cg_angle_] = in[min_tip_forward_] * kRadPerDeg;
    // Our assumption: the skids' mass (tubes and cross tubes) is uniform along the contact, so
    // its centre lies mid-contact, half the gear height below the fuselage bottom as for wheels.
    out[mass_] = in[mtom_fraction_] * in[mtom_];
    out[item_x_] = 0.5 * (in[nose_x_] + in[main_x_]);
  }

  bool skids_ = false;
  InputId nose_x_, main_x_, track_ratio_, max_track_, fuselage_width_, fuselage_length_;
  InputId max_turnover_, min_nose_load_, min_main_load_, wing_angle_, wing_extra_, rotor_angle_,
      rotor_ground_, tail_z_, min_tip_back_, min_tip_forward_;
  std::optional<InputId> pivot_y_;
  InputId chord_behind_, rotor_radius_;
  bool given_rotors_ = false;
  std::vector<InputId> front_rotor_y_, rear_rotor_y_;
  InputId layout_x_, layout_y_, layout_z_;
  InputId mtom_fraction_, nose_mass_fraction_;
  InputId x_fwd_, x_aft_, z_cg_, mtom_, root_chord_, front_z_, rear_z_, front_dihedral_,
      rear_dihedral_, front_x_, rear_x_;
  OutputId height_, track_, nose_track_, widest_track_, outboard_, nose_outboard_, height_driver_,
      track_driver_, feasible_, cg_distance_, turnover_distance_, turnover_angle_, nose_load_min_,
      nose_load_max_, main_load_min_, wing_height_, wing_outboard_, rotor_height_, tail_height_,
      tip_back_, cg_angle_, required_cg_angle_, mass_, nose_mass_, main_mass_, nose_item_x_,
      main_item_x_, item_x_, item_z_, front_cg_angle_, required_front_cg_angle_;
};

nlohmann::json example_section() {
  return {{"nose_wheel_x_m", 1.36},
          {"main_wheel_x_m", 4.76},
          {"nose_track_ratio", 1.0},
          {"tail_strike_z_m", 0.0},
          {"max_track_width_m", 3.0},
          {"fuselage_width_m", 1.38},
          {"fuselage_length_m", 7.348879},
          {"wing_pivot_y_m", 0.69},
          {"wing_chord_behind_pivot_fraction", 0.673671},
          {"rotor_radius_m", 0.50293},
          {"front_rotors", {{{"y_m", 1.0}}, {{"y_m", 2.55}}, {{"y_m", 4.1}}}},
          {"rear_rotors", {{{"y_m", 1.0}}, {{"y_m", 2.55}}, {{"y_m", 4.1}}}},
          {"mtom_fraction", 0.04},
          {"nose_mass_fraction", 0.2602941}};
}

}  // namespace

DisciplineEntry discipline() {
  return declared_discipline<LandingGearComponent>(declaration(kRegistryDescription),
                                                   example_section());
}

}  // namespace tandem::gear
