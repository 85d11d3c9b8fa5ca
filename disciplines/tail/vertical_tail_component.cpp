#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "disciplines/aero/planform.hpp"
#include "disciplines/tail/components.hpp"
#include "disciplines/tail/effectiveness.hpp"
#include "disciplines/tail/vertical_tail.hpp"
#include "disciplines/weights/tail_mass.hpp"

namespace tandem::tail {

namespace {

constexpr DisciplineDeclaration kDiscipline{
    .name = "vertical_tail",
    .description =
        "vertical tail and rudder sizing: C_n_beta target (Eq 17-21) and engine-out yaw trim (Eq "
        "22-28), with the arm of the sized tail (Eq 11-16) (paper III.C.1); one centreline fin, or "
        "a "
        "pair of canted tip fins on the rear wing without a rudder (then no engine-out case)",
    .variable_prefix = "tail.",
    .run_position = 80};

class VerticalTailComponent final : public Component {
 public:
  explicit VerticalTailComponent(const ConfigNode& section) : Component(kDiscipline) {
    tip_fins_ = section.choice("arrangement", {"centreline_fin", "tip_fins"}) == "tip_fins";
    if (!section.has("rudder")) {
      throw InputError(section.pointer_of("rudder"),
                       "missing required key \"rudder\" (whether the fin has a rudder: true "
                       "sizes it for the engine-out case, Eq 22-28; false leaves that case out)");
    }
    rudder_ = section.boolean("rudder", true);
    if (tip_fins_ && rudder_) {
      throw InputError(section.pointer_of("rudder"),
                       "a rudder on tip fins is not modelled (Eq 25-28 size the rudder of a "
                       "centreline fin); give \"rudder\": false, which leaves the engine-out "
                       "case (Eq 22-28) unassessed");
    }
    class_one_arm_ = section.choice("arm", {"solved", "class_one"}, "solved") == "class_one";
    arm_chord_ = section.choice("arm_chord", {"mac", "mean_chord"}, "mac") == "mac"
                     ? ArmChord::mac
                     : ArmChord::mean_chord;
    // The engine-out case reads the rotor layout (hover_controllability owns it); a given list of
    // arms is for one-discipline evals that reproduce a published case (Fig 9).
    given_engines_ = rudder_ && section.has("failed_engine_y_m");
    given_fuselage_height_ = section.has("fuselage_height_m");
    given_thrust_ = section.has("failed_engine_thrust_n");
    if (given_engines_) {
      engine_wings_ = static_cast<double>(section.integer("failed_engine_wings", 1, 2, 2));
      engine_count_ = section.array("failed_engine_y_m", 1).size();
    }
    areal_mass_ =
        section.choice("mass_law", {"roskam_cessna", "areal"}, "roskam_cessna") == "areal";
    declare_shape(section);
    declare_requirements();
    declare_coupled();
    declare_outputs();
  }

