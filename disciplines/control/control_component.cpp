#include "disciplines/control/control_component.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "core/errors.hpp"
#include "disciplines/control/analysis.hpp"
#include "disciplines/control/loops.hpp"
#include "disciplines/control/tuning.hpp"
#include "disciplines/dynamics/derivative_keys.hpp"
#include "disciplines/dynamics/state_space.hpp"
#include "disciplines/dynamics/zeros.hpp"

namespace tandem::control {

namespace {

using dynamics::AsymmetricDerivatives;
using dynamics::kAsymmetricKeys;
using dynamics::kReferenceKeys;
using dynamics::kSymmetricKeys;
using dynamics::ReferenceQuantities;
using dynamics::SymmetricDerivatives;

// Every numeric controller setting (a model input "control.<loop>_<key>", config "<loop>/<key>").
struct Settings {
  double pitch_kp, pitch_ki_per_s, pitch_tau_s, pitch_gm_db, pitch_pm_deg, pitch_os_percent,
      pitch_damping, pitch_rejection_time_s, pitch_max_residual;
  double k_heading, kp_bank_per_s, ki_bank_per_s2, k_roll_rate_s, k_yaw_damper_s;
  double aileron_tau_s, rudder_bandwidth_rad_s, washout_tau_s;
  double heading_gm_db, heading_pm_deg, heading_os_percent, heading_damping,
      heading_rejection_time_s, heading_max_residual;
};

struct SettingKey {
  const char* loop;
  const char* key;
  const char* unit;
  const char* description;
  Bounds bounds;
  double default_value;
  double Settings::*member;
};

const SettingKey kSettings[] = {
    {"pitch", "kp", "rad/rad", "pitch PI proportional gain (magnitude; elevon per theta error)",
     non_negative(), 0.1, &Settings::pitch_kp},
    {"pitch", "ki_per_s", "1/s", "pitch PI integral gain (magnitude)", non_negative(), 0.02,
     &Settings::pitch_ki_per_s},
    {"pitch", "actuator_time_constant_s", "s",
     "elevon actuator 1/(tau s + 1) (tau > 0: a negative one is an unstable actuator)", positive(),
     0.15, &Settings::pitch_tau_s},
    {"pitch", "min_gain_margin_db", "dB", "smallest acceptable gain margin at the elevon",
     any_value(), 6.0, &Settings::pitch_gm_db},
    {"pitch", "min_phase_margin_deg", "deg", "smallest acceptable phase margin at the elevon",
     closed(-180.0, 180.0), 45.0, &Settings::pitch_pm_deg},
    {"pitch", "max_overshoot_percent", "%", "largest acceptable theta overshoot", non_negative(),
     5.0, &Settings::pitch_os_percent},
    {"pitch", "min_damping", "-", "smallest acceptable damping ratio of the closed-loop modes",
     closed(-1.0, 1.0), 0.3, &Settings::pitch_damping},
    {"pitch", "disturbance_rejection_time_s", "s",
     "time by which the integral action trims out a constant pitching moment (a step at the "
     "elevon command)",
     positive(), 15.0, &Settings::pitch_rejection_time_s},
    {"pitch", "max_disturbance_residual", "-",
     "largest |theta error| from disturbance_rejection_time_s on, over its peak (1: unchecked)",
     closed(0.0, 1.0), 1.0, &Settings::pitch_max_residual},
    {"heading", "k_heading", "rad/rad", "bank command per heading error (magnitude)",
     non_negative(), 0.5, &Settings::k_heading},
    {"heading", "kp_bank_per_s", "1/s",
     "bank PI (CTRL 4) proportional gain, roll rate per bank error", non_negative(), 1.0,
     &Settings::kp_bank_per_s},
    {"heading", "ki_bank_per_s2", "1/s2", "bank PI (CTRL 4) integral gain", non_negative(), 0.1,
     &Settings::ki_bank_per_s2},
    {"heading", "k_roll_rate_s", "s", "aileron per roll-rate error (magnitude)", non_negative(),
     1.0, &Settings::k_roll_rate_s},
    {"heading", "k_yaw_damper_s", "s", "rudder per washed-out yaw rate (magnitude)", non_negative(),
     0.2, &Settings::k_yaw_damper_s},
    {"heading", "aileron_time_constant_s", "s",
     "aileron actuator 1/(tau s + 1) (tau > 0: a negative one is an unstable actuator)", positive(),
     0.15, &Settings::aileron_tau_s},
    {"heading", "rudder_bandwidth_rad_s", "rad/s",
     "rudder actuator w/(s + w) (w > 0: a negative one is an unstable actuator)", positive(), 3.33,
     &Settings::rudder_bandwidth_rad_s},
    {"heading", "washout_time_constant_s", "s", "yaw-damper washout tau s/(tau s + 1)", positive(),
     3.0, &Settings::washout_tau_s},
    {"heading", "min_gain_margin_db", "dB", "smallest acceptable gain margin (aileron, rudder)",
     any_value(), 6.0, &Settings::heading_gm_db},
    {"heading", "min_phase_margin_deg", "deg", "smallest acceptable phase margin (aileron, rudder)",
     closed(-180.0, 180.0), 30.0, &Settings::heading_pm_deg},
    {"heading", "max_overshoot_percent", "%", "largest acceptable heading overshoot",
     non_negative(), 10.0, &Settings::heading_os_percent},
    {"heading", "min_damping", "-",
     "smallest acceptable damping ratio of the closed-loop modes (the Dutch roll among them)",
     closed(-1.0, 1.0), 0.3, &Settings::heading_damping},
    {"heading", "disturbance_rejection_time_s", "s",
     "time by which the bank PI trims out a constant rolling moment (a step at the aileron "
     "command)",
     positive(), 30.0, &Settings::heading_rejection_time_s},
    {"heading", "max_disturbance_residual", "-",
     "largest |heading error| from disturbance_rejection_time_s on, over its peak (1: unchecked)",
     closed(0.0, 1.0), 1.0, &Settings::heading_max_residual}};

// Structure read once: whether to tune, the tuner's box and budget, the step simulations.
struct LoopStructure {
  StepSettings step;
  TuningSettings tuning;
};
struct Structure {
  bool tune = true;
  LoopStructure pitch{{0.1, 0.01, 20.0}, {}};
  LoopStructure heading{{0.5, 0.05, 60.0}, {}};
};

LoopStructure read_loop(const std::optional<ConfigNode>& node, LoopStructure s) {
  if (!node) return s;
  s.step.amplitude_rad = node->number("step_rad", "rad", above(0.0), s.step.amplitude_rad);
  s.step.dt_s = node->number("dt_s", "s", positive(), s.step.dt_s);
  s.step.duration_s = node->number("duration_s", "s", positive(), s.step.duration_s);
  if (s.step.duration_s / s.step.dt_s > 1e5) {
    throw InputError(node->pointer_of("duration_s"),
                     "duration_s / dt_s gives more than 10^5 simulation steps");
  }
  s.tuning.min_gain = node->number("tuning_min_gain", "-", positive(), s.tuning.min_gain);
  s.tuning.max_gain = node->number("tuning_max_gain", "-", positive(), s.tuning.max_gain);
  if (s.tuning.max_gain <= s.tuning.min_gain) {
    throw InputError(node->pointer_of("tuning_max_gain"),
                     "tuning_max_gain must be larger than tuning_min_gain");
  }
  s.tuning.max_evaluations = static_cast<int>(
      node->integer("tuning_max_evaluations", 1, 100000, s.tuning.max_evaluations));
  return s;
}

Structure read_structure(const ConfigNode& section) {
  Structure s;
  s.tune = section.boolean("tune", true);
  s.pitch = read_loop(section.optional_object("pitch"), s.pitch);
  s.heading = read_loop(section.optional_object("heading"), s.heading);
  return s;
}

// The two plants in physical units, and the signs of the surfaces' effectiveness.
struct Plants {
  Plant symmetric, asymmetric;
  double elevon_sign = 0, aileron_sign = 0, rudder_sign = 0;
};

Plants make_plants(Plant symmetric, Plant asymmetric) {
  Plants p{std::move(symmetric), std::move(asymmetric)};
  p.elevon_sign = effectiveness_sign(p.symmetric, 3, 0);
  p.aileron_sign = effectiveness_sign(p.asymmetric, 2, 0);
  p.rudder_sign = effectiveness_sign(p.asymmetric, 3, 1);
  return p;
}

// An empty string when every surface moves its rate; else what is missing.
std::string missing_effectiveness(const Plants& p) {
  if (p.elevon_sign == 0.0) return "the elevon does not move q (B of the symmetric plant, row q)";
  if (p.aileron_sign == 0.0)
    return "the aileron does not move p (B of the asymmetric plant, row p)";
  if (p.rudder_sign == 0.0) return "the rudder does not move r (B of the asymmetric plant, row r)";
  return "";
}

PitchGains pitch_gains(const Plants& p, double kp, double ki) {
  return {p.elevon_sign * kp, p.elevon_sign * ki};
}
HeadingGains heading_gains(const Plants& p, const std::vector<double>& g) {
  return {g[0], g[1], g[2], p.aileron_sign * g[3], p.rudder_sign * g[4]};
}
HeadingActuators actuators_of(const Settings& s) {
  return {s.aileron_tau_s, s.rudder_bandwidth_rad_s, s.washout_tau_s};
}

// The two designs (tuned or as configured) with their reports.
struct Design {
  std::vector<double> pitch_magnitudes, heading_magnitudes;
  std::optional<TuningResult> pitch_tuning, heading_tuning;
  LoopReport pitch, heading;
  std::vector<std::string> pitch_unmet, heading_unmet;
};

Design design_controllers(const Plants& p, const Settings& s, const Structure& structure,
                          const MarginGrid& grid) {
  Design d;
  // A constant moment at the primary surface: the elevon, and the aileron (channel 0 of each).
  // The tuner simulates it only when its requirement is checked (a residual never exceeds 1);
  // the final analysis always reports it.
  const DisturbanceTest pitch_disturbance{0, s.pitch_rejection_time_s};
  const DisturbanceTest heading_disturbance{0, s.heading_rejection_time_s};
  const auto test = [](const DisturbanceTest& t, double max_residual, bool for_tuning) {
    return for_tuning && max_residual >= 1.0 ? nullptr : &t;
  };
  const auto analyse_pitch = [&](const std::vector<double>& g, bool for_tuning) {
    return analyse_loop(pitch_loop(p.symmetric, pitch_gains(p, g[0], g[1]), s.pitch_tau_s),
                        kPitchTheta, structure.pitch.step, grid, for_tuning,
                        test(pitch_disturbance, s.pitch_max_residual, for_tuning));
  };
  const auto analyse_heading = [&](const std::vector<double>& g, bool for_tuning) {
    return analyse_loop(heading_loop(p.asymmetric, heading_gains(p, g), actuators_of(s)),
                        kHeadingPsi, structure.heading.step, grid, for_tuning,
                        test(heading_disturbance, s.heading_max_residual, for_tuning));
  };
  const Requirements pitch_req{s.pitch_gm_db, s.pitch_pm_deg, s.pitch_os_percent, s.pitch_damping,
                               s.pitch_max_residual};
  const Requirements heading_req{s.heading_gm_db, s.heading_pm_deg, s.heading_os_percent,
                                 s.heading_damping, s.heading_max_residual};
  d.pitch_magnitudes = {s.pitch_kp, s.pitch_ki_per_s};
  d.heading_magnitudes = {s.k_heading, s.kp_bank_per_s, s.ki_bank_per_s2, s.k_roll_rate_s,
                          s.k_yaw_damper_s};
  if (structure.tune) {
    d.pitch_tuning =
        tune_gains(analyse_pitch, d.pitch_magnitudes, pitch_req, structure.pitch.tuning);
    d.pitch_magnitudes = d.pitch_tuning->gains;
    d.heading_tuning =
        tune_gains(analyse_heading, d.heading_magnitudes, heading_req, structure.heading.tuning);
    d.heading_magnitudes = d.heading_tuning->gains;
  }
  d.pitch = analyse_pitch(d.pitch_magnitudes, false);
  d.heading = analyse_heading(d.heading_magnitudes, false);
  d.pitch_unmet = unmet_requirements(d.pitch, pitch_req);
  d.heading_unmet = unmet_requirements(d.heading, heading_req);
  return d;
}

// Outputs must be finite: an infinite margin is reported as this value, a missing crossover
// frequency as 0 (documented in docs/config.md (cruise_control)).
constexpr double kInfiniteMargin = 999.0;
double finite_margin(double value) { return std::isfinite(value) ? value : kInfiniteMargin; }
double finite_frequency(double value) { return std::isfinite(value) ? value : 0.0; }

class ControlComponent final : public Component {
 public:
  explicit ControlComponent(const ConfigNode& section)
      : Component("cruise_control",
                  "cruise pitch-attitude and heading controllers: tuning, margins, closed-loop "
                  "poles and step responses (paper III.F)",
                  "cruise_control"),
        structure_(read_structure(section)) {
    for (const auto& k : kSymmetricKeys)
      symmetric_.push_back(coupled("derivatives.", k.key, "-", {}));
    for (const auto& k : kAsymmetricKeys)
      asymmetric_.push_back(coupled("derivatives.", k.key, "-", {}));
    for (const auto& k : kReferenceKeys)
      reference_.push_back(coupled("dynamics.", k.key, k.unit, k.bounds));
    for (const auto& k : kSettings) {
      settings_.push_back(add_input({.name = std::string("control.") + k.loop + "_" + k.key,
                                     .unit = k.unit,
                                     .description = k.description,
                                     .bounds = k.bounds,
                                     .config_key = std::string(k.loop) + "/" + k.key,
                                     .default_value = k.default_value}));
    }
    declare_loop_outputs();
  }

