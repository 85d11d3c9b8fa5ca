#pragma once

#include <optional>

#include "core/bounds.hpp"
#include "core/config.hpp"
#include "disciplines/control/analysis.hpp"
#include "disciplines/control/tuning.hpp"

// The settings of cruise_control (paper III.F): the numeric ones as one table that the component
// declares as its parameters, and the structure (tuning on or off, the tuner's box and budget, the
// step simulations) read once from the section.
namespace tandem::control {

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

inline const SettingKey kSettings[] = {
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

// Reads "tune" and the structure keys of "pitch" and "heading"; throws InputError naming the key.
[[nodiscard]] Structure read_structure(const ConfigNode& section);

}  // namespace tandem::control
