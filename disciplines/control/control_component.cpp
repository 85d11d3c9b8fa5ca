#include "disciplines/control/control_component.hpp"

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/text.hpp"
#include "disciplines/common/derivative_keys.hpp"
#include "disciplines/control/analysis.hpp"
#include "disciplines/control/design.hpp"
#include "disciplines/control/loops.hpp"
#include "disciplines/control/margins.hpp"
#include "disciplines/control/settings.hpp"
#include "disciplines/dynamics/state_space.hpp"

namespace tandem::control {

namespace {

constexpr DisciplineDeclaration kDiscipline{.name = "cruise_control",
                                            .description =
                                                "cruise pitch-attitude and heading controllers: "
                                                "tuning, margins, closed-loop poles and step "
                                                "responses (paper III.F)",
                                            .variable_prefix = "control.",
                                            .run_position = 140,
                                            .post_convergence = true};

using dynamics::AsymmetricDerivatives;
using dynamics::kAsymmetricKeys;
using dynamics::kReferenceKeys;
using dynamics::kSymmetricKeys;
using dynamics::ReferenceQuantities;
using dynamics::SymmetricDerivatives;

class ControlComponent final : public Component {
 public:
  explicit ControlComponent(const ConfigNode& section)
      : Component(kDiscipline), structure_(read_structure(section)) {
    for (const auto& k : kSymmetricKeys)
      motion_.symmetric.push_back(open_loop("derivatives.", k.key));
    for (const auto& k : kAsymmetricKeys)
      motion_.asymmetric.push_back(open_loop("derivatives.", k.key));
    for (const auto& k : kReferenceKeys)
      motion_.reference.push_back(open_loop("dynamics.", k.key, k.unit, k.bounds));
    for (const auto& k : kSettings) {
      settings_.push_back(parameter({.name = std::string("control.") + k.loop + "_" + k.key,
                                     .unit = k.unit,
                                     .description = k.description,
                                     .bounds = k.bounds,
                                     .config_key = std::string(k.loop) + "/" + k.key,
                                     .default_value = k.default_value}));
    }
    declare_loop_outputs();
  }

 private:
  // An input of the open loop: produced by stability_derivatives in a full model, given in the
  // section's "coupled" object by a one-discipline eval.
  InputId open_loop(const char* prefix, const char* key, const char* unit = "-",
                    Bounds bounds = {}) {
    return coupled(std::string(prefix) + key, unit,
                   std::string("open-loop input ") + key + " (as cruise_dynamics)", bounds);
  }
  OutputId out(const std::string& name, const char* unit, const std::string& description,
               bool key = false) {
    return add_output({.name = name, .unit = unit, .description = description, .key = key});
  }

  void declare_loop_outputs() {
    pitch_kp_ =
        out("control.pitch_kp_applied", "rad/rad", "pitch proportional gain as applied", true);
    pitch_ki_ =
        out("control.pitch_ki_applied_per_s", "1/s", "pitch integral gain as applied", true);
    heading_gains_out_ = {
        out("control.heading_k_heading_applied", "rad/rad", "bank per heading error", true),
        out("control.heading_kp_bank_applied_per_s", "1/s", "bank PI proportional", true),
        out("control.heading_ki_bank_applied_per_s2", "1/s2", "bank PI integral", true),
        out("control.heading_k_roll_rate_applied_s", "s", "aileron per roll-rate error", true),
        out("control.heading_k_yaw_damper_applied_s", "s", "rudder per washed-out yaw rate", true)};
    pitch_ = loop_outputs("pitch", "elevon");
    heading_ = loop_outputs("heading", "aileron");
    rudder_gm_ = out("control.heading_rudder_gain_margin_db", "dB",
                     "gain margin, loop broken at the rudder actuator" + kInfinite);
    rudder_pm_ = out("control.heading_rudder_phase_margin_deg", "deg",
                     "phase margin, loop broken at the rudder actuator" + kInfinite);
    for (const char* loop : {"pitch", "heading"}) {
      const std::string p = std::string("control.") + loop;
      add_constraint({.name = p + "_closed_loop_stable",
                      .variable = p + "_max_pole_real_per_s",
                      .description = std::string("the ") + loop + " loop is stable",
                      .upper = limit(0.0)});
      add_constraint({.name = p + "_gain_margin",
                      .variable = p + "_gain_margin_abs_db",
                      .description = "gain margin at least the minimum",
                      .lower = limit(p + "_min_gain_margin_db")});
      add_constraint({.name = p + "_phase_margin",
                      .variable = p + "_phase_margin_abs_deg",
                      .description = "phase margin at least the minimum",
                      .lower = limit(p + "_min_phase_margin_deg")});
      add_constraint(
          {.name = p + "_damping",
           .variable = p + "_closed_loop_damping",
           .description = "every oscillatory closed-loop mode damped at least the minimum",
           .lower = limit(p + "_min_damping")});
      add_constraint({.name = p + "_overshoot",
                      .variable = p + "_overshoot_percent",
                      .description = "step overshoot at most the maximum",
                      .upper = limit(p + "_max_overshoot_percent")});
      add_constraint({.name = p + "_disturbance_rejection",
                      .variable = p + "_disturbance_residual",
                      .description = "the integral action trims out a constant disturbance "
                                     "moment within the rejection time",
                      .upper = limit(p + "_max_disturbance_residual")});
    }
  }

