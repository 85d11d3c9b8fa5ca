#include "disciplines/wing/wing_placement_component.hpp"

#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/config_checks.hpp"
#include "core/text.hpp"
#include "core/units.hpp"
#include "disciplines/aero/atmosphere.hpp"
#include "disciplines/wing/wing_mass_law.hpp"
#include "disciplines/wing/wing_placement.hpp"

namespace tandem::wing {

namespace {

constexpr DisciplineDeclaration kDiscipline{
    .name = "wing_placement",
    .description =
        "wing placement and sizing: neutral point, static margin, pitch-control CG limit (paper "
        "III.A-B, Eq 1-10)",
    .variable_prefix = "wing.",
    .run_position = 30};

// Where each wing's cruise C_L (and the thrust terms of Eq 1 and the shaft power of Eq 7) come
// from: given, equal on both wings at W/(q S), or the cruise trim.
enum class CruiseLift { per_wing_coefficients, from_weight, trim };
const std::vector<std::string> kCruiseLiftSources = {"per_wing_coefficients", "from_weight",
                                                     "trim"};

Bounds taper_range() { return {.lower = 0.0, .upper = 1.0, .lower_open = true}; }
Bounds angle_range_deg() { return open(-90.0, 90.0); }

// The inputs and outputs of one wing ("front" or "rear").
struct WingIds {
  InputId aspect_ratio, taper, sweep_deg, dihedral_deg, airfoil_lift_slope, cm_ac, cd0, oswald;
  InputId x_ac, cl_max, elevon_delta_cl, thrust_coefficient;
  std::optional<InputId> z;  // given; else on the fuselage top, an output
  std::optional<OutputId> z_out;
  std::optional<InputId> cruise_cl;  // given (per_wing_coefficients); else an output
  OutputId area, span, root_chord, tip_chord, mac, lift_slope, drag_slope, stall_cl, mass;
  OutputId dihedral_rad;
  std::optional<OutputId> cruise_cl_out;
};

class WingPlacementComponent final : public Component {
 public:
  explicit WingPlacementComponent(const ConfigNode& section) : Component(kDiscipline) {
    const std::string lift =
        section.choice("cruise_lift", kCruiseLiftSources, "per_wing_coefficients");
    cruise_lift_ = static_cast<CruiseLift>(
        std::find(kCruiseLiftSources.begin(), kCruiseLiftSources.end(), lift) -
        kCruiseLiftSources.begin());
    require_increasing(section, "front_x_ac_m", "rear_x_ac_m", "m",
                       "the front wing's aerodynamic centre must lie ahead of the rear wing's");
    if (cruise_lift_ == CruiseLift::per_wing_coefficients) {
      for (const char* side : {"front", "rear"}) {
        const std::string s = side;
        require_increasing(section, s + "_cruise_cl", s + "_cl_max", "-",
                           "the " + s +
                               " wing's lift coefficient at stall must exceed its "
                               "cruise lift coefficient");
      }
    }
    declare_design_inputs();
    front_ = declare_wing(section, "front");
    rear_ = declare_wing(section, "rear");
    mass_law_ = declare_wing_mass_law(
        section, [this](VariableSpec spec) { return parameter(std::move(spec)); });
    declare_coupled_inputs();
    declare_outputs();
    add_constraint({.name = "wing.static_stability",
                    .variable = "wing.static_margin",
                    .description = "static margin at the aft CG at least the required one "
                                   "(C_m_alpha < 0, paper Eq 5, 9)",
                    .lower = limit("wing.required_static_margin")});
    add_constraint({.name = "wing.pitch_controllability",
                    .variable = "wing.cg_limit_fwd_x_m",
                    .description = "forward CG behind the pitch-controllability limit at stall "
                                   "with full elevons (paper Eq 4)",
                    .upper = limit("cg.x_fwd_m")});
  }