 private:
  void declare_shape(const ConfigNode& section) {
    volume_coefficient_ =
        parameter("volume_coefficient", "-", "class-I vertical tail volume coefficient (Eq 11)",
                  positive(), 0.04);
    aspect_ratio_ =
        parameter("aspect_ratio", "-", "AR_v = b_v^2 / S_v of the tail (a half wing)", positive());
    taper_ = parameter("taper", "-", "tail taper ratio c_t / c_r",
                       {.lower = 0.0, .upper = 1.0, .lower_open = true});
    sweep_te_ =
        parameter("sweep_trailing_edge_deg", "deg", "tail trailing-edge sweep", open(-90.0, 90.0));
    if (section.has("sweep_conversion_taper")) {
      sweep_conversion_taper_ =
          parameter("sweep_conversion_taper", "-",
                    "taper used to convert the trailing-edge sweep instead of the tail's own (the "
                    "design code's 0.45, reference section 4 item 7)",
                    {.lower = 0.0, .upper = 1.0, .lower_open = true}, std::nullopt);
    }
    airfoil_slope_ =
        parameter("airfoil_lift_slope_per_rad", "1/rad",
                  "tail aerofoil lift slope in Eq 10 (2 pi, reference section 4 item 4)",
                  positive(), 2.0 * std::numbers::pi);
    efficiency_ = parameter("lift_slope_efficiency", "-", "aerofoil efficiency eta of Eq 10",
                            {.lower = 0.0, .upper = 1.0, .lower_open = true}, 0.95);
    if (tip_fins_) {
      cant_ = parameter("cant_deg", "deg",
                        "cant of each tip fin from the vertical, its top outboard: the side-force "
                        "slope is CL_alpha_v cos^2(cant)",
                        {.lower = 0.0, .upper = 90.0, .upper_open = true}, std::nullopt);
    }
    if (areal_mass_) {
      mass_per_area_ =
          parameter("mass_per_area_kg_m2", "kg/m2",
                    "tail mass per m2 of tail area (mass_law areal)", non_negative(), std::nullopt);
    } else {
      root_thickness_ =
          parameter("root_thickness_to_chord", "-",
                    "thickness-to-chord ratio at the tail root (Roskam mass law)", open(0.0, 1.0));
      mtom_ = add_input({.name = "mass.mtom_kg",
                         .unit = "kg",
                         .description = "take-off mass of the current iterate (Roskam mass law)",
                         .bounds = positive()});
    }
  }

  void declare_requirements() {
    sidewash_ = parameter("sidewash_gradient", "-", "sidewash gradient d(sigma)/d(beta) of Eq 20",
                          {.upper = 1.0, .upper_open = true}, 0.0);
    velocity_ratio_ =
        parameter("velocity_ratio", "-", "V_v / V at the tail (Eq 20)", positive(), 1.0);
    target_ = parameter("cn_beta_target_per_rad", "1/rad", "required C_n_beta (Eq 21)", positive(),
                        0.0571);
    if (rudder_) declare_engine_out();
  }

  void declare_engine_out() {
    rudder_span_ratio_ = parameter("rudder_span_ratio", "-", "b_r / b_v (Table 2)",
                                   {.lower = 0.0, .upper = 1.0, .lower_open = true});
    rudder_chord_ratio_ =
        parameter("rudder_chord_ratio", "-", "c_r / c_v (Table 2)", open_unit_interval());
    rudder_deflection_ = parameter("max_rudder_deflection_deg", "deg",
                                   "maximum rudder deflection (Table 2)", open(0.0, 90.0));
    if (given_engines_) {
      engine_y_ = add_input({.name = "tail.failed_engine_y_m",
                             .unit = "m",
                             .description = "lateral arms y_i of the engines of one side (Eq 23), "
                                            "one wing",
                             .size = engine_count_,
                             .bounds = positive(),
                             .config_key = "failed_engine_y_m",
                             .owner = "hover.rotor_y_m"});
    } else {
      engine_y_ = add_input({.name = "hover.rotor_y_m",
                             .unit = "m",
                             .description = "y of each rotor; those of the starboard side fail "
                                            "(Eq 23)",
                             .size = kSizeOfProducer,
                             .bounds = any_value()});
    }
    // Eq 23's T / n_E: the cruise trim's thrust per engine; an eval of the tail alone gives it.
    engine_thrust_ = owned_input(
        {.name = given_thrust_ ? "tail.failed_engine_thrust_n" : "trim.thrust_per_engine_n",
         .unit = "N",
         .description = "cruise thrust T / n_E of each engine (Eq 23)",
         .bounds = positive(),
         .config_key = "failed_engine_thrust_n",
         .owner = "trim.thrust_per_engine_n"},
        given_thrust_);
    drag_factor_ = parameter("engine_drag_moment_factor", "-",
                             "N_D / N_E of the failed engines (Eq 24)", non_negative(), 0.25);
  }

