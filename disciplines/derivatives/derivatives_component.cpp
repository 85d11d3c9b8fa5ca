#include "disciplines/derivatives/derivatives_component.hpp"

#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/units.hpp"
#include "disciplines/common/derivative_keys.hpp"
#include "disciplines/derivatives/lateral_criteria.hpp"
#include "disciplines/derivatives/stability_axes.hpp"
#include "disciplines/derivatives/stability_derivatives.hpp"

namespace tandem::derivatives {

namespace {

constexpr DisciplineDeclaration kDiscipline{
    .name = "stability_derivatives",
    .description =
        "stability and control derivatives of Table 5, lateral criteria (paper III.D, Eq 39-65)",
    .variable_prefix = "derivatives.",
    .run_position = 120,
    .post_convergence = true};

class DerivativesComponent final : public Component {
 public:
  explicit DerivativesComponent(const ConfigNode& section) : Component(kDiscipline) {
    cg_ = section.choice("cg", {"mtom", "aft", "forward", "given"}, "mtom");
    inertia_given_ = section.choice("inertia", {"mass_model", "given"}, "mass_model") == "given";
    front_exposed_ = section.choice("front_roll_damping", {"exposed_span", "full_span"},
                                    "exposed_span") == "exposed_span";
    declare_wing("front", front_);
    declare_wing("rear", rear_);
    downwash_ = coupled("wing.downwash_gradient", "-", "d(eps)/d(alpha) at the rear wing");
    rear_velocity_ratio_ = coupled("wing.rear_velocity_ratio", "-", "V_r / V");
    mach_ = coupled("flight.mach", "-", "cruise Mach number");
    density_ = coupled("flight.density_kg_m3", "kg/m3", "cruise air density");
    speed_ = coupled("flight.cruise_speed_m_s", "m/s", "cruise speed V0");
    gravity_ = coupled("flight.gravity_m_s2", "m/s2", "gravity");
    fuselage_length_ = coupled("fuselage.length_m", "m", "fuselage length");
    fuselage_width_ = coupled("fuselage.width_m", "m", "fuselage width");
    fuselage_height_ = coupled("fuselage.height_m", "m", "fuselage height");
    tail_area_ = coupled("tail.vertical_area_m2", "m2", "vertical tail area S_v");
    tail_span_ = coupled("tail.span_m", "m", "vertical tail span b_v");
    tail_x_ac_ = coupled("tail.x_ac_m", "m", "x of the tail's aerodynamic centre");
    tail_z_mac_ = coupled("tail.z_mac_m", "m", "z of the tail's MAC");
    tail_slope_ = coupled("tail.lift_slope_per_rad", "1/rad", "tail lift slope CL_alpha,v");
    tail_cant_ = coupled("tail.fin_cant_rad", "rad",
                         "cant of the vertical fins from the vertical (tip fins; 0, the paper's "
                         "centreline fin, when no discipline gives it)",
                         {.lower = 0.0, .upper = 0.5 * std::numbers::pi, .upper_open = true}, 0.0);
    rudder_tau_ = coupled("tail.rudder_effectiveness", "-", "rudder effectiveness tau_r");
    rudder_span_ = coupled("tail.rudder_span_ratio", "-", "rudder span ratio b_r / b_v");
    aileron_tau_ = coupled("aileron.effectiveness", "-", "aileron effectiveness tau_a");
    aileron_outer_ = coupled("aileron.outer_edge_fraction", "-", "aileron outer edge b2 / (b/2)");
    mass_ = coupled("mass.mtom_kg", "kg", "mass the derivatives are taken at (MTOM)");
    if (cg_ == "given") {
      x_cg_ = parameter("x_cg_m", "m", "x of the CG", any_value());
      z_cg_ = parameter("z_cg_m", "m", "z of the CG", any_value());
    } else {
      x_cg_ = coupled(cg_ == "mtom" ? "cg.x_mtom_m"
                                    : "cg.x_" + std::string(cg_ == "aft" ? "aft" : "fwd") + "_m",
                      "m", "x of the CG the derivatives are taken at");
      z_cg_ = coupled(cg_ == "mtom" ? "cg.z_mtom_m" : "cg.z_m", "m", "z of the CG");
    }
    for (const char* axis : {"ixx", "iyy", "izz", "ixz"}) {
      const std::string key = std::string(axis) + "_kg_m2";
      const Bounds bounds = std::string(axis) == "ixz" ? any_value() : positive();
      inertia_.push_back(
          inertia_given_
              ? parameter(key, "kg m2", "given moment of inertia about the CG", bounds)
              : add_input({.name = "mass." + key,
                           .unit = "kg m2",
                           .description = "moment of inertia about the MTOM CG (mass model)",
                           .bounds = bounds}));
    }
    // The cruise state is the trim's (its C_D, its C_T per wing, and its alpha to turn the mass
    // model's inertia into stability axes). An eval that reproduces Table 5 gives its C_D, and
    // then C_T,i = C_D,i and the inertia is taken as given in stability axes.
    given_state_ = section.has("cruise_drag_coefficient");
    drag_ = owned_input({.name = given_state_ ? "derivatives.cruise_drag_coefficient" : "trim.cd",
                         .unit = "-",
                         .description = "total cruise drag coefficient of the aircraft (C_X_u = "
                                        "-3 C_D, Eq 43)",
                         .bounds = positive(),
                         .config_key = "cruise_drag_coefficient",
                         .owner = "trim.cd"},
                        given_state_);
    if (!given_state_ && !inertia_given_) {
      trim_alpha_ =
          coupled("trim.alpha_deg", "deg", "trimmed angle of attack at MTOM", open(-90.0, 90.0));
    }
    if (!given_state_) {
      front_.thrust =
          coupled("trim.front_thrust_coefficient", "-", "trimmed front C_T (Eq 45)", any_value());
      rear_.thrust =
          coupled("trim.rear_thrust_coefficient", "-", "trimmed rear C_T (Eq 45)", any_value());
    }
    // The tail's (V_v/V)^2 is the vertical tail's, which sized it (Eq 20): one ratio for the
    // sizing and the dynamics. An eval that reproduces Table 5 may give its own.
    const bool given_tail_q = section.has("tail_dynamic_pressure_ratio");
    tail_q_ = owned_input({.name = given_tail_q ? "derivatives.tail_dynamic_pressure_ratio"
                                                : "tail.dynamic_pressure_ratio",
                           .unit = "-",
                           .description = "(V_v/V)^2 at the vertical tail in Eq 57-61 and the "
                                          "rudder terms",
                           .bounds = {.lower = 0.0, .upper = 1.5, .lower_open = true},
                           .config_key = "tail_dynamic_pressure_ratio",
                           .owner = "tail.dynamic_pressure_ratio"},
                          given_tail_q);
    theta0_ =
        parameter("theta0_deg", "deg", "initial pitch angle (Eq 75-76)", open(-90.0, 90.0), 0.0);
    // Paper III.D.10 gives the Wigeon's: the front wing no lower than about -0.5 deg (ground
    // clearance in hover), the rear no lower than -4 deg (propeller efficacy and yaw control).
    front_limit_ =
        parameter("front_dihedral_limit_deg", "deg",
                  "most negative front dihedral the dihedral search may use", closed(-20.0, 0.0));
    rear_limit_ =
        parameter("rear_dihedral_limit_deg", "deg",
                  "most negative rear dihedral the dihedral search may use", closed(-20.0, 0.0));
    dihedral_damping_ =
        parameter("dihedral_min_dutch_roll_damping", "-",
                  "Dutch-roll damping the dihedral search must reach", closed(-1.0, 1.0), 0.0);
    declare_outputs();
    if (const auto fig15 = section.optional_object("fig15")) declare_boundaries(*fig15);
  }