 private:
  void declare_design_inputs() {
    total_area_ =
        parameter("total_area_m2", "m2", "total wing area S = S_fwd + S_rear (Eq 2)", positive());
    area_ratio_ = parameter({.name = "wing.area_ratio",
                             .unit = "-",
                             .description = "S_rear / S_fwd, design variable (paper III.B)",
                             .bounds = positive(),
                             .config_key = "area_ratio",
                             .key = true});
    efficiency_ = parameter("lift_slope_efficiency", "-", "aerofoil efficiency eta of Eq 10",
                            positive(), 0.95);
    downwash_factor_ = parameter("downwash_correction_factor", "-",
                                 "correction eta_eps of Eq 6 (0.5: matches lifting-line theory)",
                                 non_negative(), 0.5);
    velocity_ratio_ = parameter("rear_velocity_ratio", "-",
                                "V_r / V at the rear wing (1 in the paper)", positive(), 1.0);
    shaft_power_ =
        cruise_lift_ == CruiseLift::trim
            ? coupled("trim.shaft_power_per_engine_w", "W",
                      "cruise shaft power per engine of the trim, P_br of Eq 7", non_negative())
            : parameter({.name = "propulsion.cruise_shaft_power_per_engine_w",
                         .unit = "W",
                         .description = "cruise shaft power per engine, P_br of Eq 7",
                         .bounds = non_negative(),
                         .config_key = "cruise_shaft_power_per_engine_w"});
    // Read only by the static-stability constraint.
    parameter("required_static_margin", "-", "least static margin (x_np - x_cg,aft) / c-bar",
              closed(-1.0, 1.0), 0.0);
  }

  double fuselage_top_z_m(const Inputs& in) const {
    return in[fuselage_top_->bottom_z] + in[fuselage_top_->height];
  }

  // The mass of one wing by the configured law, at the MTOM of the current iterate.
  double wing_mass(const Inputs& in, const WingIds& w, const WingResult& r) const {
    const bool raymer = mass_law_.law == WingMassLaw::raymer_general_aviation;
    return wing_mass_by_law_kg(mass_law_, in, &w == &front_ ? 0 : 1,
                               {.take_off_mass_kg = in[mtom_],
                                .area_m2 = r.planform.area_m2,
                                .aspect_ratio = in[w.aspect_ratio],
                                .taper = in[w.taper],
                                .sweep_quarter_chord_rad = in[w.sweep_deg] * kRadPerDeg,
                                .dynamic_pressure_pa = raymer ? in[dynamic_pressure_] : 0.0});
  }

  WingIds declare_wing(const ConfigNode& section, const std::string& side) {
    const std::string p = "wing." + side + "_";
    const std::string k = side + "_";
    const std::string of = " of the " + side + " wing";
    WingIds w{};
    // AR_fwd is the paper's second design variable (III.B), shown with S_rear/S_fwd in the summary.
    w.aspect_ratio = parameter({.name = "wing." + k + "aspect_ratio",
                                .unit = "-",
                                .description = "aspect ratio" + of,
                                .bounds = positive(),
                                .config_key = k + "aspect_ratio",
                                .key = side == "front"});
    w.taper = parameter(k + "taper", "-", "taper ratio c_t / c_r" + of, taper_range());
    w.sweep_deg = parameter(k + "sweep_quarter_chord_deg", "deg", "quarter-chord sweep" + of,
                            angle_range_deg());
    w.dihedral_deg =
        parameter(k + "dihedral_deg", "deg", "dihedral" + of + " (for the lateral disciplines)",
                  angle_range_deg());
    w.airfoil_lift_slope = parameter(k + "airfoil_cl_alpha_per_rad", "1/rad",
                                     "aerofoil lift slope Cl_alpha" + of + " (Eq 10)", positive());
    w.cm_ac = parameter(k + "cm_ac", "-", "moment coefficient about the aerodynamic centre" + of,
                        any_value());
    w.cd0 = parameter(k + "cd0", "-", "zero-lift drag coefficient" + of, non_negative());
    w.oswald = parameter(k + "oswald_factor", "-", "Oswald factor e" + of,
                         {.lower = 0.0, .upper = 1.0, .lower_open = true});
    w.x_ac = parameter(k + "x_ac_m", "m", "x of the aerodynamic centre" + of, any_value());
    // A wing on top of the fuselage takes its height from the fuselage section, which owns it.
    if (section.boolean(k + "on_fuselage_top", false)) {
      if (!fuselage_top_) {
        fuselage_top_ = {
            coupled("fuselage.height_m", "m", "fuselage height", positive()),
            coupled("fuselage.bottom_z_m", "m", "z of the fuselage bottom", any_value())};
      }
      w.z_out = output(p + "z_m", "m", "z of the aerodynamic centre" + of + ": the fuselage top");
    } else {
      w.z = parameter(k + "z_m", "m", "z of the aerodynamic centre" + of, any_value());
    }
    w.cl_max = parameter(k + "cl_max", "-", "lift coefficient at stall" + of, positive());
    w.elevon_delta_cl = parameter({.name = "elevon." + side + "_delta_cl",
                                   .unit = "-",
                                   .description = "lift change of the " + side +
                                                  " elevon at full deflection (Eq 30), magnitude",
                                   .bounds = non_negative(),
                                   .config_key = "elevon_" + side + "_delta_cl"});
    if (cruise_lift_ == CruiseLift::trim) {
      w.thrust_coefficient =
          coupled("trim." + k + "thrust_coefficient", "-",
                  "trimmed cruise thrust coefficient" + of + " (Eq 1)", any_value());
      w.cruise_cl =
          coupled("trim." + k + "cl", "-", "trimmed cruise lift coefficient" + of, any_value());
      return w;
    }
    w.thrust_coefficient =
        parameter(k + "cruise_thrust_coefficient", "-",
                  "cruise thrust / (q S_i)" + of + ", thrust terms of Eq 1", any_value());
    if (cruise_lift_ == CruiseLift::per_wing_coefficients) {
      w.cruise_cl = parameter(k + "cruise_cl", "-", "cruise lift coefficient" + of, positive());
    }
    return w;
  }