 private:
  InputId coupled(const char* prefix, const char* key, const char* unit, Bounds bounds) {
    return add_input(
        {.name = std::string(prefix) + key,
         .unit = unit,
         .description = std::string("open-loop input ") + key + " (as cruise_dynamics)",
         .bounds = bounds});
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
                     "gain margin, loop broken at the rudder actuator (999: infinite)");
    rudder_pm_ = out("control.heading_rudder_phase_margin_deg", "deg",
                     "phase margin, loop broken at the rudder actuator (999: infinite)");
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
    return {out(p + "_gain_margin_db", "dB", "gain margin" + at + " (999: infinite)", true),
            out(p + "_gain_margin_abs_db", "dB", "|gain margin|, the distance to instability"),
            out(p + "_gain_margin_frequency_rad_s", "rad/s", "phase crossover (0: none)"),
            out(p + "_phase_margin_deg", "deg", "phase margin" + at + " (999: infinite)", true),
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
    SymmetricDerivatives sd;
    AsymmetricDerivatives ad;
    ReferenceQuantities rq;
    for (std::size_t i = 0; i < symmetric_.size(); ++i)
      sd.*kSymmetricKeys[i].member = in[symmetric_[i]];
    for (std::size_t i = 0; i < asymmetric_.size(); ++i)
      ad.*kAsymmetricKeys[i].member = in[asymmetric_[i]];
    for (std::size_t i = 0; i < reference_.size(); ++i)
      rq.*kReferenceKeys[i].member = in[reference_[i]];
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
    o[rudder_gm_] = finite_margin(d.heading.actuator_margins[1].gain_margin_db);
    o[rudder_pm_] = finite_margin(d.heading.actuator_margins[1].phase_margin_deg);
  }

