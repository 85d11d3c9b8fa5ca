#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/component.hpp"
#include "core/config.hpp"
#include "disciplines/tail/components.hpp"
#include "disciplines/tail/effectiveness.hpp"
#include "disciplines/tail/elevon.hpp"
#include "disciplines/tail/requirement_search.hpp"
#include "disciplines/wing/wing_inputs.hpp"

namespace tandem::tail {

namespace {

constexpr DisciplineDeclaration kDiscipline{.name = "elevon",
                                            .description =
                                                "elevon sizing: the smallest chord ratio that "
                                                "pitches the aircraft up at stall at the forward "
                                                "CG (paper III.C.2, Eq 29-31, 37, 1)",
                                            .variable_prefix = "elevon.",
                                            .run_position = 90};

// The wing inputs and the elevon outputs of one wing ("front" or "rear").
struct ElevonWing : wing::WingInputIds {
  InputId cl_max;
  OutputId span_ratio, area_ratio, effectiveness, chord, elevon_span, lift_derivative, delta_cl;
};

// The elevon of one wing at a chord ratio.
struct ElevonOnWing {
  double span_ratio;
  double chord_m;
  double area_ratio;
  double effectiveness;
  double lift_derivative_per_rad;
  double delta_cl;
};

class ElevonComponent final : public Component {
 public:
  explicit ElevonComponent(const ConfigNode& section) : Component(kDiscipline) {
    fixed_ = section.choice("sizing", {"smallest_chord_ratio", "fixed_chord_ratio"},
                            "smallest_chord_ratio") == "fixed_chord_ratio";
    if (fixed_) {
      chord_ratio_ = parameter({.name = "elevon.selected_chord_ratio",
                                .unit = "-",
                                .description = "elevon chord over the wing MAC, c_e / c-bar "
                                               "(0.25, paper III.C.2)",
                                .bounds = open_unit_interval(),
                                .config_key = "chord_ratio"});
    } else {
      chord_ratio_ = parameter("max_chord_ratio", "-",
                               "largest chord ratio the wing box leaves (the Wigeon's 0.25, "
                               "paper III.C.2)",
                               open_unit_interval());
    }
    max_deflection_ = parameter("max_deflection_deg", "deg",
                                "maximum elevon deflection (the Wigeon's 10 deg, paper III.C.2)",
                                open(0.0, 90.0));
    outer_edge_ = parameter("outer_edge_fraction", "-",
                            "outer edge of the elevon over the half span (the Wigeon's 0.99, "
                            "paper III.C.2)",
                            {.lower = 0.0, .upper = 1.0, .lower_open = true});
    clearance_ = parameter("fuselage_clearance_m", "m",
                           "inner edge of the elevon from the plane of symmetry (the Wigeon's "
                           "0.5 m, paper III.C.2)",
                           non_negative());
    required_cm_ = parameter("required_stall_cm", "-",
                             "least C_m at stall, forward CG, full elevon (Eq 1; 0: trim limit)",
                             any_value(), 0.0);
    front_ = declare_wing("front");
    rear_ = declare_wing("rear");
    velocity_ratio_ =
        coupled("wing.rear_velocity_ratio", "-", "V_r / V at the rear wing", positive());
    x_cg_ = coupled("cg.x_fwd_m", "m", "forward CG: the hardest to pitch up", any_value());
    z_cg_ = coupled("cg.z_m", "m", "z of the CG (the highest of the loading states)", any_value());
    chord_ratio_out_ = add_output({.name = "elevon.chord_ratio",
                                   .unit = "-",
                                   .description = "elevon chord over the wing MAC, c_e / c-bar",
                                   .key = true});
    stall_cm_ = add_output({.name = "elevon.stall_cm",
                            .unit = "-",
                            .description = "C_m at stall, forward CG, full elevon (Eq 1)",
                            .key = true});
    declare_outputs(front_, "front");
    declare_outputs(rear_, "rear");
    // With C_m >= 0 this is the wing placement's Eq 4 condition (wing.pitch_controllability),
    // so it is a constraint of its own only when the section asks for it: a C_m margin, or an
    // elevon evaluated without the wing placement.
    if (section.has("required_stall_cm")) {
      add_constraint({.name = "elevon.pitch_up_at_stall",
                      .variable = "elevon.stall_cm",
                      .description = "the elevons still pitch up at stall at the forward CG with "
                                     "the required C_m (Eq 1), within the wing-box chord limit",
                      .lower = limit("elevon.required_stall_cm"),
                      .sized = !fixed_});
    }
  }

 private:
  ElevonWing declare_wing(const std::string& side) {
    ElevonWing w{};
    static_cast<wing::WingInputIds&>(w) = wing::declare_wing_inputs(
        side, [this](auto&&... a) { return coupled(std::forward<decltype(a)>(a)...); });
    w.cl_max = coupled("wing." + side + "_cl_max", "-",
                       "lift coefficient at stall of the " + side + " wing", positive());
    return w;
  }