  void declare_coupled_inputs() {
    // Read only by the pitch-controllability constraint.
    coupled("cg.x_fwd_m", "m", "forward end of the CG envelope", any_value());
    x_aft_ = coupled("cg.x_aft_m", "m", "aft end of the CG envelope", any_value());
    z_cg_ = coupled("cg.z_m", "m", "z of the CG (the highest of the loading states)", any_value());
    mtom_ = coupled("mass.mtom_kg", "kg", "maximum take-off mass, the weight of Eq 7", positive());
    density_ = coupled("flight.density_kg_m3", "kg/m3", "cruise air density", positive());
    mach_ = coupled("flight.mach", "-", "cruise Mach number",
                    {.lower = 0.0, .upper = 1.0, .upper_open = true});
    gravity_ = coupled("flight.gravity_m_s2", "m/s2", "gravitational acceleration", positive(),
                       aero::kIsaGravityM_S2);
    if (cruise_lift_ == CruiseLift::from_weight ||
        mass_law_.law == WingMassLaw::raymer_general_aviation) {
      dynamic_pressure_ =
          coupled("flight.cruise_dynamic_pressure_pa", "Pa", "cruise dynamic pressure", positive());
    }
  }

  void declare_wing_outputs(WingIds& w, const std::string& side) {
    const std::string p = "wing." + side + "_";
    const std::string of = " of the " + side + " wing";
    w.area = output(p + "area_m2", "m2", "area" + of, true);
    w.span = output(p + "span_m", "m", "span" + of, true);
    w.root_chord = output(p + "root_chord_m", "m", "root chord" + of);
    w.tip_chord = output(p + "tip_chord_m", "m", "tip chord" + of);
    w.mac = output(p + "mac_m", "m", "mean aerodynamic chord" + of);
    w.lift_slope = output(p + "cl_alpha_per_rad", "1/rad", "lift slope (Eq 10)" + of, true);
    w.drag_slope = output(p + "cd_alpha_per_rad", "1/rad", "drag slope in cruise (Eq 8)" + of);
    w.stall_cl = output(p + "stall_cl", "-", "lift coefficient at stall with full elevon" + of);
    w.mass = output(p + "mass_kg", "kg", "mass" + of + " (by the wing mass law)");
    w.dihedral_rad = output(p + "dihedral_rad", "rad", "dihedral" + of);
    if (cruise_lift_ == CruiseLift::from_weight) {
      w.cruise_cl_out = output(p + "cruise_cl", "-", "cruise lift coefficient" + of + " (W/(q S))");
    } else if (cruise_lift_ == CruiseLift::trim) {
      // The wing's flown C_L under the name the tail (Eq 17) and the derivatives read.
      w.cruise_cl_out =
          output(p + "cruise_cl", "-", "cruise lift coefficient" + of + " (the trim's)");
    }
  }

