#include "disciplines/trim/cruise_trim.hpp"

#include <cmath>
#include <stdexcept>

#include "core/text.hpp"
#include "disciplines/aero/pitching_moment.hpp"

namespace tandem::trim {

namespace {

constexpr int kMaxIterations = 60;
constexpr double kMomentTolerance = 1e-13;
constexpr double kRoundingMoment = 1e-11;

aero::TandemGeometry moment_geometry(const TrimAircraft& a, double z_cg_m) {
  const auto wing = [](const TrimWing& w) {
    return aero::TandemWing{
        .area_m2 = w.area_m2, .mac_m = w.mac_m, .x_ac_m = w.x_ac_m, .z_ac_m = w.z_ac_m};
  };
  return {.front = wing(a.front),
          .rear = wing(a.rear),
          .z_cg_m = z_cg_m,
          .rear_velocity_ratio = a.rear_velocity_ratio};
}

// Everything but alpha and the elevon at a front-wing C_L: the rear C_L from lift = weight, the
// drag, the thrust that balances it, and Eq 1 about the CG.
TrimState state_at(const TrimAircraft& a, const TrimLoad& load, double q_pa, double front_cl) {
  const double k = a.rear_velocity_ratio * a.rear_velocity_ratio;
  const double area_m2 = a.front.area_m2 + a.rear.area_m2;
  TrimState s{};
  s.front_lift_coefficient = front_cl;
  s.rear_lift_coefficient =
      (load.weight_n / q_pa - a.front.area_m2 * front_cl) / (k * a.rear.area_m2);
  const PairLift lift{.front_area_share = a.front.area_m2 / area_m2,
                      .rear_area_share = a.rear.area_m2 / area_m2,
                      .rear_dynamic_pressure_ratio = k,
                      .front_lift_coefficient = s.front_lift_coefficient,
                      .rear_lift_coefficient = s.rear_lift_coefficient};
  s.lift_coefficient = lift.aircraft_lift_coefficient();
  s.front_drag_coefficient = wing_drag_coefficient(a.polar.front, s.front_lift_coefficient);
  s.rear_drag_coefficient = wing_drag_coefficient(a.polar.rear, s.rear_lift_coefficient);
  s.drag_coefficient = aircraft_drag_coefficient(a.polar, lift);
  s.thrust_n = q_pa * area_m2 * s.drag_coefficient;
  s.front_thrust_coefficient = a.front_thrust_share * s.thrust_n / (q_pa * a.front.area_m2);
  s.rear_thrust_coefficient =
      (1.0 - a.front_thrust_share) * s.thrust_n / (k * q_pa * a.rear.area_m2);
  // Eq 1: the other drag (fuselage, tail) acts through the CG and has no arm.
  s.moment_coefficient =
      aero::pitching_moment_coefficient(moment_geometry(a, load.z_cg_m), load.x_cg_m,
                                        {.lift = s.front_lift_coefficient,
                                         .drag = s.front_drag_coefficient,
                                         .moment_ac = a.front.moment_coefficient_ac,
                                         .thrust = s.front_thrust_coefficient},
                                        {.lift = s.rear_lift_coefficient,
                                         .drag = s.rear_drag_coefficient,
                                         .moment_ac = a.rear.moment_coefficient_ac,
                                         .thrust = s.rear_thrust_coefficient});
  return s;
}

// alpha and delta_e from the two lift curves:
//   C_L,f = a_f (alpha + i_f - alpha_0L,f) + C_L_de,f delta_e,
//   C_L,r = a_r (alpha + i_r - alpha_0L,r - eps_0 - d(eps)/d(alpha) alpha) - C_L_de,r delta_e.
void solve_attitude(const TrimAircraft& a, TrimState& s) {
  const TrimWing& f = a.front;
  const TrimWing& r = a.rear;
  const double a11 = f.lift_slope_per_rad;
  const double a12 = f.elevon_lift_per_rad;
  const double a21 = r.lift_slope_per_rad * (1.0 - a.downwash_gradient);
  const double a22 = -r.elevon_lift_per_rad;
  const double b1 = s.front_lift_coefficient - a11 * (f.incidence_rad - f.zero_lift_angle_rad);
  const double b2 =
      s.rear_lift_coefficient -
      r.lift_slope_per_rad * (r.incidence_rad - r.zero_lift_angle_rad - a.downwash_zero_alpha_rad);
  const double det = a11 * a22 - a12 * a21;
  if (!(std::abs(det) > 0.0) || !std::isfinite(det)) {
    throw std::domain_error(
        "the elevons give no pitch control (C_L_delta_e is 0 on both wings, or the rear one "
        "cancels the front one), so the cruise cannot be trimmed");
  }
  s.alpha_rad = (b1 * a22 - a12 * b2) / det;
  s.elevon_rad = (a11 * b2 - a21 * b1) / det;
}

}  // namespace

TrimState trim_cruise(const TrimAircraft& a, const TrimLoad& load, double q_pa) {
  const double k = a.rear_velocity_ratio * a.rear_velocity_ratio;
  const double equal_cl = load.weight_n / (q_pa * (a.front.area_m2 + k * a.rear.area_m2));
  if (!(equal_cl > 0.0) || !std::isfinite(equal_cl)) {
    throw std::domain_error("no lift coefficient carries the weight " +
                            format_number(load.weight_n) + " N at q = " + format_number(q_pa) +
                            " Pa");
  }
  // Secant iteration on the front C_L for Eq 1 = 0: C_m is nearly linear in it (the drag and
  // thrust arms add a small quadratic part), so it converges in a few steps.
  double x0 = 1.1 * equal_cl;
  double x1 = 0.9 * equal_cl;
  TrimState s0 = state_at(a, load, q_pa, x0);
  TrimState s1 = state_at(a, load, q_pa, x1);
  for (int i = 1; i <= kMaxIterations; ++i) {
    if (std::abs(s1.moment_coefficient) <= kMomentTolerance) {
      solve_attitude(a, s1);
      return s1;
    }
    const double slope = (s1.moment_coefficient - s0.moment_coefficient) / (x1 - x0);
    if (!(std::abs(slope) > 0.0) || !std::isfinite(slope)) break;
    const double x2 = x1 - s1.moment_coefficient / slope;
    // At the rounding floor the step vanishes before C_m reaches the tolerance.
    if (std::abs(x2 - x1) <= 4e-16 * std::abs(x1) &&
        std::abs(s1.moment_coefficient) <= kRoundingMoment) {
      solve_attitude(a, s1);
      return s1;
    }
    x0 = x1;
    s0 = s1;
    x1 = x2;
    s1 = state_at(a, load, q_pa, x1);
    if (!std::isfinite(s1.moment_coefficient)) break;
  }
  throw std::domain_error(
      "no lift split between the wings makes the pitching moment about the CG zero (Eq 1): the "
      "CG at x = " +
      format_number(load.x_cg_m) + " m lies where the wings cannot balance it");
}

double downwash_from_front_lift_rad(double downwash_gradient, double front_incidence_rad,
                                    double front_zero_lift_angle_rad) {
  return downwash_gradient * (front_incidence_rad - front_zero_lift_angle_rad);
}

double shaft_power_w(double thrust_per_engine_n, double speed_m_s, double propeller_efficiency) {
  return thrust_per_engine_n * speed_m_s / propeller_efficiency;
}

}  // namespace tandem::trim