 private:
  struct WingInputs {
    InputId area, span, mac, root_chord, taper, x_ac, z, cl_alpha, cl, cd0, oswald, airfoil_slope,
        airfoil_cd0, dihedral, elevon_tau, elevon_span_ratio, aileron_inner_y;
    std::optional<InputId> thrust;  // the trim's C_T,i
  };

  void declare_wing(const std::string& side, WingInputs& w) {
    const auto in = [&](const std::string& quantity, const char* unit) {
      return add_input({.name = quantity, .unit = unit, .description = "of the " + side + " wing"});
    };
    const std::string p = "wing." + side + "_";
    w.area = in(p + "area_m2", "m2");
    w.span = in(p + "span_m", "m");
    w.mac = in(p + "mac_m", "m");
    w.root_chord = in(p + "root_chord_m", "m");
    w.taper = in(p + "taper", "-");
    w.x_ac = in(p + "x_ac_m", "m");
    w.z = in(p + "z_m", "m");
    w.cl_alpha = in(p + "cl_alpha_per_rad", "1/rad");
    w.cl = in(p + "cruise_cl", "-");
    w.cd0 = in(p + "cd0", "-");
    w.oswald = in(p + "oswald_factor", "-");
    w.airfoil_slope = in(p + "airfoil_cl_alpha_per_rad", "1/rad");
    w.airfoil_cd0 = in(p + "airfoil_cd0", "-");
    w.dihedral = in(p + "dihedral_rad", "rad");
    w.elevon_tau = in("elevon." + side + "_effectiveness", "-");
    w.elevon_span_ratio = in("elevon." + side + "_span_ratio", "-");
    w.aileron_inner_y = in("aileron." + side + "_inner_edge_y_m", "m");
  }