  void declare_coupled() {
    const auto coupled = [&](std::string name, std::string unit, std::string description,
                             Bounds bounds) {
      return add_input({.name = std::move(name),
                        .unit = std::move(unit),
                        .description = std::move(description),
                        .bounds = bounds});
    };
    front_area_ = coupled("wing.front_area_m2", "m2", "front wing area", positive());
    rear_area_ = coupled("wing.rear_area_m2", "m2", "rear wing area", positive());
    front_span_ = coupled("wing.front_span_m", "m", "front wing span", positive());
    rear_span_ = coupled("wing.rear_span_m", "m", "rear wing span", positive());
    front_cl_ = coupled("wing.front_cruise_cl", "-", "front wing cruise lift coefficient (Eq 17)",
                        any_value());
    rear_cl_ = coupled("wing.rear_cruise_cl", "-", "rear wing cruise lift coefficient (Eq 17)",
                       any_value());
    fuselage_length_ = coupled("fuselage.length_m", "m", "fuselage length", positive());
    fuselage_width_ =
        coupled("fuselage.width_m", "m", "fuselage maximum width (Eq 19)", positive());
    if (tip_fins_) {
      rear_x_ac_ = coupled("wing.rear_x_ac_m", "m",
                           "x of the rear wing's aerodynamic centre: "
                           "the tip fins stand on its tips",
                           any_value());
      rear_aspect_ratio_ =
          coupled("wing.rear_aspect_ratio", "-", "rear wing aspect ratio", positive());
      rear_taper_ = coupled("wing.rear_taper", "-", "rear wing taper ratio",
                            {.lower = 0.0, .upper = 1.0, .lower_open = true});
      rear_sweep_ = coupled("wing.rear_sweep_quarter_chord_deg", "deg",
                            "rear wing quarter-chord sweep", open(-90.0, 90.0));
      rear_z_ = coupled("wing.rear_z_m", "m", "height of the rear wing's root", any_value());
      rear_dihedral_ = coupled("wing.rear_dihedral_rad", "rad",
                               "rear wing dihedral: the rise of its tips", any_value());
    } else {
      // The fuselage section owns it; an eval of the tail alone may give it.
      fuselage_height_ = owned_input({.name = "fuselage.height_m",
                                      .unit = "m",
                                      .description = "fuselage height: the tail root sits on top",
                                      .bounds = positive(),
                                      .config_key = "fuselage_height_m"},
                                     given_fuselage_height_);
    }
    mach_ = coupled("flight.mach", "-", "cruise Mach number (Eq 10)",
                    {.lower = 0.0, .upper = 1.0, .upper_open = true});
    if (rudder_) {
      density_ = coupled("flight.density_kg_m3", "kg/m3", "air density (Eq 28)", positive());
      vmc_ = coupled("flight.min_control_speed_m_s", "m/s",
                     "minimum control speed V_MC (1.2 V_stall, Table 2)", positive());
    }
    x_cg_ = coupled("cg.x_aft_m", "m", "aft CG: the shortest tail arm", any_value());
  }