  struct LoopOutputs {
    OutputId gm_db, gm_abs_db, gm_w, pm_deg, pm_abs_deg, pm_w, closed_gm_db, closed_pm_deg,
        max_real, rise, settling, overshoot, itae, damping, residual, unmet;
  };

  LoopOutputs loop_outputs(const std::string& loop, const std::string& surface) {
    const std::string p = "control." + loop;
    const std::string at = " at the " + surface + " (worst over the actuators)";
    return {out(p + "_gain_margin_db", "dB", "gain margin" + at + kInfinite, true),
            out(p + "_gain_margin_abs_db", "dB", "|gain margin|, the distance to instability"),
            out(p + "_gain_margin_frequency_rad_s", "rad/s", "phase crossover (0: none)"),
            out(p + "_phase_margin_deg", "deg", "phase margin" + at + kInfinite, true),
            out(p + "_phase_margin_abs_deg", "deg", "|phase margin|, the distance to instability"),
            out(p + "_phase_margin_frequency_rad_s", "rad/s", "gain crossover (0: none)"),
            out(p + "_closed_loop_gain_margin_db", "dB",
                "gain margin read off the closed-loop Bode plot (as the paper quotes)"),
            out(p + "_closed_loop_phase_margin_deg", "deg",
                "phase margin read off the closed-loop Bode plot (as the paper quotes)"),
            out(p + "_max_pole_real_per_s", "1/s", "largest closed-loop pole real part", true),
            out(p + "_rise_time_s", "s", "step rise time 10-90 %", true),
            out(p + "_settling_time_s", "s", "step settling time, 2 % band", true),
            out(p + "_overshoot_percent", "%", "step overshoot", true),
            out(p + "_itae_s2", "s2", "ITAE of the unit step"),
            out(p + "_closed_loop_damping", "-",
                "smallest damping ratio of the oscillatory closed-loop modes", true),
            out(p + "_disturbance_residual", "-",
                "error left at the rejection time after a constant disturbance moment, over its "
                "peak",
                true),
            out(p + "_unmet_requirements", "-", "requirements the design misses (count)", true)};
  }

