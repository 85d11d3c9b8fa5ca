#include "disciplines/trim/trim_component.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"
#include "core/units.hpp"
#include "disciplines/aero/planform.hpp"
#include "disciplines/aero/tandem_polar.hpp"
#include "disciplines/trim/cruise_trim.hpp"
#include "disciplines/wing/wing_inputs.hpp"

namespace tandem::trim {

namespace {

constexpr DisciplineDeclaration kDiscipline{
    .name = "cruise_trim",
    .description =
        "cruise trim: lift = weight, C_m = 0 (Eq 1), thrust = drag at MTOM and both CG extremes; "
        "alpha, elevon, thrust, power (reference section 5.4)",
    .variable_prefix = "trim.",
    .run_position = 100};

// The inputs of one wing ("front" or "rear"), all owned by the wing placement or the elevon.
struct WingIds : wing::WingInputIds {
  InputId taper, sweep_deg, elevon_lift, incidence_deg, zero_lift_deg;
};

// The outputs at one loading state.
struct StateIds {
  OutputId alpha_deg, elevon_deg;
};

class CruiseTrimComponent final : public Component {
 public:
  explicit CruiseTrimComponent(const ConfigNode& section) : Component(kDiscipline) {
    tandem_ = section.choice("polar", {"per_wing", "tandem"}, "per_wing") == "tandem";
    from_layout_ =
        section.choice("thrust_split", {"rotor_layout", "given"}, "rotor_layout") == "rotor_layout";
    front_ = declare_wing("front");
    rear_ = declare_wing("rear");
    declare_aircraft(section);
    if (tandem_) declare_tandem_polar(section);
    declare_outputs();
    add_constraint({.name = "trim.elevon_travel",
                    .variable = "trim.elevon_travel_share",
                    .description = "the trim uses at most the allowed share of the elevon travel "
                                   "at MTOM and at both CG extremes, leaving the rest for control",
                    .upper = limit("trim.max_elevon_travel_share")});
  }

 private:
  WingIds declare_wing(const std::string& side) {
    const std::string p = "wing." + side + "_";
    const std::string of = " of the " + side + " wing";
    WingIds w{};
    static_cast<wing::WingInputIds&>(w) = wing::declare_wing_inputs(
        side, [this](auto&&... a) { return coupled(std::forward<decltype(a)>(a)...); });
    w.taper = coupled(p + "taper", "-", "taper ratio" + of,
                      {.lower = 0.0, .upper = 1.0, .lower_open = true});
    w.sweep_deg = coupled(p + "sweep_quarter_chord_deg", "deg", "quarter-chord sweep" + of,
                          open(-90.0, 90.0));
    w.elevon_lift = coupled("elevon." + side + "_cl_delta_per_rad", "1/rad",
                            "elevon lift per radian (Eq 31)" + of, non_negative());
    w.incidence_deg =
        parameter(side + "_incidence_deg", "deg",
                  "incidence" + of + " against the fuselage reference line", open(-30.0, 30.0));
    w.zero_lift_deg = parameter(side + "_zero_lift_angle_deg", "deg",
                                "zero-lift angle of attack" + of + "'s section", open(-30.0, 30.0));
    return w;
  }