  Structure structure_;
  std::vector<InputId> symmetric_, asymmetric_, reference_, settings_;
  OutputId pitch_kp_, pitch_ki_, rudder_gm_, rudder_pm_;
  std::vector<OutputId> heading_gains_out_;
  LoopOutputs pitch_{}, heading_{};
};

// ---- tandem eval ----

nlohmann::json margin_value(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json("inf");
}
nlohmann::json frequency_value(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json margins_json(const Margins& m) {
  return {{"gain_margin", margin_value(m.gain_margin)},
          {"gain_margin_db", margin_value(m.gain_margin_db)},
          {"phase_crossover_rad_s", frequency_value(m.phase_crossover_rad_s)},
          {"phase_margin_deg", margin_value(m.phase_margin_deg)},
          {"gain_crossover_rad_s", frequency_value(m.gain_crossover_rad_s)}};
}

nlohmann::json roots_json(const std::vector<std::complex<double>>& roots) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& z : roots) list.push_back({z.real(), z.imag()});
  return list;
}

// Zeros of reference -> each listed output, right-half-plane ones also listed apart. A zero with
// |Re| below kAxisTolerance counts as on the imaginary axis (a zero at the origin, as psi -> r has,
// comes out at 1e-15 or as a pair split by 1e-8); a zero beyond kFarFactor times the fastest pole
// is the rounding of an infinite one (the pencil of a high relative degree) and is dropped.
nlohmann::json zeros_json(const LinearSystem& closed, const std::vector<std::string>& names) {
  constexpr double kAxisTolerance = 1e-6, kFarFactor = 1e4;
  double fastest = 1.0;
  for (const auto& p : poles(closed.A)) fastest = std::max(fastest, std::abs(p));
  nlohmann::json result = nlohmann::json::object();
  for (std::size_t j = 0; j < names.size(); ++j) {
    std::vector<std::complex<double>> zeros, rhp;
    for (const auto& z : dynamics::channel_zeros(closed.A, closed.B.col(0), j)) {
      if (std::abs(z) > kFarFactor * fastest) continue;
      zeros.push_back(z);
      if (z.real() > kAxisTolerance) rhp.push_back(z);
    }
    result[names[j]] = {{"zeros", roots_json(zeros)}, {"right_half_plane", roots_json(rhp)}};
  }
  return result;
}

// Bode table of reference -> each listed output, phase unwrapped.
nlohmann::json bode_json(const LinearSystem& system, const std::vector<std::string>& names,
                         const MarginGrid& grid) {
  const double decades = std::log10(grid.max_frequency_rad_s / grid.min_frequency_rad_s);
  const int count = std::max(2, static_cast<int>(std::ceil(decades * grid.points_per_decade)) + 1);
  nlohmann::json table = {{"frequency_rad_s", nlohmann::json::array()}};
  for (int k = 0; k < count; ++k) {
    table["frequency_rad_s"].push_back(grid.min_frequency_rad_s *
                                       std::pow(10.0, decades * k / (count - 1)));
  }
  FrequencyResponse response(system);
  for (std::size_t j = 0; j < names.size(); ++j) {
    const auto output = static_cast<Eigen::Index>(j);
    nlohmann::json magnitude = nlohmann::json::array(), phase = nlohmann::json::array();
    double previous = 0.0, offset = 0.0;
    for (int k = 0; k < count; ++k) {
      const auto g = response(table["frequency_rad_s"][k].get<double>(), 0, output);
      double deg = std::arg(g) * 180.0 / std::numbers::pi;
      if (k > 0) {
        while (deg + offset - previous > 180.0) offset -= 360.0;
        while (deg + offset - previous < -180.0) offset += 360.0;
      }
      previous = deg + offset;
      magnitude.push_back(20.0 * std::log10(std::abs(g)));
      phase.push_back(previous);
    }
    table[names[j]] = {{"magnitude_db", magnitude}, {"phase_deg", phase}};
  }
  return table;
}

nlohmann::json step_json(const LoopReport& r, const StepSettings& step,
                         const std::vector<std::string>& columns) {
  const auto rows = static_cast<std::size_t>(r.step_states.rows());
  const std::size_t stride = std::max<std::size_t>(1, (rows - 1) / 200);
  nlohmann::json table = {{"time_s", nlohmann::json::array()}};
  for (const auto& c : columns) table[c] = nlohmann::json::array();
  for (std::size_t k = 0; k < rows; k += stride) {
    table["time_s"].push_back(static_cast<double>(k) * step.dt_s);
    for (std::size_t j = 0; j < columns.size(); ++j) {
      table[columns[j]].push_back(
          r.step_states(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)));
    }
  }
  return {{"amplitude_rad", step.amplitude_rad},
          {"rise_time_s", r.step.rise_time_s},
          {"settling_time_s", r.step.settling_time_s},
          {"overshoot_percent", r.step.overshoot_percent},
          {"itae_s2", r.step.itae_s2},
          {"settled", r.step.settled},
          {"table", table}};
}

