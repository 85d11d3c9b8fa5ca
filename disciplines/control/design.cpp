#include "disciplines/control/design.hpp"

namespace tandem::control {

Plants make_plants(Plant symmetric, Plant asymmetric) {
  Plants p{std::move(symmetric), std::move(asymmetric)};
  p.elevon_sign = effectiveness_sign(p.symmetric, kSymmetricQ, kElevonChannel);
  p.aileron_sign = effectiveness_sign(p.asymmetric, kAsymmetricP, kAileronChannel);
  p.rudder_sign = effectiveness_sign(p.asymmetric, kAsymmetricR, kRudderChannel);
  return p;
}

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

Design design_controllers(const Plants& p, const Settings& s, const Structure& structure,
                          const MarginGrid& grid) {
  Design d;
  // A constant moment at the primary surface: the elevon, and the aileron.
  // The tuner simulates it only when its requirement is checked (a residual never exceeds 1);
  // the final analysis always reports it.
  const DisturbanceTest pitch_disturbance{kElevonChannel, s.pitch_rejection_time_s};
  const DisturbanceTest heading_disturbance{kAileronChannel, s.heading_rejection_time_s};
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

}  // namespace tandem::control
