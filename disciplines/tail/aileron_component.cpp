#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/text.hpp"
#include "disciplines/tail/aileron.hpp"
#include "disciplines/tail/components.hpp"
#include "disciplines/tail/effectiveness.hpp"
#include "disciplines/tail/elevon.hpp"
#include "disciplines/tail/requirement_search.hpp"

namespace tandem::tail {

namespace {

constexpr DisciplineDeclaration kDiscipline{
    .name = "aileron",
    .description =
        "aileron sizing inside the elevon: inner edge and area ratio for 60 deg of bank in 1.3 s "
        "at "
        "V_MC (paper III.C.3, Eq 32-38), or the roll check of elevons that are also the ailerons",
    .variable_prefix = "aileron.",
    .run_position = 110};

// How S_a/S_i is found (config key `sizing`).
enum class AileronSizing {
  // Eq 38 with the design code's tapered elevon meets Eq 33 (reference section 5.5): the paper's
  // Fig 12 intersection, 0.1154 at b1 = 0.4703 b/2.
  kTaperedElevonIntersection,
  // Eq 38 with a constant-chord elevon strip (c_e at every y) meets Eq 33: 0.1262 at 0.5083.
  kConstantChordIntersection,
  // S_a/S_i given; Eq 38 (tapered elevon) is the constraint aileron.inside_elevon.
  kGivenAreaRatio,
  // Each elevon is also its half wing's aileron (four surfaces, the Vahana; our extension): the
  // aileron is the whole elevon, b1 at its inner edge, and it rolls with the travel the pitch
  // trim leaves, (1 - s_max) delta_e,max, s_max the share the cruise trim may use
  // (trim.max_elevon_travel_share). Nothing is sized: Eq 33 is checked.
  kSharedElevon,
};

struct AileronWing {
  InputId area, span, root_chord, taper, lift_slope, airfoil_lift_slope, airfoil_cd0;
  InputId elevon_chord;
  OutputId inner_edge_y, aileron_span, aileron_root_chord, aileron_tip_chord;
};

// The elevon offer of Eq 38 on one wing between b1 and b2 (y in m).
struct ElevonOffer {
  double area_ratio;    // S_a/S_i of the full elevon chord between b1 and b2
  double root_chord_m;  // the elevon chord at b1: c_a,r
  double tip_chord_m;   // c_a,t
};

// The aileron at one inner edge (a fraction of each wing's half span).
struct AileronPoint {
  double area_ratio;          // S_a / S_i
  double area_in_elevon;      // Eq 38: the area ratio the elevon offers between b1 and b2
  double effectiveness;       // Eq 37
  double derivative_per_rad;  // Eq 34 + 36
  double roll_rate_rad_s;     // Eq 33
};

class AileronComponent final : public Component {
 public:
  explicit AileronComponent(const ConfigNode& section) : Component(kDiscipline) {
    const std::string sizing =
        section.choice("sizing",
                       {"tapered_elevon_intersection", "constant_chord_intersection",
                        "given_area_ratio", "shared_elevon"},
                       "tapered_elevon_intersection");
    sizing_ = sizing == "given_area_ratio"              ? AileronSizing::kGivenAreaRatio
              : sizing == "constant_chord_intersection" ? AileronSizing::kConstantChordIntersection
              : sizing == "shared_elevon"               ? AileronSizing::kSharedElevon
                                                        : AileronSizing::kTaperedElevonIntersection;
    given_area_ = sizing_ == AileronSizing::kGivenAreaRatio;
    shared_ = sizing_ == AileronSizing::kSharedElevon;
    exposed_front_ = section.choice("front_roll_damping", {"exposed_span", "full_span"},
                                    "exposed_span") == "exposed_span";
    if (given_area_) {
      area_ratio_ = parameter({.name = "aileron.given_area_ratio",
                               .unit = "-",
                               .description = "aileron area ratio S_a / S_i (given)",
                               .bounds = open_unit_interval(),
                               .config_key = "area_ratio",
                               .default_value = std::nullopt});
    }
    if (!shared_ && section.has("inner_edge_fraction")) {
      inner_edge_given_ = parameter(
          {.name = "aileron.given_inner_edge_fraction",
           .unit = "-",
           .description = "inner edge b1 over the half span, given instead of solved from "
                          "Eq 33 (paper Fig 12's axis)",
           .bounds = open_unit_interval(),
           .config_key = "inner_edge_fraction",
           .default_value = std::nullopt});
    }
    if (shared_) {
      max_deflection_ = coupled("elevon.max_deflection_deg", "deg",
                                "maximum deflection of the shared surface", open(0.0, 90.0));
      trim_share_ = coupled("trim.max_elevon_travel_share", "-",
                            "share of the surface's travel the cruise trim may use; the rest "
                            "rolls",
                            {.lower = 0.0, .upper = 1.0, .upper_open = true});
    } else {
      max_deflection_ = parameter("max_deflection_deg", "deg",
                                  "maximum aileron deflection (the Wigeon's 30 deg, paper III.C.3)",
                                  open(0.0, 90.0));
    }
    bank_angle_ =
        parameter("bank_angle_deg", "deg", "bank angle of the roll requirement (60 deg, Eq 33)",
                  {.lower = 0.0, .upper = 180.0, .lower_open = true}, 60.0);
    bank_time_ = parameter("bank_time_s", "s", "time to reach it (1.3 s, Eq 33)", positive(), 1.3);
    front_ = declare_wing("front");
    rear_ = declare_wing("rear");
    velocity_ratio_ =
        coupled("wing.rear_velocity_ratio", "-", "V_r / V at the rear wing (Eq 36)", positive());
    fuselage_width_ = coupled("fuselage.width_m", "m",
                              "fuselage width: the front wing's roll damping counts its exposed "
                              "span",
                              positive());
    speed_ = coupled("flight.min_control_speed_m_s", "m/s",
                     "V_MC: the slowest controlled roll (Eq 33)", positive());
    outer_edge_ = coupled("elevon.outer_edge_fraction", "-",
                          "outer edge of the elevon, and of the aileron, over the half span",
                          {.lower = 0.0, .upper = 1.0, .lower_open = true});
    clearance_ =
        coupled("elevon.fuselage_clearance_m", "m",
                "inner edge of the elevon: the aileron's innermost possible edge", non_negative());
    declare_outputs();
  }