nlohmann::json loop_json(const LoopReport& r, const Interconnection& loop,
                         const std::optional<TuningResult>& tuning,
                         const std::vector<std::string>& unmet, nlohmann::json gains,
                         const std::vector<std::string>& states,
                         const std::vector<std::string>& actuators, const StepSettings& step,
                         const MarginGrid& bode_grid) {
  nlohmann::json at = nlohmann::json::object();
  for (std::size_t i = 0; i < actuators.size(); ++i) {
    at[actuators[i]] = margins_json(r.actuator_margins[i]);
  }
  nlohmann::json broken = nlohmann::json::object();
  for (std::size_t i = 0; i < actuators.size(); ++i) {
    broken[actuators[i]] =
        bode_json(broken_loop(loop, static_cast<Eigen::Index>(i)), {"L"}, bode_grid)["L"];
  }
  nlohmann::json result = {
      {"gains", std::move(gains)},
      {"tuned", tuning.has_value()},
      {"unmet_requirements", unmet},
      {"stable", r.stable},
      {"poles", roots_json(r.poles)},
      {"max_pole_real_per_s", r.max_real_part_per_s},
      {"min_damping", r.min_damping},
      {"margins_at_actuator", at},
      {"closed_loop_transfer_margins", margins_json(r.closed_transfer_margins)},
      {"zeros", zeros_json(r.closed, states)},
      {"bode_closed_loop", bode_json(r.closed, states, bode_grid)},
      {"bode_open_loop_at_actuator", broken},
      {"step", step_json(r, step, states)}};
  if (tuning) result["tuning_evaluations"] = tuning->evaluations;
  return result;
}