  void declare_outputs() {
    declare_wing_outputs(front_, "front");
    declare_wing_outputs(rear_, "rear");
    mac_ = output("wing.mac_m", "m", "aircraft reference chord c-bar (Eq 3)");
    downwash_wing_ = output("wing.downwash_gradient_wing", "-",
                            "downwash gradient at the rear wing from the front wing (Eq 6)");
    downwash_propeller_ = output("wing.downwash_gradient_propeller", "-",
                                 "downwash gradient at the rear wing from the propellers (Eq 7)");
    downwash_ =
        output("wing.downwash_gradient", "-", "total downwash gradient d(eps)/d(alpha)", true);
    cm_alpha_ =
        output("wing.cm_alpha_aft_cg_per_rad", "1/rad", "C_m_alpha at the aft CG (Eq 5)", true);
    neutral_point_ = output("wing.neutral_point_x_m", "m", "x of the neutral point (Eq 9)", true);
    static_margin_ = output("wing.static_margin", "-",
                            "static margin at the aft CG, (x_np - x_cg,aft) / c-bar", true);
    cg_limit_ = output("wing.cg_limit_fwd_x_m", "m",
                       "forward CG limit for pitch control at stall (Eq 4)", true);
    cruise_cm_ = output("wing.cruise_cm_aft_cg", "-",
                        "cruise C_m about the aft CG with the thrust terms (Eq 1)");
    induced_drag_ = output("wing.cruise_induced_drag_coefficient", "-",
                           "cruise induced drag coefficient of the wing pair, on S");
    drag_ = output("wing.cruise_drag_coefficient", "-",
                   "cruise drag coefficient of the wing pair (C_D0 + induced), on S");
  }

  WingSpec wing_spec(const Inputs& in, const WingIds& w, double cruise_cl) const {
    return {.aspect_ratio = in[w.aspect_ratio],
            .taper = in[w.taper],
            .sweep_quarter_chord_rad = in[w.sweep_deg] * kRadPerDeg,
            .airfoil_lift_slope_per_rad = in[w.airfoil_lift_slope],
            .moment_coefficient_ac = in[w.cm_ac],
            .zero_lift_drag_coefficient = in[w.cd0],
            .oswald_factor = in[w.oswald],
            .x_ac_m = in[w.x_ac],
            .z_ac_m = w.z ? in[*w.z] : fuselage_top_z_m(in),
            .cruise_lift_coefficient = cruise_cl,
            .max_lift_coefficient = in[w.cl_max],
            .elevon_delta_cl = in[w.elevon_delta_cl],
            .cruise_thrust_coefficient = in[w.thrust_coefficient]};
  }

  void check_stall_above_cruise(const WingSpec& spec, const char* side) const {
    if (spec.cruise_lift_coefficient < spec.max_lift_coefficient) return;
    fail(std::string("the ") + side + " wing's cruise lift coefficient " +
         format_number(spec.cruise_lift_coefficient) + " is not below its wing." + side +
         "_cl_max " + format_number(spec.max_lift_coefficient));
  }

