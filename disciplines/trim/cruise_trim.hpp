#pragma once

#include "disciplines/trim/drag_polar.hpp"

// Steady level cruise trim of a tandem wing (issue 15; reference section 5.4): three equations,
//   lift equals weight:  q (S_f C_L,f + (V_r/V)^2 S_r C_L,r) = W,
//   moment about the CG: Eq 1 = 0 with each wing's drag and thrust arm,
//   thrust equals drag:  T = q S C_D,
// in three unknowns, the angle of attack, the elevon deflection and the thrust. Lift and moment
// fix each wing's C_L (with the thrust and drag that follow from them); the lift curves of the
// two wings then give alpha and the elevon. x from the nose aft, z up, angles in rad.
namespace tandem::trim {

// One wing as the trim sees it.
struct TrimWing {
  double area_m2;
  double mac_m;
  double x_ac_m;
  double z_ac_m;
  double lift_slope_per_rad;     // CL_alpha,i (Eq 10)
  double zero_lift_angle_rad;    // alpha_0L,i of its section (NACA 44017: about -3 deg)
  double incidence_rad;          // i_i against the fuselage reference line
  double moment_coefficient_ac;  // C_m_ac,i
  double elevon_lift_per_rad;    // C_L_delta_e,i (Eq 31)
};

// The elevon sense: delta_e > 0 pitches nose up, the front elevon trailing edge down (raising
// the front lift) and the rear one up by the same angle (lowering the rear lift), as the
// (-1)^i of paper Table 4.
struct TrimAircraft {
  TrimWing front;
  TrimWing rear;
  double rear_velocity_ratio;      // V_r / V
  double downwash_gradient;        // d(eps)/d(alpha) at the rear wing (Eq 6 + 7)
  double downwash_zero_alpha_rad;  // eps_0: eps = eps_0 + d(eps)/d(alpha) alpha
  double front_thrust_share;       // T_fwd / T
  DragPolar polar;
};

// A loading state: its weight and CG.
struct TrimLoad {
  double weight_n;
  double x_cg_m;
  double z_cg_m;
};

struct TrimState {
  double front_lift_coefficient;
  double rear_lift_coefficient;
  double lift_coefficient;        // aircraft, on S and q
  double front_drag_coefficient;  // each wing's own polar, on S_i
  double rear_drag_coefficient;
  double drag_coefficient;  // aircraft, on S and q
  double thrust_n;
  double front_thrust_coefficient;  // T_fwd / (q S_f)
  double rear_thrust_coefficient;   // T_rear / ((V_r/V)^2 q S_r), as Eq 1 writes it
  double alpha_rad;
  double elevon_rad;
  double moment_coefficient;  // Eq 1 at the trim: the residual, |C_m| <= 1e-12
};

// Throws std::domain_error when no trim exists: the wings give no lift, the elevons no moment,
// the moment equation has no root near the equal-lift state, or the drag polar's table is left.
[[nodiscard]] TrimState trim_cruise(const TrimAircraft& aircraft, const TrimLoad& load,
                                    double dynamic_pressure_pa);

// eps_0 when the downwash follows the front wing's lift: d(eps)/d(alpha) (i_f - alpha_0L,f).
[[nodiscard]] double downwash_from_front_lift_rad(double downwash_gradient,
                                                  double front_incidence_rad,
                                                  double front_zero_lift_angle_rad);

// Shaft power per engine for a thrust per engine at speed V with propeller efficiency eta_p:
// P = T V / eta_p (the P_br of Eq 7).
[[nodiscard]] double shaft_power_w(double thrust_per_engine_n, double speed_m_s,
                                   double propeller_efficiency);

}  // namespace tandem::trim