  void write_loop(Outputs& o, const LoopOutputs& ids, const LoopReport& r,
                  std::size_t unmet) const {
    o[ids.gm_db] = finite_margin(r.worst_gain_margin_db);
    o[ids.gm_abs_db] = finite_margin(std::abs(r.worst_gain_margin_db));
    o[ids.gm_w] = finite_frequency(r.actuator_margins[r.worst_gain_channel].phase_crossover_rad_s);
    o[ids.pm_deg] = finite_margin(r.worst_phase_margin_deg);
    o[ids.pm_abs_deg] = finite_margin(std::abs(r.worst_phase_margin_deg));
    o[ids.pm_w] = finite_frequency(r.actuator_margins[r.worst_phase_channel].gain_crossover_rad_s);
    o[ids.closed_gm_db] = finite_margin(r.closed_transfer_margins.gain_margin_db);
    o[ids.closed_pm_deg] = finite_margin(r.closed_transfer_margins.phase_margin_deg);
    o[ids.max_real] = r.max_real_part_per_s;
    o[ids.rise] = r.step.rise_time_s;
    o[ids.settling] = r.step.settling_time_s;
    o[ids.overshoot] = r.step.overshoot_percent;
    o[ids.itae] = r.step.itae_s2;
    o[ids.damping] = r.min_damping;
    o[ids.residual] = r.disturbance_residual;
    o[ids.unmet] = static_cast<double>(unmet);
  }

  void do_compute(const Inputs& in, Outputs& o) const override {
    const dynamics::EquationsOfMotion motion = dynamics::read_equations_of_motion(in, motion_);
    const AsymmetricDerivatives& ad = motion.asymmetric;
    const SymmetricDerivatives& sd = motion.symmetric;
    const ReferenceQuantities& rq = motion.reference;
    Settings s{};
    for (std::size_t i = 0; i < settings_.size(); ++i) s.*kSettings[i].member = in[settings_[i]];
    if (dynamics::symmetric_c1_singular(sd, rq) || dynamics::asymmetric_c1_singular(ad, rq)) {
      fail("C1 is singular (Eq 67, 70)");
    }
    const Plants p = make_plants(
        physical_symmetric(dynamics::symmetric_state_space(sd, rq), rq.V0_m_s, rq.chord_m),
        physical_asymmetric(dynamics::asymmetric_state_space(ad, rq), rq.V0_m_s, rq.span_m));
    if (const auto missing = missing_effectiveness(p); !missing.empty()) fail(missing);
    if (!(s.pitch_rejection_time_s < structure_.pitch.step.duration_s) ||
        !(s.heading_rejection_time_s < structure_.heading.step.duration_s)) {
      fail(
          "each loop's disturbance_rejection_time_s must lie inside its simulated duration_s "
          "(control.pitch_disturbance_rejection_time_s, "
          "control.heading_disturbance_rejection_time_s)");
    }
    const Design d = design_controllers(p, s, structure_, MarginGrid{});
    const PitchGains pg = pitch_gains(p, d.pitch_magnitudes[0], d.pitch_magnitudes[1]);
    o[pitch_kp_] = pg.kp;
    o[pitch_ki_] = pg.ki_per_s;
    const HeadingGains hg = heading_gains(p, d.heading_magnitudes);
    const double applied[] = {hg.k_heading, hg.kp_bank_per_s, hg.ki_bank_per_s2, hg.k_roll_rate_s,
                              hg.k_yaw_damper_s};
    for (std::size_t i = 0; i < heading_gains_out_.size(); ++i)
      o[heading_gains_out_[i]] = applied[i];
    write_loop(o, pitch_, d.pitch, d.pitch_unmet.size());
    write_loop(o, heading_, d.heading, d.heading_unmet.size());
    const Margins& rudder = d.heading.actuator_margins[static_cast<std::size_t>(kRudderChannel)];
    o[rudder_gm_] = finite_margin(rudder.gain_margin_db);
    o[rudder_pm_] = finite_margin(rudder.phase_margin_deg);
  }

  // How an output description names the infinite-margin value.
  inline static const std::string kInfinite = " (" + format_number(kInfiniteMargin) + ": infinite)";

  Structure structure_;
  dynamics::EquationsOfMotionInputs motion_;
  std::vector<InputId> settings_;
  OutputId pitch_kp_, pitch_ki_, rudder_gm_, rudder_pm_;
  std::vector<OutputId> heading_gains_out_;
  LoopOutputs pitch_{}, heading_{};
};

nlohmann::json example_section() { return {{"tune", false}}; }

}  // namespace

DisciplineEntry discipline() {
  return declared_discipline<ControlComponent>(kDiscipline, example_section());
}

}  // namespace tandem::control