  void declare_aircraft(const ConfigNode& section) {
    // eps_0 given, or (default) following the front wing's lift.
    if (section.has("downwash_at_zero_alpha_deg")) {
      downwash_zero_ =
          parameter("downwash_at_zero_alpha_deg", "deg",
                    "downwash eps_0 at the rear wing at zero alpha", open(-30.0, 30.0));
    }
    other_cd0_ =
        parameter("other_cd0", "-",
                  "zero-lift drag of everything that is not wing (fuselage, tail, upsweep), "
                  "on S",
                  non_negative());
    efficiency_ =
        parameter("propeller_efficiency", "-",
                  "propeller efficiency eta_p in cruise, P = T V / eta_p", open(0.0, 1.0));
    parameter("max_elevon_travel_share", "-",
              "largest share of the elevon travel the trim may use (the rest is for control)",
              {.lower = 0.0, .upper = 1.0, .lower_open = true}, 0.5);
    if (from_layout_) {
      rotor_x_ = add_input({.name = "hover.rotor_cruise_x_m",
                            .unit = "m",
                            .description = "x of each rotor hub in cruise: those ahead of the "
                                           "mid-point between the wings push the front wing",
                            .size = kSizeOfProducer,
                            .bounds = any_value()});
    } else {
      front_share_ =
          parameter("front_thrust_share", "-",
                    "share of the cruise thrust on the front wing's engines", unit_interval());
      engine_count_ = section.integer("engine_count", 1, 64);
    }
    mtom_ = coupled("mass.mtom_kg", "kg", "maximum take-off mass", positive());
    x_mtom_ = coupled("cg.x_mtom_m", "m", "x of the CG at MTOM", any_value());
    z_mtom_ = coupled("cg.z_mtom_m", "m", "z of the CG at MTOM", any_value());
    x_fwd_ = coupled("cg.x_fwd_m", "m", "forward end of the CG envelope", any_value());
    x_aft_ = coupled("cg.x_aft_m", "m", "aft end of the CG envelope", any_value());
    mass_fwd_ = coupled("cg.mass_at_fwd_kg", "kg", "mass at the forward CG", positive());
    mass_aft_ = coupled("cg.mass_at_aft_kg", "kg", "mass at the aft CG", positive());
    z_max_ = coupled("cg.z_m", "m", "highest z of the CG (the CG extremes' height)", any_value());
    q_ = coupled("flight.cruise_dynamic_pressure_pa", "Pa", "cruise dynamic pressure", positive());
    speed_ = coupled("flight.cruise_speed_m_s", "m/s", "cruise speed", positive());
    gravity_ = coupled("flight.gravity_m_s2", "m/s2", "gravitational acceleration", positive());
    velocity_ratio_ = coupled("wing.rear_velocity_ratio", "-", "V_r / V", positive());
    downwash_ =
        coupled("wing.downwash_gradient", "-", "d(eps)/d(alpha) at the rear wing", any_value());
    max_elevon_ = coupled("elevon.max_deflection_deg", "deg", "elevon travel", positive());
  }

  void declare_tandem_polar(const ConfigNode& section) {
    winglet_height_ =
        parameter("winglet_height_m", "m", "winglet height h_wl (0: none)", non_negative());
    winglet_constant_ =
        parameter("winglet_constant", "-", "k of k_wl = (1 + (2/k) h_wl/b)^2", positive(), 2.0);
    planar_efficiency_ = parameter("planar_span_efficiency", "-",
                                   "span efficiency e_0 of the pair without gap", positive());
    interference_ =
        parameter("profile_interference_factor", "-",
                  "wing interference factor IF_w on the section profile drag", positive(), 1.0);
    const ConfigNode table = section.object("profile_drag");
    const std::size_t points = table.array("cl", 2).size();
    std::vector<double> cl = table.numbers("cl", "-", any_value(), points);
    std::vector<double> cd = table.numbers("cd", "-", positive(), points);
    try {
      profile_.emplace(std::move(cl), std::move(cd));
    } catch (const std::invalid_argument& error) {
      throw InputError(table.pointer(), error.what());
    }
  }

  OutputId out(std::string name, std::string unit, std::string description, bool key = false) {
    return output("trim." + std::move(name), std::move(unit), std::move(description), key);
  }

  void declare_outputs() {
    front_cl_ = out("front_cl", "-", "front wing C_L in trimmed cruise at MTOM", true);
    rear_cl_ = out("rear_cl", "-", "rear wing C_L in trimmed cruise at MTOM", true);
    cl_ = out("cl", "-", "aircraft C_L on S, W / (q S) at MTOM");
    front_cd_ = out("front_cd", "-", "front wing C_D by its own polar, on S_fwd");
    rear_cd_ = out("rear_cd", "-", "rear wing C_D by its own polar, on S_rear");
    cd_ = out("cd", "-", "aircraft C_D on S by the configured polar, at MTOM", true);
    lift_to_drag_ = out("lift_to_drag", "-", "L/D of the trimmed cruise at MTOM", true);
    thrust_ = out("thrust_n", "N", "cruise thrust T = D at MTOM");
    thrust_per_engine_ = out("thrust_per_engine_n", "N", "cruise thrust per engine T / n_E");
    power_ = out("shaft_power_per_engine_w", "W", "cruise shaft power per engine T V / (n eta_p)");
    front_ct_ = out("front_thrust_coefficient", "-", "front thrust over q S_fwd (Eq 1)");
    rear_ct_ = out("rear_thrust_coefficient", "-", "rear thrust over (V_r/V)^2 q S_rear (Eq 1)");
    downwash_zero_out_ = out("downwash_at_zero_alpha_deg", "deg", "eps_0 at the rear wing");
    mtom_state_ = {out("alpha_deg", "deg", "angle of attack of the fuselage line at MTOM", true),
                   out("elevon_deg", "deg", "trim elevon at MTOM (> 0 nose up)", true)};
    fwd_state_ = {out("alpha_fwd_cg_deg", "deg", "angle of attack at the forward CG"),
                  out("elevon_fwd_cg_deg", "deg", "trim elevon at the forward CG")};
    aft_state_ = {out("alpha_aft_cg_deg", "deg", "angle of attack at the aft CG"),
                  out("elevon_aft_cg_deg", "deg", "trim elevon at the aft CG")};
    travel_ = out("elevon_travel_share", "-",
                  "largest |trim elevon| of the three states over the elevon travel", true);
    lift_residual_ =
        out("lift_residual", "-", "largest |lift - weight| / weight of the three trimmed states");
    moment_residual_ = out("cm_residual", "-", "largest |C_m| of the three trimmed states");
  }