// A matrix given as an array of `rows` rows of `cols` numbers each.
Eigen::MatrixXd read_matrix(const ConfigNode& node, const char* key, Eigen::Index rows,
                            Eigen::Index cols) {
  const auto elements = node.array(key);
  const std::string shape = std::to_string(rows) + " x " + std::to_string(cols);
  if (static_cast<Eigen::Index>(elements.size()) != rows) {
    throw InputError(node.pointer_of(key), std::string(key) + " must be " + shape + " (" +
                                               std::to_string(rows) + " rows), got " +
                                               std::to_string(elements.size()) + " rows");
  }
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const auto& row = elements[static_cast<std::size_t>(i)];
    if (!row.json().is_array() || static_cast<Eigen::Index>(row.json().size()) != cols) {
      throw InputError(row.pointer(), std::string(key) + " must be " + shape +
                                          ": expected a row of " + std::to_string(cols) +
                                          " numbers, got " + describe_json_type(row.json()));
    }
    for (Eigen::Index j = 0; j < cols; ++j) {
      const auto& value = row.json()[static_cast<std::size_t>(j)];
      check_number(row.pointer() + "/" + std::to_string(j), value, "-", any_value());
      m(i, j) = value.get<double>();
    }
  }
  return m;
}

// One plant in physical units and seconds: "A" 4 x 4, "B" 4 x inputs.
Plant read_matrix_plant(const ConfigNode& node, Eigen::Index inputs) {
  return {read_matrix(node, "A", 4, 4), read_matrix(node, "B", 4, inputs)};
}

