#pragma once

// Downwash gradient of the front wing at the rear wing of a tandem (paper Eq 6, 7). Lengths in m,
// angles in rad.
namespace tandem::aero {

// The non-dimensional position of the rear wing relative to the front wing (paper III.A):
// r = 2 (x_ac_rear - x_ac_fwd) / b_fwd and m_tv = 2 |v_t| / b_fwd, with v_t = z_rear - z_fwd
// the vertical distance of the aerodynamic centres. Eq 6 depends on m_tv^2 only; the magnitude
// keeps phi of Eq 7 defined for a rear wing below the front wing too.
struct TandemSpacing {
  double r;
  double m_tv;
};

[[nodiscard]] TandemSpacing tandem_spacing(double x_ac_front_m, double x_ac_rear_m,
                                           double z_front_m, double z_rear_m, double front_span_m);

// Sweep factor K_eps_Lambda / K_eps_Lambda=0 of Eq 6 (paper ref [6], Oliviero, TU Delft
// AE3211-II, after Obert): K(L) = (0.1124 + 0.1265 L + 0.1766 L^2)/r^2 + 0.1024/r + 2 with L the
// front wing's quarter-chord sweep in rad. Exactly 1 for an unswept front wing (erratum 7).
[[nodiscard]] double downwash_sweep_factor(double front_sweep_quarter_chord_rad, double r);

// Eq 6 (Torenbeek, with the paper's correction factor eta_eps, 0.5 for the Wigeon):
// d(eps)/d(alpha) = eta_eps K_ratio CL_alpha,fwd / (pi AR_fwd) {r/(r^2 + m^2) 0.4876 /
// sqrt(r^2 + 0.6319 + m^2) + [1 + (r^2/(r^2 + 0.7915 + 5.0734 m^2))^0.3113] [1 - sqrt(m^2/(1 +
// m^2))]}, with m = m_tv.
[[nodiscard]] double wing_downwash_gradient(double front_lift_slope_per_rad,
                                            double front_aspect_ratio, const TandemSpacing& spacing,
                                            double sweep_factor, double correction_factor);

// Angle between the wings of Eq 7: phi = arcsin(m_tv / r) (arcsin of v_t / l_h); pi/2 when the
// vertical separation is the larger.
[[nodiscard]] double wing_separation_angle_rad(const TandemSpacing& spacing);

// Inputs of the propeller term, Eq 7.
struct PropellerDownwashInput {
  double separation_angle_rad;      // phi
  double density_kg_m3;             // rho
  double shaft_power_per_engine_w;  // P_br
  double front_area_m2;             // S_fwd
  double front_lift_coefficient;    // C_L,fwd in cruise
  double wing_distance_m;           // l_h = x_ac_rear - x_ac_fwd
  double weight_n;                  // W
};

// Eq 7 (paper ref [6]): (d(eps)/d(alpha))_p = 6.5 sin(6 phi)^2.5 (rho P_br^2 S_fwd^3 C_L,fwd^3 /
// (l_h^4 W^3))^(1/4), applied only for 0 < phi < 30 deg as the design code does; 0 outside.
[[nodiscard]] double propeller_downwash_gradient(const PropellerDownwashInput& input);

// The two parts of the downwash gradient at the rear wing and their sum.
struct DownwashGradient {
  double wing;
  double propeller;
  double total;
};

[[nodiscard]] DownwashGradient total_downwash_gradient(double wing_part, double propeller_part);

}  // namespace tandem::aero