  void declare_outputs() {
    for (const auto& k : dynamics::kSymmetricKeys) symmetric_.push_back(derivative(k.key));
    for (const auto& k : dynamics::kAsymmetricKeys) asymmetric_.push_back(derivative(k.key));
    for (const auto& k : dynamics::kReferenceKeys) {
      reference_.push_back(add_output({.name = std::string("dynamics.") + k.key,
                                       .unit = k.unit,
                                       .description = k.description}));
    }
    spiral_ =
        add_output({.name = "derivatives.spiral_criterion",
                    .unit = "-",
                    .description = "Eq 64 E = C_L (C_l_beta C_n_r - C_n_beta C_l_r), > 0 stable",
                    .key = true});
    declare_dihedral_outputs();
    routh_ = add_output({.name = "derivatives.routh_discriminant",
                         .unit = "-",
                         .description = "Eq 65 Routh's discriminant, > 0: Dutch roll converges",
                         .key = true});
  }

  void declare_dihedral_outputs() {
    dihedral_front_ = add_output({.name = "derivatives.dihedral_front_deg",
                                  .unit = "deg",
                                  .description = "front dihedral the search suggests",
                                  .key = true});
    dihedral_rear_ = add_output({.name = "derivatives.dihedral_rear_deg",
                                 .unit = "deg",
                                 .description = "rear dihedral the search suggests",
                                 .key = true});
    dihedral_reached_ = add_output({.name = "derivatives.dihedral_dutch_roll_damping",
                                    .unit = "-",
                                    .description = "Dutch-roll damping with the suggested pair"});
    dihedral_feasible_ = add_output(
        {.name = "derivatives.dihedral_feasible",
         .unit = "-",
         .description = "1 when a pair within the limits reaches the damping, 0 when none does"});
    dihedral_limit_damping_ = add_output(
        {.name = "derivatives.dihedral_limit_dutch_roll_damping",
         .unit = "-",
         .description = "Dutch-roll damping with the limit pair, the best the limits allow"});
    // On the damping at the limits, not on the 0/1 flag, so that optimisers see a smooth margin.
    add_constraint({.name = "derivatives.dihedral_within_limits",
                    .variable = "derivatives.dihedral_limit_dutch_roll_damping",
                    .description = "a dihedral pair within the limits gives the Dutch-roll damping",
                    .lower = limit("derivatives.dihedral_min_dutch_roll_damping")});
  }

  // Paper Fig 15 as data: the spiral and Dutch-roll boundaries at `points` values of -C_l_beta
  // from 0 to max_minus_clb (structure fixed here).
  void declare_boundaries(const ConfigNode& fig15) {
    const long points = fig15.integer("points", 2, 1000, 41);
    max_minus_clb_ = fig15.number("max_minus_clb", "-", positive(), 0.2);
    max_cnb_ = fig15.number("max_cnb", "-", positive(), 0.2);
    boundary_points_ = static_cast<std::size_t>(points);
    const auto vector = [&](const char* name, const char* description) {
      return add_output({.name = std::string("derivatives.fig15.") + name,
                         .unit = "-",
                         .description = description,
                         .size = boundary_points_});
    };
    minus_clb_ = vector("minus_clb", "-C_l_beta of each boundary point");
    spiral_cnb_ = vector("spiral_cnb", "C_n_beta of the spiral boundary E = 0 (Eq 64)");
    dutch_cnb_ = vector("dutch_roll_cnb",
                        "C_n_beta of the Dutch-roll boundary R = 0 (Eq 65); max_cnb where none");
    dutch_found_ = vector("dutch_roll_found", "1 where the Dutch-roll boundary was found");
  }