  void declare_outputs() {
    const std::string each = tip_fins_ ? " of each tip fin" : "";
    area_ = prefixed_output("vertical_area_m2", "m2",
                            tip_fins_ ? "area S_v of both tip fins together (Eq 21)"
                                      : "vertical tail area S_v: the larger requirement",
                            true);
    stability_area_ =
        prefixed_output("stability_area_m2", "m2",
                        "area the C_n_beta target needs, with the arm of that tail (Eq 21)");
    if (rudder_) {
      control_area_ =
          prefixed_output("control_area_m2", "m2",
                          "area the engine-out yaw trim at V_MC needs, with its arm (Eq 28)");
      sizing_ = prefixed_output(
          "sizing_requirement", "-",
          "requirement that sizes the tail: 0 stability (Eq 21), 1 engine-out (Eq 28)", true);
    }
    class_one_area_ =
        prefixed_output("class_one_area_m2", "m2",
                        tip_fins_ ? "class-I estimate with the fins' root at the rear wing tip "
                                    "(Eq 11)"
                                  : "class-I estimate with x_v = l_fus (Eq 11)");
    span_ =
        prefixed_output("span_m", "m", "tail span (height) b_v" + each + ", along the fin", true);
    projected_span_ = prefixed_output("projected_span_m", "m",
                                      "height b_v cos(cant)" + each + " above its root (Eq 59)");
    root_chord_ = prefixed_output("root_chord_m", "m", "tail root chord" + each + " (Eq 13)", true);
    tip_chord_ = prefixed_output("tip_chord_m", "m", "tail tip chord" + each, true);
    mac_ = prefixed_output("mac_m", "m", "tail mean aerodynamic chord" + each + " (Eq 12)");
    z_mac_ =
        prefixed_output("z_mac_m", "m",
                        tip_fins_ ? "z of the tip fins' MAC: rear wing tip + y_MAC cos(cant)"
                                  : "z of the tail's MAC: fuselage height + b_v/3 (1+2l)/(1+l) "
                                    "(erratum 12)");
    sweep_le_ = prefixed_output("sweep_leading_edge_rad", "rad", "tail leading-edge sweep");
    arm_ =
        prefixed_output("arm_m", "m", "tail arm l_v the sizing used (Eq 14 with erratum 11)", true);
    x_ac_ = prefixed_output("x_ac_m", "m", "x of the sized tail's aerodynamic centre (Eq 14)");
    lift_slope_ =
        prefixed_output("lift_slope_per_rad", "1/rad", "tail lift slope CL_alpha_v (Eq 10)");
    cant_out_ =
        prefixed_output("fin_cant_rad", "rad",
                        "cant of the fins from the vertical (0: a centreline fin), which the "
                        "derivatives read");
    side_force_slope_ = prefixed_output("side_force_slope_per_rad", "1/rad",
                                        "side-force slope CL_alpha_v cos^2(cant) (Eq 20, 57)");
    if (rudder_) {
      rudder_span_ = prefixed_output("rudder_span_m", "m", "rudder span b_r");
      rudder_chord_ = prefixed_output("rudder_chord_m", "m", "rudder mean chord (c_r/c_v) MAC_v");
      rudder_tau_ =
          prefixed_output("rudder_effectiveness", "-", "rudder effectiveness tau_r (Eq 27)");
      cn_delta_r_ =
          prefixed_output("cn_delta_r_per_rad", "1/rad", "C_n_delta_r of the sized tail (Eq 26)");
    } else {
      rudder_tau_ = prefixed_output("rudder_effectiveness", "-",
                                    "no rudder: tau_r = 0 (Table 4 rudder rows 0)");
      no_rudder_span_ratio_ = prefixed_output("rudder_span_ratio", "-", "no rudder: b_r / b_v = 0");
    }
    dynamic_pressure_ratio_ =
        prefixed_output("dynamic_pressure_ratio", "-",
                        "(V_v/V)^2 at the tail, which the derivatives read (Eq 20, 57-61)");
    mass_ = prefixed_output("mass_kg", "kg",
                            "vertical tail mass (Roskam's law per fin, or area times areal mass)");
    cn_beta_ = prefixed_output("cn_beta_per_rad", "1/rad",
                               "C_n_beta with the sized tail (Eq 17-20)", true);
    cn_wings_ = prefixed_output("cn_beta_wings_per_rad", "1/rad", "C_n_beta of both wings (Eq 17)");
    cn_fuselage_ =
        prefixed_output("cn_beta_fuselage_per_rad", "1/rad", "C_n_beta of the fuselage (Eq 18)");
    cn_tail_ =
        prefixed_output("cn_beta_tail_per_rad", "1/rad", "C_n_beta of the sized tail (Eq 20)");
    add_constraint({.name = "tail.cn_beta_target",
                    .variable = "tail.cn_beta_per_rad",
                    .description = "directional stability reaches the C_n_beta target (Eq 21)",
                    .lower = limit("tail.cn_beta_target_per_rad"),
                    .sized = true});
    if (!rudder_) return;
    oei_moment_ =
        prefixed_output("oei_yaw_moment_n_m", "N m",
                        "yaw moment N_a = N_E + N_D with one side's engines out (Eq 22-24)");
    rudder_moment_ =
        prefixed_output("rudder_yaw_moment_n_m", "N m",
                        "yaw moment the rudder holds at full deflection and V_MC (Eq 25-28)");
    add_constraint({.name = "tail.oei_yaw_trim",
                    .variable = "tail.rudder_yaw_moment_n_m",
                    .description = "the rudder trims the yaw of one side's engines out at V_MC "
                                   "(Eq 28)",
                    .lower = limit("tail.oei_yaw_moment_n_m"),
                    .sized = true});
  }