Plants read_plants(const ConfigNode& input) {
  if (input.has("open_loop")) {
    const ConfigNode open = input.object("open_loop");
    return make_plants(read_matrix_plant(open.object("symmetric"), 1),
                       read_matrix_plant(open.object("asymmetric"), 2));
  }
  SymmetricDerivatives sd;
  AsymmetricDerivatives ad;
  ReferenceQuantities rq;
  for (const auto& k : kSymmetricKeys) sd.*k.member = input.number(k.key, "-", any_value(), 0.0);
  for (const auto& k : kAsymmetricKeys) ad.*k.member = input.number(k.key, "-", any_value(), 0.0);
  for (const auto& k : kReferenceKeys) rq.*k.member = input.number(k.key, k.unit, k.bounds);
  if (dynamics::symmetric_c1_singular(sd, rq) || dynamics::asymmetric_c1_singular(ad, rq)) {
    throw InputError(input.pointer(), "C1 (Eq 67 or 70) is singular: check muc, mub and the K");
  }
  return make_plants(
      physical_symmetric(dynamics::symmetric_state_space(sd, rq), rq.V0_m_s, rq.chord_m),
      physical_asymmetric(dynamics::asymmetric_state_space(ad, rq), rq.V0_m_s, rq.span_m));
}

Settings read_settings(const ConfigNode& input) {
  Settings s{};
  for (const auto& k : kSettings) {
    const auto loop = input.optional_object(k.loop);
    s.*k.member = loop ? loop->number(k.key, k.unit, k.bounds, k.default_value) : k.default_value;
  }
  return s;
}

}  // namespace