  void write_wing(Outputs& out, const WingIds& w, const WingResult& r, const Inputs& in,
                  double cruise_cl) const {
    out[w.area] = r.planform.area_m2;
    out[w.span] = r.planform.span_m;
    out[w.root_chord] = r.planform.root_chord_m;
    out[w.tip_chord] = r.planform.tip_chord_m;
    out[w.mac] = r.planform.mac_m;
    out[w.lift_slope] = r.lift_slope_per_rad;
    out[w.drag_slope] = r.drag_slope_per_rad;
    out[w.stall_cl] = r.stall_lift_coefficient;
    out[w.mass] = wing_mass(in, w, r);
    out[w.dihedral_rad] = in[w.dihedral_deg] * kRadPerDeg;
    if (w.cruise_cl_out) out[*w.cruise_cl_out] = cruise_cl;
    if (w.z_out) out[*w.z_out] = fuselage_top_z_m(in);
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    const double weight_n = in[mtom_] * in[gravity_];
    const auto cruise_cl = [&](const WingIds& w) {
      return w.cruise_cl ? in[*w.cruise_cl]
                         : equal_lift_coefficient(weight_n, in[dynamic_pressure_], in[total_area_]);
    };
    const double front_cl = cruise_cl(front_);
    const double rear_cl = cruise_cl(rear_);
    const WingPlacementInput input{.total_area_m2 = in[total_area_],
                                   .area_ratio = in[area_ratio_],
                                   .front = wing_spec(in, front_, front_cl),
                                   .rear = wing_spec(in, rear_, rear_cl),
                                   .lift_slope_efficiency = in[efficiency_],
                                   .downwash_correction_factor = in[downwash_factor_],
                                   .rear_velocity_ratio = in[velocity_ratio_],
                                   .shaft_power_per_engine_w = in[shaft_power_],
                                   .density_kg_m3 = in[density_],
                                   .mach = in[mach_],
                                   .weight_n = weight_n,
                                   .z_cg_m = in[z_cg_],
                                   .x_cg_aft_m = in[x_aft_]};
    if (!(input.rear.x_ac_m > input.front.x_ac_m)) {
      fail("wing.rear_x_ac_m = " + format_number(input.rear.x_ac_m) +
           " m is not behind wing.front_x_ac_m = " + format_number(input.front.x_ac_m) + " m");
    }
    check_stall_above_cruise(input.front, "front");
    check_stall_above_cruise(input.rear, "rear");
    const WingPlacementResult r = analyse_wing_placement(input);
    if (!(r.neutral_point_lift_sum_per_rad > 0.0)) {
      fail("no neutral point: the rear wing's lift slope times (1 - d(eps)/d(alpha)) = " +
           format_number(1.0 - r.downwash.total) + " cancels the front wing's");
    }
    if (!(r.stall_lift_sum > 0.0)) {
      fail(
          "no pitch-control limit: the wings give no net lift at stall with full elevons "
          "(elevon.rear_delta_cl too large)");
    }
    write_wing(out, front_, r.front, in, front_cl);
    write_wing(out, rear_, r.rear, in, rear_cl);
    out[mac_] = r.reference.mac_m;
    out[downwash_wing_] = r.downwash.wing;
    out[downwash_propeller_] = r.downwash.propeller;
    out[downwash_] = r.downwash.total;
    out[cm_alpha_] = r.cm_alpha_aft_cg_per_rad;
    out[neutral_point_] = r.neutral_point_x_m;
    out[static_margin_] = r.static_margin_aft_cg;
    out[cg_limit_] = r.cg_limit_fwd_x_m;
    out[cruise_cm_] = r.cruise_cm_aft_cg;
    out[induced_drag_] = r.cruise_induced_drag_coefficient;
    out[drag_] = r.cruise_drag_coefficient;
  }

  CruiseLift cruise_lift_ = CruiseLift::per_wing_coefficients;
  WingIds front_{}, rear_{};
  InputId total_area_, area_ratio_, efficiency_, downwash_factor_, velocity_ratio_, shaft_power_;
  struct FuselageTop {
    InputId height, bottom_z;
  };
  std::optional<FuselageTop> fuselage_top_;
  WingMassLawIds mass_law_;
  InputId x_aft_, z_cg_, mtom_, density_, mach_, gravity_, dynamic_pressure_;
  OutputId mac_, downwash_wing_, downwash_propeller_, downwash_, cm_alpha_, neutral_point_;
  OutputId static_margin_, cg_limit_, cruise_cm_, induced_drag_, drag_;
};

nlohmann::json wing_placement_example() {
  nlohmann::json section = {{"total_area_m2", 19.821342},
                            {"area_ratio", 1.0},
                            {"lift_slope_efficiency", 0.95},
                            {"downwash_correction_factor", 0.5},
                            {"cruise_shaft_power_per_engine_w", 13627.72},
                            {"areal_mass_kg_m2", 31.48021}};
  for (const std::string side : {"front", "rear"}) {
    const bool front = side == "front";
    section[side + "_aspect_ratio"] = 6.8;
    section[side + "_taper"] = 0.45;
    section[side + "_sweep_quarter_chord_deg"] = 0.0;
    section[side + "_dihedral_deg"] = 0.0;
    section[side + "_airfoil_cl_alpha_per_rad"] = 6.028232;
    section[side + "_cm_ac"] = -0.002867;
    section[side + "_cd0"] = 0.0085589;
    section[side + "_oswald_factor"] = 0.65;
    section[side + "_x_ac_m"] = front ? 0.5 : 6.1;
    section[side + "_z_m"] = front ? 0.3 : 1.705;
    section[side + "_cruise_cl"] = 0.515839;
    section[side + "_cruise_thrust_coefficient"] = 0.032114;
    section[side + "_cl_max"] = front ? 1.90449 : 1.25697;
    section["elevon_" + side + "_delta_cl"] = 0.300828;
  }
  return section;
}

}  // namespace

DisciplineEntry wing_placement_discipline() {
  return declared_discipline<WingPlacementComponent>(kDiscipline, wing_placement_example());
}

}  // namespace tandem::wing