  [[nodiscard]] WingTip rear_tip(const Inputs& in) const {
    const aero::Planform rear = aero::trapezoidal_planform(
        in[rear_area_], in[rear_aspect_ratio_], in[rear_taper_], in[rear_sweep_] * kRadPerDeg);
    return wing_tip(rear, in[rear_x_ac_], in[rear_z_], in[rear_dihedral_]);
  }

  // The engine-out case at V_MC, Eq 22-28: the tail volume the rudder needs, and the moments.
  struct EngineOut {
    RudderDesign rudder;
    double tau_r = 0;
    double moment_n_m = 0;  // N_a
    double moment_per_volume = 0;
    double volume_m3 = 0;
  };
  [[nodiscard]] EngineOut engine_out(const Inputs& in, double lift_slope) const {
    EngineOut e{.rudder = {.span_ratio = in[rudder_span_ratio_],
                           .chord_ratio = in[rudder_chord_ratio_],
                           .max_deflection_rad = in[rudder_deflection_] * kRadPerDeg}};
    const double vmc_m_s = in[vmc_];
    e.tau_r = rudder_effectiveness(e.rudder.chord_ratio);
    const double engine_moment_n_m =
        given_engines_
            ? engine_out_yaw_moment_n_m(in.vector(engine_y_), in[engine_thrust_], engine_wings_)
            : one_side_out_yaw_moment_n_m(in.vector(engine_y_), in[engine_thrust_]);
    e.moment_n_m = asymmetric_yaw_moment_n_m(engine_moment_n_m, in[drag_factor_]);
    e.moment_per_volume = rudder_yaw_moment_per_volume(0.5 * in[density_] * vmc_m_s * vmc_m_s,
                                                       lift_slope, e.tau_r, e.rudder);
    e.volume_m3 = e.moment_n_m / e.moment_per_volume;
    return e;
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    const double fuselage_length_m = in[fuselage_length_];
    const double x_cg_m = in[x_cg_];
    // Where the fins' root chord sits: on the fuselage end, or on the rear wing's tips.
    const std::optional<WingTip> tip = tip_fins_ ? std::optional(rear_tip(in)) : std::nullopt;
    const FinRoot root = tip ? FinRoot{.edge = RootEdge::leading, .x_m = tip->leading_edge_x_m}
                             : FinRoot{.edge = RootEdge::trailing, .x_m = fuselage_length_m};
    if (!(x_cg_m < root.x_m)) {
      fail(tip_fins_ ? "the aft CG (cg.x_aft_m) lies behind the rear wing tip's leading edge, so "
                       "the tip fins have no arm"
                     : "the aft CG (cg.x_aft_m) lies behind the fuselage end, so the tail has no "
                       "arm");
    }
    const LateralReference reference{.area_m2 = in[front_area_] + in[rear_area_],
                                     .span_m = std::max(in[front_span_], in[rear_span_])};
    const VerticalTailShape shape{.aspect_ratio = in[aspect_ratio_],
                                  .taper = in[taper_],
                                  .sweep_trailing_edge_rad = in[sweep_te_] * kRadPerDeg,
                                  .sweep_conversion_taper = sweep_conversion_taper_
                                                                ? in[*sweep_conversion_taper_]
                                                                : in[taper_]};
    const double lift_slope =
        vertical_tail_lift_slope_per_rad(shape, in[airfoil_slope_], in[mach_], in[efficiency_]);
    const double cant_rad = tip_fins_ ? in[cant_] * kRadPerDeg : 0.0;
    const double side_force_slope = canted_side_force_slope_per_rad(lift_slope, cant_rad);
    // Both tip fins together: the requirement's volume S_v l_v is shared by two fins of S_v / 2.
    const double fins = tip_fins_ ? 2.0 : 1.0;

    // Stability, Eq 17-21.
    const double cn_wings =
        wing_yaw_stiffness_per_rad(in[front_cl_], in[front_area_], in[front_span_], reference) +
        wing_yaw_stiffness_per_rad(in[rear_cl_], in[rear_area_], in[rear_span_], reference);
    const double cn_fuselage = fuselage_yaw_stiffness_per_rad(
        fuselage_effective_volume_m3(fuselage_length_m, in[fuselage_width_]), reference);
    const double cn_per_volume = tail_yaw_stiffness_per_volume(
        side_force_slope,
        {.sidewash_gradient = in[sidewash_], .velocity_ratio = in[velocity_ratio_]}, reference);
    const double stability_volume =
        stability_tail_volume_m3(in[target_], cn_wings + cn_fuselage, cn_per_volume);
    const std::optional<EngineOut> oei =
        rudder_ ? std::optional(engine_out(in, lift_slope)) : std::nullopt;

    // Eq 11 with the root at the fuselage end (x_v = l_fus) or the rear wing tip, then the arm
    // of either that class-I tail (Eq 14, the paper's one refinement) or of the tail each
    // requirement sizes (solved). Each fin is sized for its share of the volume.
    const double class_one_area =
        class_one_area_m2(in[volume_coefficient_], reference, root.x_m - x_cg_m);
    const auto size_fin = [&](double volume_m3, double arm_m) {
      return class_one_arm_
                 ? area_at_fixed_arm(volume_m3 / fins, arm_m)
                 : area_with_own_arm(
                       volume_m3 / fins,
                       {.shape = shape, .root = root, .x_cg_m = x_cg_m, .arm_chord = arm_chord_});
    };
    double class_one_arm_m = 0.0;
    if (class_one_arm_) {
      class_one_arm_m =
          vertical_tail_geometry(class_one_area / fins, shape, root, arm_chord_).x_ac_m - x_cg_m;
      if (!(class_one_arm_m > 0.0)) {
        fail("the class-I tail's aerodynamic centre lies ahead of the aft CG");
      }
    }
    const SizedTail stability = size_fin(stability_volume, class_one_arm_m);
    const std::optional<SizedTail> control =
        oei ? std::optional(size_fin(oei->volume_m3, class_one_arm_m)) : std::nullopt;
    const bool control_sizes = control && control->area_m2 >= stability.area_m2;
    const SizedTail& sized = control_sizes ? *control : stability;
    const double area_m2 = fins * sized.area_m2;
    const double volume_m3 = fins * sized.volume_m3;
    const VerticalTailGeometry tail =
        vertical_tail_geometry(sized.area_m2, shape, root, arm_chord_);

    out[area_] = area_m2;
    out[stability_area_] = fins * stability.area_m2;
    out[class_one_area_] = class_one_area;
    out[span_] = tail.span_m;
    out[projected_span_] = tail.span_m * std::cos(cant_rad);
    out[root_chord_] = tail.root_chord_m;
    out[tip_chord_] = tail.tip_chord_m;
    out[mac_] = tail.mac_m;
    out[z_mac_] =
        tip ? tip->z_m + tail.y_mac_m * std::cos(cant_rad) : in[fuselage_height_] + tail.y_mac_m;
    out[sweep_le_] = tail.sweep_leading_edge_rad;
    out[arm_] = sized.arm_m;
    out[x_ac_] = tail.x_ac_m;
    out[lift_slope_] = lift_slope;
    out[cant_out_] = cant_rad;
    out[side_force_slope_] = side_force_slope;
    out[mass_] =
        areal_mass_ ? in[mass_per_area_] * area_m2
                    : fins * weights::roskam_cessna_vertical_tail_mass_kg(
                                 {.take_off_mass_kg = in[mtom_],
                                  .area_m2 = sized.area_m2,
                                  .aspect_ratio = shape.aspect_ratio,
                                  .root_thickness_m = in[root_thickness_] * tail.root_chord_m,
                                  .sweep_quarter_chord_rad = vertical_tail_sweep_rad(shape, 0.25)});
    out[dynamic_pressure_ratio_] = in[velocity_ratio_] * in[velocity_ratio_];
    out[cn_wings_] = cn_wings;
    out[cn_fuselage_] = cn_fuselage;
    out[cn_tail_] = cn_per_volume * volume_m3;
    // The totals, written as the requirement plus the tail's surplus volume over it: the same
    // sums (Eq 17-20 and Eq 25-26), but exactly at the requirement, not a rounding error below
    // it, for the requirement that sizes the tail (whose volume meets it by construction).
    out[cn_beta_] = in[target_] + (volume_m3 - stability_volume) * cn_per_volume;
    if (!oei) {
      out[rudder_tau_] = 0.0;
      out[no_rudder_span_ratio_] = 0.0;
      return;
    }
    out[control_area_] = fins * control->area_m2;
    out[sizing_] = control_sizes ? 1.0 : 0.0;
    out[rudder_span_] = oei->rudder.span_ratio * tail.span_m;
    out[rudder_chord_] = oei->rudder.chord_ratio * tail.mac_m;
    out[rudder_tau_] = oei->tau_r;
    out[cn_delta_r_] = rudder_control_derivative_per_rad(lift_slope, volume_m3, oei->tau_r,
                                                         oei->rudder.span_ratio, reference);
    out[oei_moment_] = oei->moment_n_m;
    out[rudder_moment_] = oei->moment_n_m + (volume_m3 - oei->volume_m3) * oei->moment_per_volume;
  }