 private:
  AileronWing declare_wing(const std::string& side) {
    const std::string p = "wing." + side + "_";
    const std::string of = " of the " + side + " wing";
    AileronWing w{};
    w.area = coupled(p + "area_m2", "m2", "area" + of, positive());
    w.span = coupled(p + "span_m", "m", "span" + of, positive());
    w.root_chord = coupled(p + "root_chord_m", "m", "root chord" + of, positive());
    w.taper = coupled(p + "taper", "-", "taper ratio" + of,
                      {.lower = 0.0, .upper = 1.0, .lower_open = true});
    w.lift_slope = coupled(p + "cl_alpha_per_rad", "1/rad", "lift slope (Eq 10)" + of, positive());
    w.airfoil_lift_slope = coupled(p + "airfoil_cl_alpha_per_rad", "1/rad",
                                   "aerofoil lift slope (Eq 35)" + of, positive());
    w.airfoil_cd0 = parameter({.name = p + "airfoil_cd0",
                               .unit = "-",
                               .description = "aerofoil zero-lift drag (Eq 35)" + of,
                               .bounds = non_negative(),
                               .config_key = side + "_airfoil_cd0",
                               .default_value = std::nullopt});
    w.elevon_chord =
        coupled("elevon." + side + "_chord_m", "m",
                "elevon chord" + of + ": the aileron is part of the elevon", positive());
    return w;
  }

  void declare_outputs() {
    area_ratio_out_ = prefixed_output("area_ratio", "-", "aileron area ratio S_a / S_i", true);
    inner_edge_ =
        prefixed_output("inner_edge_fraction", "-", "inner edge b1 over the half span", true);
    outer_edge_out_ =
        prefixed_output("outer_edge_fraction", "-", "outer edge b2 over the half span");
    effectiveness_ =
        prefixed_output("effectiveness", "-", "aileron effectiveness tau_a (Eq 37)", true);
    derivative_ =
        prefixed_output("cl_delta_a_per_rad", "1/rad", "roll control derivative (Eq 34, 36)", true);
    damping_ = prefixed_output("roll_damping_cl_p", "-", "roll damping C_l_p (Eq 35, 36)");
    roll_rate_ = prefixed_output("roll_rate_rad_s", "rad/s",
                                 "steady roll rate at full aileron, V_MC (Eq 33)", true);
    required_rate_ = prefixed_output("required_roll_rate_rad_s", "rad/s",
                                     "roll rate of the requirement: bank angle over time (Eq 33)");
    area_in_elevon_ = prefixed_output("max_area_ratio_in_elevon", "-",
                                      "area ratio the elevon offers between b1 and b2 (Eq 38)");
    front_.inner_edge_y =
        prefixed_output("front_inner_edge_y_m", "m", "inner edge b1 on the front wing");
    front_.aileron_span =
        prefixed_output("front_span_m", "m", "aileron span b2 - b1 on the front wing");
    rear_.inner_edge_y =
        prefixed_output("rear_inner_edge_y_m", "m", "inner edge b1 on the rear wing");
    rear_.aileron_span =
        prefixed_output("rear_span_m", "m", "aileron span b2 - b1 on the rear wing");
    for (auto& [w, side] : {std::pair<AileronWing&, std::string>{front_, "front"},
                            std::pair<AileronWing&, std::string>{rear_, "rear"}}) {
      w.aileron_root_chord = prefixed_output(
          side + "_root_chord_m", "m",
          "elevon chord at b1 on the " + side + " wing: the aileron's root chord c_a,r (Eq 38)");
      w.aileron_tip_chord = prefixed_output(side + "_tip_chord_m", "m",
                                            "elevon chord at the tip on the " + side +
                                                " wing: the aileron's tip chord c_a,t (Eq 38)");
    }
    if (shared_) {
      roll_deflection_ =
          prefixed_output("roll_deflection_deg", "deg",
                          "deflection the shared surface has for roll: (1 - s_max) delta_e,max");
    }
    add_constraint({.name = "aileron.roll_rate",
                    .variable = "aileron.roll_rate_rad_s",
                    .description = "rolls through the bank angle in the time at V_MC (Eq 33)",
                    .lower = limit("aileron.required_roll_rate_rad_s"),
                    .sized = !given_area_ && !shared_});
    if (shared_) return;  // the aileron is the elevon: Eq 38 holds by definition
    // The intersection puts the aileron on the Eq 38 curve, the largest S_a/S_i of its b1.
    add_constraint({.name = "aileron.inside_elevon",
                    .variable = "aileron.area_ratio",
                    .description = "the aileron fits inside the elevon (Eq 38)",
                    .upper = limit("aileron.max_area_ratio_in_elevon"),
                    .sized = !given_area_});
  }