  void declare_outputs(ElevonWing& w, const std::string& side) {
    const std::string p = "elevon." + side + "_";
    const std::string on = " of the " + side + " elevon";
    const auto out = [&](std::string quantity, std::string unit, std::string description,
                         bool key = false) {
      return add_output({.name = p + quantity,
                         .unit = std::move(unit),
                         .description = std::move(description),
                         .key = key});
    };
    w.span_ratio = out("span_ratio", "-", "span ratio b_e / b (both sides)" + on, side == "front");
    w.area_ratio = out("area_ratio", "-", "area ratio S_e / S_i" + on, side == "front");
    w.effectiveness =
        out("effectiveness", "-", "effectiveness tau_e (Eq 37)" + on, side == "front");
    w.chord = out("chord_m", "m", "chord" + on);
    w.elevon_span = out("span_m", "m", "span b_e (both sides)" + on);
    w.lift_derivative = out("cl_delta_per_rad", "1/rad", "C_L_delta_e (Eq 31)" + on);
    // Read by the wing placement before this component runs: a coupling variable; the starting
    // value is about the Wigeon's (reference section 1: 0.30).
    w.delta_cl =
        add_output({.name = p + "delta_cl",
                    .unit = "-",
                    .description = "lift change at full deflection (Eq 30), magnitude" + on,
                    .default_value = 0.3,
                    .key = true});
  }

  ElevonOnWing elevon_on(const Inputs& in, const ElevonWing& w, double chord_ratio) const {
    ElevonOnWing e{};
    e.span_ratio = elevon_span_ratio(in[w.span], {.outer_edge_fraction = in[outer_edge_],
                                                  .fuselage_clearance_m = in[clearance_]});
    e.chord_m = chord_ratio * in[w.mac];
    e.area_ratio = elevon_area_ratio(e.chord_m, e.span_ratio, in[w.span], in[w.area]);
    e.effectiveness = area_ratio_effectiveness(e.area_ratio);
    e.lift_derivative_per_rad =
        elevon_lift_derivative_per_rad(e.effectiveness, e.span_ratio, in[w.lift_slope]);
    e.delta_cl = elevon_lift_change(e.lift_derivative_per_rad, in[max_deflection_] * kRadPerDeg);
    return e;
  }

  static StallWing stall_wing(const Inputs& in, const ElevonWing& w) {
    return {.max_lift_coefficient = in[w.cl_max],
            .zero_lift_drag = in[w.cd0],
            .aspect_ratio = in[w.aspect_ratio],
            .oswald_factor = in[w.oswald],
            .moment_ac = in[w.cm_ac]};
  }

  static void write(Outputs& out, const ElevonWing& w, const ElevonOnWing& e, double span_m) {
    out[w.span_ratio] = e.span_ratio;
    out[w.area_ratio] = e.area_ratio;
    out[w.effectiveness] = e.effectiveness;
    out[w.chord] = e.chord_m;
    out[w.elevon_span] = e.span_ratio * span_m;
    out[w.lift_derivative] = e.lift_derivative_per_rad;
    out[w.delta_cl] = e.delta_cl;
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    for (const ElevonWing* w : {&front_, &rear_}) {
      if (!(in[outer_edge_] * in[w->span] > 2.0 * in[clearance_])) {
        fail(
            "the fuselage clearance elevon.fuselage_clearance_m leaves no span for the elevon "
            "inside elevon.outer_edge_fraction of the half span");
      }
    }
    const aero::TandemGeometry geometry{.front = {.area_m2 = in[front_.area],
                                                  .mac_m = in[front_.mac],
                                                  .x_ac_m = in[front_.x_ac],
                                                  .z_ac_m = in[front_.z]},
                                        .rear = {.area_m2 = in[rear_.area],
                                                 .mac_m = in[rear_.mac],
                                                 .x_ac_m = in[rear_.x_ac],
                                                 .z_ac_m = in[rear_.z]},
                                        .z_cg_m = in[z_cg_],
                                        .rear_velocity_ratio = in[velocity_ratio_]};
    const StallWing front_stall = stall_wing(in, front_);
    const StallWing rear_stall = stall_wing(in, rear_);
    const auto stall_cm = [&](double chord_ratio) {
      return stall_pitch_moment(geometry, in[x_cg_], front_stall, rear_stall,
                                elevon_on(in, front_, chord_ratio).delta_cl,
                                elevon_on(in, rear_, chord_ratio).delta_cl);
    };
    // The given ratio, or the smallest that meets the requirement: C_m grows with the chord
    // ratio while tau_e does (S_e/S_i below about 0.7). When even the wing-box limit does not
    // meet it, the limit, with the constraint violated.
    double chord_ratio = in[chord_ratio_];
    if (!fixed_) {
      chord_ratio = closest_meeting(0.0, chord_ratio, [&](double ratio) {
                      return stall_cm(ratio) >= in[required_cm_];
                    }).value_or(chord_ratio);
    }
    out[chord_ratio_out_] = chord_ratio;
    out[stall_cm_] = stall_cm(chord_ratio);
    write(out, front_, elevon_on(in, front_, chord_ratio), in[front_.span]);
    write(out, rear_, elevon_on(in, rear_, chord_ratio), in[rear_.span]);
  }

  bool fixed_ = false;
  InputId chord_ratio_;  // the given ratio, or the wing-box limit when sizing
  InputId max_deflection_, outer_edge_, clearance_, required_cm_;
  InputId velocity_ratio_, x_cg_, z_cg_;
  ElevonWing front_{}, rear_{};
  OutputId chord_ratio_out_, stall_cm_;
};

// The Wigeon's elevon (paper III.C.2), for `tandem list`.
nlohmann::json elevon_example_section() {
  return {{"max_chord_ratio", 0.25},
          {"max_deflection_deg", 10.0},
          {"outer_edge_fraction", 0.99},
          {"fuselage_clearance_m", 0.5}};
}

}  // namespace

DisciplineEntry elevon_discipline() {
  return declared_discipline<ElevonComponent>(kDiscipline, elevon_example_section());
}

}  // namespace tandem::tail