  bool tip_fins_ = false;
  bool rudder_ = true;
  bool class_one_arm_ = false;
  bool given_engines_ = false;
  bool given_fuselage_height_ = false;
  bool given_thrust_ = false;
  bool areal_mass_ = false;
  ArmChord arm_chord_ = ArmChord::mac;
  double engine_wings_ = 2.0;
  std::size_t engine_count_ = 0;
  InputId volume_coefficient_, aspect_ratio_, taper_, sweep_te_, airfoil_slope_, efficiency_;
  std::optional<InputId> sweep_conversion_taper_;
  InputId mass_per_area_, root_thickness_, mtom_, sidewash_, velocity_ratio_, target_,
      rudder_span_ratio_;
  InputId rudder_chord_ratio_, rudder_deflection_, engine_y_, engine_thrust_;
  InputId drag_factor_, front_area_, rear_area_, front_span_, rear_span_, front_cl_, rear_cl_;
  InputId fuselage_length_, fuselage_width_, fuselage_height_, mach_, density_, vmc_, x_cg_;
  InputId cant_, rear_x_ac_, rear_aspect_ratio_, rear_taper_, rear_sweep_, rear_z_, rear_dihedral_;
  OutputId area_, stability_area_, control_area_, sizing_, class_one_area_, span_, root_chord_;
  OutputId tip_chord_, mac_, z_mac_, sweep_le_, arm_, x_ac_, lift_slope_, rudder_span_;
  OutputId rudder_chord_, rudder_tau_, cn_delta_r_, mass_, cn_beta_, cn_wings_, cn_fuselage_;
  OutputId cn_tail_, oei_moment_, rudder_moment_, dynamic_pressure_ratio_, projected_span_;
  OutputId cant_out_, side_force_slope_, no_rudder_span_ratio_;
};

// The Wigeon's fin (paper III.C.1, Table 2) with the design code's engine-out arms.
nlohmann::json vertical_tail_example_section() {
  return {{"arrangement", "centreline_fin"},
          {"rudder", true},
          {"aspect_ratio", 1.4},
          {"taper", 0.4},
          {"sweep_trailing_edge_deg", 25.0},
          {"root_thickness_to_chord", 0.12},
          {"rudder_span_ratio", 1.0},
          {"rudder_chord_ratio", 0.24},
          {"max_rudder_deflection_deg", 25.0},
          {"failed_engine_y_m", {4.1046485, 2.7987885, 1.4929285}},
          {"failed_engine_thrust_n", 153.634}};
}

}  // namespace

DisciplineEntry vertical_tail_discipline() {
  return declared_discipline<VerticalTailComponent>(kDiscipline, vertical_tail_example_section());
}

}  // namespace tandem::tail