  RollWing roll_wing(const Inputs& in, const AileronWing& w) const {
    return {.area_m2 = in[w.area],
            .span_m = in[w.span],
            .root_chord_m = in[w.root_chord],
            .taper = in[w.taper],
            .lift_slope_per_rad = in[w.lift_slope],
            .airfoil_lift_slope_per_rad = in[w.airfoil_lift_slope],
            .airfoil_zero_lift_drag = in[w.airfoil_cd0]};
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    const RollWing front = roll_wing(in, front_);
    const RollWing rear = roll_wing(in, rear_);
    const double outer = in[outer_edge_];
    const double span_m = std::max(front.span_m, rear.span_m);
    // The aileron's inner edge cannot pass the elevon's, on either wing.
    const double innermost =
        std::max(2.0 * in[clearance_] / front.span_m, 2.0 * in[clearance_] / rear.span_m);
    if (!(innermost < outer)) {
      fail(
          "the elevon leaves no span for the aileron: elevon.fuselage_clearance_m is outside "
          "elevon.outer_edge_fraction of the half span");
    }
    // Eq 35 and 36; the front wing counts the span outside the fuselage it passes through
    // (reference section 4 item 3, the design code's choice), or its full span as printed.
    const double front_exposed = exposed_front_ ? 1.0 - in[fuselage_width_] / front.span_m : 1.0;
    const double damping =
        tandem_roll_coefficient(front_exposed * wing_roll_damping(front), front,
                                wing_roll_damping(rear), rear, in[velocity_ratio_]);
    const double required = required_roll_rate_rad_s(in[bank_angle_] * kRadPerDeg, in[bank_time_]);
    const double roll_deflection_deg =
        shared_ ? (1.0 - in[trim_share_]) * in[max_deflection_] : in[max_deflection_];
    const double max_deflection_rad = roll_deflection_deg * kRadPerDeg;

    const auto at = [&](double inner) {
      AileronPoint p{};
      p.area_in_elevon = std::min(offer(in, front, front_, inner).area_ratio,
                                  offer(in, rear, rear_, inner).area_ratio);
      p.area_ratio = given_area_ ? in[*area_ratio_] : p.area_in_elevon;
      p.effectiveness = area_ratio_effectiveness(p.area_ratio);
      const auto wing_derivative = [&](const RollWing& wing) {
        return wing_aileron_derivative_per_rad(wing, p.effectiveness, inner * wing.span_m / 2.0,
                                               outer * wing.span_m / 2.0);
      };
      p.derivative_per_rad = tandem_roll_coefficient(
          wing_derivative(front), front, wing_derivative(rear), rear, in[velocity_ratio_]);
      p.roll_rate_rad_s = steady_roll_rate_rad_s(in[speed_], span_m, p.derivative_per_rad, damping,
                                                 max_deflection_rad);
      return p;
    };
    const double inner = shared_ ? innermost
                         : inner_edge_given_
                             ? given_inner_edge(in[*inner_edge_given_], innermost, outer)
                             : solved_inner_edge(at, required, innermost, outer);
    const AileronPoint p = at(inner);
    out[area_ratio_out_] = p.area_ratio;
    out[inner_edge_] = inner;
    out[outer_edge_out_] = outer;
    out[effectiveness_] = p.effectiveness;
    out[derivative_] = p.derivative_per_rad;
    out[damping_] = damping;
    out[roll_rate_] = p.roll_rate_rad_s;
    out[required_rate_] = required;
    out[area_in_elevon_] = p.area_in_elevon;
    if (shared_) out[roll_deflection_] = roll_deflection_deg;
    for (const auto& [wing, w] : {std::pair{front, front_}, std::pair{rear, rear_}}) {
      const ElevonOffer chords = offer(in, wing, w, inner);
      out[w.inner_edge_y] = inner * wing.span_m / 2.0;
      out[w.aileron_span] = (outer - inner) * wing.span_m / 2.0;
      out[w.aileron_root_chord] = chords.root_chord_m;
      out[w.aileron_tip_chord] = chords.tip_chord_m;
    }
  }