  OutputId derivative(const char* name) {
    return add_output({.name = std::string("derivatives.") + name,
                       .unit = "-",
                       .description = std::string("derivative ") + name + " (Table 5)",
                       .key = std::string(name) == "Cma" || std::string(name) == "Cnb" ||
                              std::string(name) == "Clb"});
  }

  Wing wing(const Inputs& in, const WingInputs& w, bool exposed) const {
    const double span_m = in[w.span];
    return {.area_m2 = in[w.area],
            .span_m = span_m,
            .mac_m = in[w.mac],
            .root_chord_m = in[w.root_chord],
            .taper = in[w.taper],
            .x_ac_m = in[w.x_ac],
            .z_m = in[w.z],
            .lift_slope_per_rad = in[w.cl_alpha],
            .lift_coefficient = in[w.cl],
            .zero_lift_drag = in[w.cd0],
            .oswald = in[w.oswald],
            .airfoil_lift_slope_per_rad = in[w.airfoil_slope],
            .airfoil_zero_lift_drag = in[w.airfoil_cd0],
            .dihedral_rad = in[w.dihedral],
            // Reference section 4 item 5: Z_wf = z - h_fus/2 (front below, rear on top).
            .wing_fuselage_height_m = in[w.z] - 0.5 * in[fuselage_height_],
            // Reference section 4 item 3.
            .roll_damping_span_share = exposed ? 1.0 - in[fuselage_width_] / span_m : 1.0,
            .thrust_coefficient = w.thrust ? std::optional<double>(in[*w.thrust]) : std::nullopt};
  }

  // The inertia in stability axes: the mass model's turned by the trimmed alpha (Iyy keeps).
  PlaneInertia inertia(const Inputs& in) const {
    const PlaneInertia given{in[inertia_[0]], in[inertia_[2]], in[inertia_[3]]};
    if (!trim_alpha_) return given;
    return stability_axis_inertia(given, in[*trim_alpha_] * kRadPerDeg);
  }

