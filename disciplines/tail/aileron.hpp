#pragma once

// Aileron sizing (paper III.C.3, Eq 32-38): strip theory on each wing of the tandem, combined on
// the aircraft's S and b. Lengths in m, areas in m2, angles in rad, rates in rad/s. Spanwise
// stations y from the aircraft's plane of symmetry; b1 and b2 the aileron's inner and outer edge.
namespace tandem::tail {

// One straight-tapered wing as the roll derivatives see it.
struct RollWing {
  double area_m2;                     // S_i
  double span_m;                      // b_i
  double root_chord_m;                // c_r,i
  double taper;                       // lambda_i
  double lift_slope_per_rad;          // CL_alpha,i of the wing (Eq 10)
  double airfoil_lift_slope_per_rad;  // Cl_alpha,i of its aerofoil (Eq 35)
  double airfoil_zero_lift_drag;      // Cd0,i of its aerofoil (Eq 35)
};

// Eq 34: roll control derivative of one wing on its own S_i b_i, per rad of aileron,
// -(CL_alpha tau_a c_r / (S_i b_i)) [y^2/2 + (2/3)((lambda - 1)/b_i) y^3] from b1 to b2. The
// print's limits run from b2 to b1; taken from b1 to b2 the value is negative, the sign of the
// published C_l_delta_a = -0.098 (reference section 1).
[[nodiscard]] double wing_aileron_derivative_per_rad(const RollWing& wing, double effectiveness,
                                                     double inner_edge_y_m, double outer_edge_y_m);

// Eq 35: roll damping of one wing on its own S_i b_i,
// -(Cl_alpha + Cd0) c_r b_i (1 + 3 lambda) / (24 S_i).
[[nodiscard]] double wing_roll_damping(const RollWing& wing);

// Eq 36: an aircraft roll coefficient from each wing's own one,
// C_l = C_l,fwd S_fwd b_fwd / (S b) + C_l,rear S_rear b_rear / (S b) (V_r/V)^2, with S = S_fwd +
// S_rear and b the larger span.
[[nodiscard]] double tandem_roll_coefficient(double front_coefficient, const RollWing& front,
                                             double rear_coefficient, const RollWing& rear,
                                             double rear_velocity_ratio);

// Eq 33: the steady roll rate at full aileron, p = -(2V/b)(C_l_delta_a / C_l_p) delta_a,max, as
// a magnitude (Eq 33 compares it with +-60 deg / 1.3 s).
[[nodiscard]] double steady_roll_rate_rad_s(double speed_m_s, double span_m,
                                            double aileron_derivative_per_rad, double roll_damping,
                                            double max_deflection_rad);

// The roll rate requirement of Eq 33: bank angle over time (60 deg in 1.3 s, paper ref [19]).
[[nodiscard]] double required_roll_rate_rad_s(double bank_angle_rad, double time_s);

// Eq 38: S_a / S_i of an aileron between b1 and b2 on each side of wing i, with chords c_a,r at
// b1 and c_a,t at b2: (c_a,t + c_a,r)/2 * 2 (b2 - b1) / S_i.
[[nodiscard]] double aileron_area_ratio(double root_chord_m, double tip_chord_m,
                                        double inner_edge_y_m, double outer_edge_y_m,
                                        double wing_area_m2);

// The elevon of one side of wing i as the design code draws it for Eq 38 (reference section 5.5
// item 1, `Aileron_Sizing.py`): a trapezoid with the wing's taper over the elevon's own span, from
// its root at the fuselage clearance outward. Its mean chord is the elevon discipline's chord
// (c_e/c-bar) c-bar, so S_e/S_i = c_e b_e / S_i is unchanged; its chord is not a fixed fraction of
// the local wing chord (Wigeon: 28.1 % at y = 0.5 m, 25.9 % at the tip) and not constant.
struct TaperedElevon {
  double inner_edge_y_m;  // y_e1: the fuselage clearance w_clear (0.5 m, III.C.2)
  double span_m;          // b_e, both sides together (Wigeon 0.868 b = 7.12567 m)
  double mean_chord_m;    // c_e = (c_e/c-bar) c-bar (Wigeon 0.25 x 1.265148 = 0.316287 m)
  double taper;           // lambda in (0, 1]: the wing's (0.45)
};

// The elevon's root chord at y_e1, c_e,r = 2 c_e / (1 + lambda) (a trapezoid of mean chord c_e;
// Wigeon 0.436258 m). Throws std::invalid_argument for a chord or span <= 0 or a taper outside
// (0, 1].
[[nodiscard]] double elevon_root_chord_m(const TaperedElevon& elevon);

// The elevon's tip chord at y_e1 + b_e/2, c_e,t = lambda c_e,r (Wigeon 0.196316 m). The design
// code's aileron ends at b2 = 0.99 b/2 with this chord (reference section 5.5 item 2).
[[nodiscard]] double elevon_tip_chord_m(const TaperedElevon& elevon);

// The elevon's chord at y, c_e(y) = c_e,r [1 - 2 (1 - lambda)(y - y_e1) / b_e], for y from its
// root y_e1 to its tip y_e1 + b_e/2 (Wigeon at y = 1.93044 m: 0.33992 m). Throws
// std::invalid_argument for a y off the elevon.
[[nodiscard]] double elevon_chord_at_m(const TaperedElevon& elevon, double y_m);

// Eq 38 with the design code's chords (reference section 5.5 item 2): the aileron is the elevon's
// full chord from y1 = b1 b/2 to y2 = b2 b/2, with root chord c_a,r = c_e(y1) and tip chord
// c_a,t = c_e,t, so S_a / S_i = (c_e,t + c_e(y1))/2 * 2 (y2 - y1) / S_i (Wigeon at b1 = 0.470306,
// b2 = 0.99: 0.115420). Throws std::invalid_argument for y1 off the elevon or y2 < y1.
[[nodiscard]] double tapered_aileron_area_ratio(const TaperedElevon& elevon, double inner_edge_y_m,
                                                double outer_edge_y_m, double wing_area_m2);

}  // namespace tandem::tail
