#pragma once

#include <optional>
#include <string>
#include <vector>

#include "disciplines/control/analysis.hpp"
#include "disciplines/control/loops.hpp"
#include "disciplines/control/settings.hpp"
#include "disciplines/control/tuning.hpp"

// The controller design of cruise_control (paper III.F, Fig 20-25): the surfaces' signs on the
// two plants, the gains (tuned or as configured) and the analysis of each closed loop.
namespace tandem::control {

// The two plants in physical units, and the signs of the surfaces' effectiveness.
struct Plants {
  Plant symmetric, asymmetric;
  double elevon_sign = 0, aileron_sign = 0, rudder_sign = 0;
};

// The plants with the signs of their surfaces' effectiveness (effectiveness_sign).
[[nodiscard]] Plants make_plants(Plant symmetric, Plant asymmetric);

// An empty string when every surface moves its rate; else what is missing.
[[nodiscard]] std::string missing_effectiveness(const Plants& p);

// Gains as applied: the magnitudes with the sign of the surface each drives.
[[nodiscard]] PitchGains pitch_gains(const Plants& p, double kp, double ki);
// `g`: magnitudes of k_heading, kp_bank, ki_bank, k_roll_rate, k_yaw_damper.
[[nodiscard]] HeadingGains heading_gains(const Plants& p, const std::vector<double>& g);
[[nodiscard]] HeadingActuators actuators_of(const Settings& s);

// The two designs (tuned or as configured) with their reports.
struct Design {
  std::vector<double> pitch_magnitudes, heading_magnitudes;
  std::optional<TuningResult> pitch_tuning, heading_tuning;
  LoopReport pitch, heading;
  std::vector<std::string> pitch_unmet, heading_unmet;
};

// Both loops: tuned from the configured gains when structure.tune, then analysed on `grid`.
[[nodiscard]] Design design_controllers(const Plants& p, const Settings& s,
                                        const Structure& structure, const MarginGrid& grid);

}  // namespace tandem::control