  TrimWing trim_wing(const Inputs& in, const WingIds& w) const {
    return {.area_m2 = in[w.area],
            .mac_m = in[w.mac],
            .x_ac_m = in[w.x_ac],
            .z_ac_m = in[w.z],
            .lift_slope_per_rad = in[w.lift_slope],
            .zero_lift_angle_rad = in[w.zero_lift_deg] * kRadPerDeg,
            .incidence_rad = in[w.incidence_deg] * kRadPerDeg,
            .moment_coefficient_ac = in[w.cm_ac],
            .elevon_lift_per_rad = in[w.elevon_lift]};
  }

  double leading_edge_sweep_rad(const Inputs& in, const WingIds& w) const {
    return aero::sweep_at_rad(in[w.sweep_deg] * kRadPerDeg, 0.25, 0.0, in[w.aspect_ratio],
                              in[w.taper]);
  }

  DragPolar drag_polar(const Inputs& in) const {
    DragPolar polar{.form = tandem_ ? DragPolar::Form::tandem : DragPolar::Form::per_wing,
                    .other_zero_lift_drag_coefficient = in[other_cd0_],
                    .front = {in[front_.cd0], in[front_.aspect_ratio], in[front_.oswald]},
                    .rear = {in[rear_.cd0], in[rear_.aspect_ratio], in[rear_.oswald]}};
    if (!tandem_) return polar;
    // The pair as one lifting system of the larger span (reference section 5.4).
    const double span_m = std::max(in[front_.span], in[rear_.span]);
    const double gap_m = std::abs(in[rear_.z] - in[front_.z]);
    const double front_share = in[front_.area] / (in[front_.area] + in[rear_.area]);
    polar.tandem = {
        .effective_aspect_ratio = aero::tandem_effective_aspect_ratio(
            front_share, in[front_.aspect_ratio], in[rear_.aspect_ratio],
            aero::winglet_aspect_ratio_factor(in[winglet_height_], span_m, in[winglet_constant_])),
        .span_efficiency = aero::tandem_span_efficiency(in[planar_efficiency_], gap_m / span_m),
        .profile_interference = in[interference_],
        .front_leading_edge_sweep_rad = leading_edge_sweep_rad(in, front_),
        .rear_leading_edge_sweep_rad = leading_edge_sweep_rad(in, rear_),
        .profile = &*profile_};
    return polar;
  }

  // Equal thrust per engine: the front wing's share is its engines' share of the layout.
  struct ThrustSplit {
    double front_share;
    double engine_count;
  };
  ThrustSplit thrust_split(const Inputs& in) const {
    if (!from_layout_) return {in[front_share_], static_cast<double>(engine_count_)};
    const auto x = in.vector(rotor_x_);
    const double mid_m = 0.5 * (in[front_.x_ac] + in[rear_.x_ac]);
    const auto front = std::count_if(x.begin(), x.end(), [&](double xi) { return xi < mid_m; });
    return {static_cast<double>(front) / static_cast<double>(x.size()),
            static_cast<double>(x.size())};
  }

  TrimState trim_at(const TrimAircraft& a, double mass_kg, double x_m, double z_m, double g,
                    double q, const char* where) const {
    try {
      return trim_cruise(a, {.weight_n = mass_kg * g, .x_cg_m = x_m, .z_cg_m = z_m}, q);
    } catch (const std::domain_error& error) {
      fail(std::string("cruise trim at ") + where + ": " + error.what());
    }
  }