  WingControls controls(const Inputs& in, const WingInputs& w) const {
    return {.elevon_effectiveness = in[w.elevon_tau],
            .elevon_span_ratio = in[w.elevon_span_ratio],
            .aileron_effectiveness = in[aileron_tau_],
            .aileron_inner_y_m = in[w.aileron_inner_y],
            .aileron_outer_y_m = in[aileron_outer_] * 0.5 * in[w.span]};
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    Aircraft a;
    a.front = wing(in, front_, front_exposed_);
    a.rear = wing(in, rear_, false);
    const double x_cg_m = in[x_cg_];
    const double z_cg_m = in[z_cg_];
    a.tail = {.area_m2 = in[tail_area_],
              .span_m = in[tail_span_],
              .arm_m = in[tail_x_ac_] - x_cg_m,      // erratum 11
              .height_m = in[tail_z_mac_] - z_cg_m,  // section 4 item 10
              .lift_slope_per_rad = in[tail_slope_],
              .cant_rad = in[tail_cant_],
              .dynamic_pressure_ratio = in[tail_q_],
              .rudder_effectiveness = in[rudder_tau_],
              .rudder_span_ratio = in[rudder_span_]};
    a.controls = {controls(in, front_), controls(in, rear_)};
    a.fuselage = {in[fuselage_length_], in[fuselage_width_], in[fuselage_height_]};
    a.state = {.mach = in[mach_],
               .drag_coefficient = in[drag_],
               .x_cg_m = x_cg_m,
               .z_cg_m = z_cg_m,
               .downwash_gradient = in[downwash_],
               .rear_velocity_ratio = in[rear_velocity_ratio_]};
    if (!(a.state.mach < 1.0)) fail("the cruise Mach number must be below 1 (Eq 43-45)");
    auto sym = symmetric_derivatives(a);
    const auto asym = asymmetric_derivatives(a);
    const Reference ref = reference_of(a);
    const double mass_kg = in[mass_];
    const double q_pa = 0.5 * in[density_] * in[speed_] * in[speed_];
    const double weight_n = mass_kg * in[gravity_];
    const double theta0 = in[theta0_] * kRadPerDeg;
    sym.CX0 = dynamics::cx0(weight_n, q_pa, ref.area_m2, theta0);  // Eq 75
    sym.CZ0 = dynamics::cz0(weight_n, q_pa, ref.area_m2, theta0);  // Eq 76
    const double b = ref.span_m, c = ref.mac_m;
    const PlaneInertia stability_axes = inertia(in);
    const dynamics::ReferenceQuantities r{
        .muc = dynamics::mu_c(mass_kg, in[density_], ref.area_m2, c),  // Eq 77
        .mub = dynamics::mu_b(mass_kg, in[density_], ref.area_m2, b),  // Eq 78
        .KX2 = stability_axes.ixx_kg_m2 / (mass_kg * b * b),
        .KY2 = in[inertia_[1]] / (mass_kg * c * c),
        .KZ2 = stability_axes.izz_kg_m2 / (mass_kg * b * b),
        .KXZ = stability_axes.ixz_kg_m2 / (mass_kg * b * b),
        .CL = aircraft_lift_coefficient(a),
        .V0_m_s = in[speed_],
        .chord_m = c,
        .span_m = b};
    for (std::size_t i = 0; i < symmetric_.size(); ++i) {
      out[symmetric_[i]] = sym.*dynamics::kSymmetricKeys[i].member;
    }
    for (std::size_t i = 0; i < asymmetric_.size(); ++i) {
      out[asymmetric_[i]] = asym.*dynamics::kAsymmetricKeys[i].member;
    }
    for (std::size_t i = 0; i < reference_.size(); ++i) {
      out[reference_[i]] = r.*dynamics::kReferenceKeys[i].member;
    }
    const LateralCriteria criteria = lateral_criteria(asym, r);
    out[spiral_] = criteria.spiral_e;
    out[routh_] = criteria.routh_discriminant;
    const DihedralChoice dihedral = dihedral_for_dutch_roll(
        a, r, in[front_limit_] * kRadPerDeg, in[rear_limit_] * kRadPerDeg, in[dihedral_damping_]);
    out[dihedral_front_] = degrees(dihedral.front_rad);
    out[dihedral_rear_] = degrees(dihedral.rear_rad);
    out[dihedral_reached_] = dihedral.dutch_roll_damping;
    out[dihedral_feasible_] = dihedral.feasible ? 1.0 : 0.0;
    out[dihedral_limit_damping_] = dihedral.limit_damping;
    for (std::size_t i = 0; i < boundary_points_; ++i) {
      const double minus_clb =
          max_minus_clb_ * static_cast<double>(i) / static_cast<double>(boundary_points_ - 1);
      const StabilityBoundary b = stability_boundary(asym, r, minus_clb, max_cnb_);
      out.vector(minus_clb_)[i] = minus_clb;
      out.vector(spiral_cnb_)[i] = b.spiral_cnb;
      out.vector(dutch_cnb_)[i] = b.dutch_roll_cnb;
      out.vector(dutch_found_)[i] = b.dutch_roll_found ? 1.0 : 0.0;
    }
  }

  std::string cg_;
  bool inertia_given_ = false;
  bool given_state_ = false;
  std::optional<InputId> trim_alpha_;
  bool front_exposed_ = true;
  WingInputs front_{}, rear_{};
  InputId downwash_, rear_velocity_ratio_, mach_, density_, speed_, gravity_, fuselage_length_,
      fuselage_width_, fuselage_height_, tail_area_, tail_span_, tail_x_ac_, tail_z_mac_,
      tail_slope_, tail_cant_, rudder_tau_, rudder_span_, aileron_tau_, aileron_outer_, mass_,
      x_cg_, z_cg_, drag_, tail_q_, theta0_, front_limit_, rear_limit_, dihedral_damping_;
  std::vector<InputId> inertia_;
  std::size_t boundary_points_ = 0;
  double max_minus_clb_ = 0.0, max_cnb_ = 0.0;
  OutputId minus_clb_, spiral_cnb_, dutch_cnb_, dutch_found_;
  std::vector<OutputId> symmetric_, asymmetric_, reference_;
  OutputId spiral_, routh_, dihedral_front_, dihedral_rear_, dihedral_reached_, dihedral_feasible_,
      dihedral_limit_damping_;
};

nlohmann::json example_section() {
  return {{"cruise_drag_coefficient", 0.05},
          {"front_dihedral_limit_deg", -0.5},
          {"rear_dihedral_limit_deg", -4.0}};
}

}  // namespace

DisciplineEntry discipline() {
  return declared_discipline<DerivativesComponent>(kDiscipline, example_section());
}

}  // namespace tandem::derivatives