  // Eq 38 on one wing at the inner edge `inner` (fraction of the half span): the design code's
  // tapered elevon (reference section 5.5), or with constant_chord_intersection a strip of the
  // elevon's mean chord. The elevon runs from the clearance to the outer edge, b_e = b2 b - 2
  // w_clear (Wigeon 0.868187 b; the design code rounds it to 0.868 b, which lowers S_a/S_i at a
  // given b1 by 4e-5 of itself and moves the intersection by 2e-5).
  ElevonOffer offer(const Inputs& in, const RollWing& wing, const AileronWing& w,
                    double inner) const {
    const double outer_y_m = in[outer_edge_] * wing.span_m / 2.0;
    const double mean_chord_m = in[w.elevon_chord];
    if (sizing_ == AileronSizing::kConstantChordIntersection) {
      return {.area_ratio = aileron_area_ratio(mean_chord_m, mean_chord_m,
                                               inner * wing.span_m / 2.0, outer_y_m, wing.area_m2),
              .root_chord_m = mean_chord_m,
              .tip_chord_m = mean_chord_m};
    }
    const TaperedElevon elevon{
        .inner_edge_y_m = in[clearance_],
        .span_m = elevon_span_ratio(wing.span_m, {.outer_edge_fraction = in[outer_edge_],
                                                  .fuselage_clearance_m = in[clearance_]}) *
                  wing.span_m,
        .mean_chord_m = mean_chord_m,
        .taper = wing.taper};
    // b1 lies on the elevon (do_compute checks it), but the searched edge may round to just
    // inside the clearance on the wing that sets it, and the search starts at b1 = b2.
    const double inner_y_m =
        std::clamp(inner * wing.span_m / 2.0, in[clearance_],
                   std::min(outer_y_m, elevon.inner_edge_y_m + elevon.span_m / 2.0));
    return {.area_ratio = tapered_aileron_area_ratio(elevon, inner_y_m, outer_y_m, wing.area_m2),
            .root_chord_m = elevon_chord_at_m(elevon, inner_y_m),
            .tip_chord_m = elevon_tip_chord_m(elevon)};
  }

  // The given inner edge (fraction of the half span), which must lie on the elevon.
  double given_inner_edge(double inner, double innermost, double outer) const {
    if (!(inner >= innermost && inner < outer)) {
      fail("the aileron's inner edge aileron.given_inner_edge_fraction = " + format_number(inner) +
           " lies outside the elevon, which runs from " + format_number(innermost) + " to " +
           format_number(outer) + " of the half span");
    }
    return inner;
  }

  // Fig 12: moving the inner edge in rolls faster (a longer aileron, and in the intersection a
  // larger one). The outermost inner edge that meets Eq 33, else the elevon's inner edge with
  // the roll-rate constraint violated.
  template <class At>
  static double solved_inner_edge(const At& at, double required, double innermost, double outer) {
    return closest_meeting(outer, innermost,
                           [&](double edge) { return at(edge).roll_rate_rad_s >= required; })
        .value_or(innermost);
  }

  AileronSizing sizing_ = AileronSizing::kTaperedElevonIntersection;
  bool given_area_ = false;
  bool shared_ = false;
  bool exposed_front_ = true;
  std::optional<InputId> area_ratio_, inner_edge_given_;
  InputId max_deflection_, bank_angle_, bank_time_, velocity_ratio_, fuselage_width_, speed_;
  InputId outer_edge_, clearance_, trim_share_;
  AileronWing front_{}, rear_{};
  OutputId area_ratio_out_, inner_edge_, outer_edge_out_, effectiveness_, derivative_, damping_;
  OutputId roll_rate_, required_rate_, area_in_elevon_, roll_deflection_;
};

nlohmann::json aileron_example_section() {
  return {
      {"max_deflection_deg", 30.0}, {"front_airfoil_cd0", 0.00347}, {"rear_airfoil_cd0", 0.00347}};
}

}  // namespace

DisciplineEntry aileron_discipline() {
  return declared_discipline<AileronComponent>(kDiscipline, aileron_example_section());
}

}  // namespace tandem::tail