  void write_state(Outputs& out, const StateIds& ids, const TrimState& s) const {
    out[ids.alpha_deg] = degrees(s.alpha_rad);
    out[ids.elevon_deg] = degrees(s.elevon_rad);
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    const ThrustSplit split = thrust_split(in);
    TrimAircraft a{.front = trim_wing(in, front_),
                   .rear = trim_wing(in, rear_),
                   .rear_velocity_ratio = in[velocity_ratio_],
                   .downwash_gradient = in[downwash_],
                   .downwash_zero_alpha_rad = 0.0,
                   .front_thrust_share = split.front_share,
                   .polar = drag_polar(in)};
    a.downwash_zero_alpha_rad =
        downwash_zero_ ? in[*downwash_zero_] * kRadPerDeg
                       : downwash_from_front_lift_rad(a.downwash_gradient, a.front.incidence_rad,
                                                      a.front.zero_lift_angle_rad);
    const double g = in[gravity_];
    const double q = in[q_];
    const TrimState mtom = trim_at(a, in[mtom_], in[x_mtom_], in[z_mtom_], g, q, "MTOM");
    const TrimState fwd = trim_at(a, in[mass_fwd_], in[x_fwd_], in[z_max_], g, q, "the forward CG");
    const TrimState aft = trim_at(a, in[mass_aft_], in[x_aft_], in[z_max_], g, q, "the aft CG");

    out[front_cl_] = mtom.front_lift_coefficient;
    out[rear_cl_] = mtom.rear_lift_coefficient;
    out[cl_] = mtom.lift_coefficient;
    out[front_cd_] = mtom.front_drag_coefficient;
    out[rear_cd_] = mtom.rear_drag_coefficient;
    out[cd_] = mtom.drag_coefficient;
    out[lift_to_drag_] = mtom.lift_coefficient / mtom.drag_coefficient;
    out[thrust_] = mtom.thrust_n;
    out[thrust_per_engine_] = mtom.thrust_n / split.engine_count;
    out[power_] = shaft_power_w(mtom.thrust_n / split.engine_count, in[speed_], in[efficiency_]);
    out[front_ct_] = mtom.front_thrust_coefficient;
    out[rear_ct_] = mtom.rear_thrust_coefficient;
    out[downwash_zero_out_] = degrees(a.downwash_zero_alpha_rad);
    write_state(out, mtom_state_, mtom);
    write_state(out, fwd_state_, fwd);
    write_state(out, aft_state_, aft);
    const double travel_rad = in[max_elevon_] * kRadPerDeg;
    out[travel_] =
        std::max({std::abs(mtom.elevon_rad), std::abs(fwd.elevon_rad), std::abs(aft.elevon_rad)}) /
        travel_rad;
    const auto lift_error = [&](const TrimState& s, double mass_kg) {
      const double lift_n = q * (a.front.area_m2 * s.front_lift_coefficient +
                                 a.rear_velocity_ratio * a.rear_velocity_ratio * a.rear.area_m2 *
                                     s.rear_lift_coefficient);
      return std::abs(lift_n - mass_kg * g) / (mass_kg * g);
    };
    out[lift_residual_] = std::max({lift_error(mtom, in[mtom_]), lift_error(fwd, in[mass_fwd_]),
                                    lift_error(aft, in[mass_aft_])});
    out[moment_residual_] =
        std::max({std::abs(mtom.moment_coefficient), std::abs(fwd.moment_coefficient),
                  std::abs(aft.moment_coefficient)});
  }

  bool tandem_ = false;
  bool from_layout_ = true;
  long engine_count_ = 0;
  WingIds front_{}, rear_{};
  std::optional<InputId> downwash_zero_;
  InputId other_cd0_, efficiency_, rotor_x_, front_share_;
  InputId mtom_, x_mtom_, z_mtom_, x_fwd_, x_aft_, mass_fwd_, mass_aft_, z_max_;
  InputId q_, speed_, gravity_, velocity_ratio_, downwash_, max_elevon_;
  InputId winglet_height_, winglet_constant_, planar_efficiency_, interference_;
  std::optional<aero::ProfileDragTable> profile_;
  OutputId front_cl_, rear_cl_, cl_, front_cd_, rear_cd_, cd_, lift_to_drag_, thrust_,
      thrust_per_engine_, power_, front_ct_, rear_ct_, downwash_zero_out_, travel_, lift_residual_,
      moment_residual_;
  StateIds mtom_state_{}, fwd_state_{}, aft_state_{};
};

nlohmann::json example_section() {
  return {{"front_incidence_deg", 0.0},
          {"rear_incidence_deg", 0.0},
          {"front_zero_lift_angle_deg", -3.0},
          {"rear_zero_lift_angle_deg", -3.0},
          {"other_cd0", 0.0083822},
          {"propeller_efficiency", 0.8138},
          {"thrust_split", "given"},
          {"front_thrust_share", 0.5},
          {"engine_count", 12}};
}

}  // namespace

// After the elevon, whose lift per radian it reads; the wing placement and the tail read its
// cruise state in the next pass (starting values in solver.initial_values).
DisciplineEntry discipline() {
  return declared_discipline<CruiseTrimComponent>(kDiscipline, example_section());
}

}  // namespace tandem::trim