std::unique_ptr<Component> make_control_component(const ConfigNode& section) {
  return std::make_unique<ControlComponent>(section);
}

nlohmann::json evaluate_control(const ConfigNode& input) {
  const Plants p = read_plants(input);
  if (const auto missing = missing_effectiveness(p); !missing.empty()) {
    throw InputError(input.pointer_of("open_loop"), missing);
  }
  const Settings s = read_settings(input);
  const Structure structure = read_structure(input);
  MarginGrid bode_grid{1e-3, 1e2, 10};
  if (const auto bode = input.optional_object("bode")) {
    bode_grid.min_frequency_rad_s =
        bode->number("min_frequency_rad_s", "rad/s", positive(), bode_grid.min_frequency_rad_s);
    bode_grid.max_frequency_rad_s =
        bode->number("max_frequency_rad_s", "rad/s", positive(), bode_grid.max_frequency_rad_s);
    bode_grid.points_per_decade =
        static_cast<int>(bode->integer("points_per_decade", 1, 1000, bode_grid.points_per_decade));
    if (bode_grid.max_frequency_rad_s <= bode_grid.min_frequency_rad_s) {
      throw InputError(bode->pointer_of("max_frequency_rad_s"),
                       "max_frequency_rad_s must be above min_frequency_rad_s");
    }
  }
  const Design d = design_controllers(p, s, structure, MarginGrid{});
  const PitchGains pg = pitch_gains(p, d.pitch_magnitudes[0], d.pitch_magnitudes[1]);
  const HeadingGains hg = heading_gains(p, d.heading_magnitudes);
  return {{"note",
           "gains as applied (signed: a surface gain carries the sign of the surface's "
           "effectiveness); margins with python-control conventions, \"inf\" for an infinite "
           "margin and null for a crossover frequency that does not exist"},
          {"pitch", loop_json(d.pitch, pitch_loop(p.symmetric, pg, s.pitch_tau_s), d.pitch_tuning,
                              d.pitch_unmet, {{"kp", pg.kp}, {"ki_per_s", pg.ki_per_s}},
                              {"u_m_s", "alpha_rad", "theta_rad", "q_rad_s", "elevon_rad"},
                              {"elevon"}, structure.pitch.step, bode_grid)},
          {"heading", loop_json(d.heading, heading_loop(p.asymmetric, hg, actuators_of(s)),
                                d.heading_tuning, d.heading_unmet,
                                {{"k_heading", hg.k_heading},
                                 {"kp_bank_per_s", hg.kp_bank_per_s},
                                 {"ki_bank_per_s2", hg.ki_bank_per_s2},
                                 {"k_roll_rate_s", hg.k_roll_rate_s},
                                 {"k_yaw_damper_s", hg.k_yaw_damper_s}},
                                {"beta_rad", "phi_rad", "p_rad_s", "r_rad_s", "psi_rad",
                                 "aileron_rad", "rudder_rad"},
                                {"aileron", "rudder"}, structure.heading.step, bode_grid)}};
}

nlohmann::json example_section() { return {{"tune", false}}; }

}  // namespace tandem::control
