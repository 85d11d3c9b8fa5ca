#pragma once

#include <span>

#include "disciplines/aero/planform.hpp"

// Vertical tail and rudder sizing (paper III.C.1, Eq 11-28). x from the nose, positive aft;
// lengths in m, areas in m2, angles in rad, yaw moments in N m, yaw derivatives per rad of
// sideslip (or of rudder deflection).
namespace tandem::tail {

// The tip of one half of a wing, where a tip fin stands: the y of the tip, the x of its leading
// edge and its z. The quarter-chord line runs through the aerodynamic centre (the quarter chord of
// the MAC, at y_MAC), so x_LE,tip = x_ac + (b/2 - y_MAC) tan L_c/4 - c_t/4, and
// z_tip = z + b/2 tan(dihedral), z up (our extension for tip fins).
struct WingTip {
  double y_m;
  double leading_edge_x_m;
  double z_m;
};
[[nodiscard]] WingTip wing_tip(const aero::Planform& wing, double x_ac_m, double z_m,
                               double dihedral_rad);

// Planform parameters of the vertical tail. It is a half wing (erratum 12): AR_v = b_v^2 / S_v.
struct VerticalTailShape {
  double aspect_ratio;             // AR_v
  double taper;                    // lambda_v = c_t / c_r
  double sweep_trailing_edge_rad;  // Lambda_v,TE
  // Taper used to convert the trailing-edge sweep to other chord lines: lambda_v. The 2021 design
  // code used the wing's taper (0.45) here, a slip (reference section 4 item 7).
  double sweep_conversion_taper;
};

// The chord whose quarter Eq 14 adds: the MAC as printed, or the mean chord (c_r + c_t) / 2 the
// design code took (reference section 4 item 7).
enum class ArmChord { mac, mean_chord };

// Where a fin's root chord sits. A centreline fin on the fuselage has its root trailing edge at
// the fuselage end (Eq 14); a tip fin (a winglet) has its root leading edge at the leading edge
// of the wing tip it stands on (our extension, docs/equations.md).
enum class RootEdge { trailing, leading };
struct FinRoot {
  RootEdge edge;
  double x_m;  // x of that edge of the root chord
};

struct VerticalTailGeometry {
  double area_m2;
  double span_m;        // b_v = sqrt(AR_v S_v)
  double root_chord_m;  // Eq 13
  double tip_chord_m;
  double mac_m;                   // Eq 12
  double y_mac_m;                 // height of the MAC above the root chord, b_v/3 (1+2l)/(1+l)
  double sweep_leading_edge_rad;  // from the trailing-edge sweep
  double sweep_half_chord_rad;    // enters the lift slope, Eq 10
  double x_lemac_m;               // Eq 16: X_LEMAC behind the root leading edge
  double x_ac_m;                  // Eq 14 with erratum 11: x of the aerodynamic centre
};

// Sweep of the tail's chord line at `chord_fraction` (0 leading edge, 0.5 half chord) from its
// trailing-edge sweep, with the half-wing conversion of erratum 12:
// tan L_n = tan L_TE - (2/AR_v)(n - 1)(1 - l)/(1 + l).
[[nodiscard]] double vertical_tail_sweep_rad(const VerticalTailShape& shape, double chord_fraction);

// Eq 12-16 with errata 11 and 12, for one fin of `area_m2` > 0: the fin is one half of a
// symmetric trapezoidal wing of area 2 S_v and aspect ratio 2 AR_v, and its aerodynamic centre
// lies X_LEMAC + 0.25 c behind its root leading edge, c the MAC or the mean chord. With the root
// trailing edge at the fuselage end that is Eq 14, x_ac = l_fus - c_r + X_LEMAC + 0.25 c.
[[nodiscard]] VerticalTailGeometry vertical_tail_geometry(double area_m2,
                                                          const VerticalTailShape& shape,
                                                          FinRoot root, ArmChord arm_chord);

// The side-force slope of a fin canted by `cant_rad` from the vertical, per rad of sideslip:
// CL_alpha_v cos^2(cant). A sideslip beta meets the fin's plane at beta cos(cant), and of the
// normal force that makes, cos(cant) is side force (our extension for tip fins; 0 cant is the
// paper's fin, Eq 20 and 57).
[[nodiscard]] double canted_side_force_slope_per_rad(double lift_slope_per_rad, double cant_rad);

// Eq 10 for the tail (AR_v, half-chord sweep, Mach) with its aerofoil lift slope: 2 pi for a
// thin symmetric section, as the design code (reference section 4 item 4): 1.86590 /rad for the
// Wigeon. CL_alpha_v, per rad, is also -C_Y_v_alpha of Eq 20.
[[nodiscard]] double vertical_tail_lift_slope_per_rad(const VerticalTailShape& shape,
                                                      double airfoil_lift_slope_per_rad,
                                                      double mach, double efficiency);

// The reference values of the lateral coefficients: S (Eq 2) and the aircraft span b.
struct LateralReference {
  double area_m2;
  double span_m;
};

// Eq 17: C_n_beta of one unswept wing, C_L^2 / (4 pi AR_w) S_w b_w / (S b), AR_w = b_w^2 / S_w,
// with C_L its cruise lift coefficient.
[[nodiscard]] double wing_yaw_stiffness_per_rad(double cruise_lift_coefficient, double area_m2,
                                                double span_m, const LateralReference& reference);

// Eq 19 with erratum 2: nu = integral of pi/4 w(x)^2 over the length for an elliptical width
// w(x) = (w_max/2) sqrt(1 - ((x - l/2)/(l/2))^2), which is pi w_max^2 l / 24, in m3.
[[nodiscard]] double fuselage_effective_volume_m3(double length_m, double max_width_m);

// Eq 18: C_n_beta of the fuselage, -2 nu / (S b): -0.02252 for the Wigeon.
[[nodiscard]] double fuselage_yaw_stiffness_per_rad(double effective_volume_m3,
                                                    const LateralReference& reference);

// Flow at the tail in Eq 20: sidewash gradient d(sigma)/d(beta) (0 in the paper) and V_v / V
// (1 in the paper).
struct TailFlow {
  double sidewash_gradient;
  double velocity_ratio;
};

// Eq 20 per m3 of tail volume S_v l_v: CL_alpha_v (1 - d(sigma)/d(beta)) (V_v/V)^2 / (S b).
[[nodiscard]] double tail_yaw_stiffness_per_volume(double tail_lift_slope_per_rad,
                                                   const TailFlow& flow,
                                                   const LateralReference& reference);

// Eq 21 as the tail volume S_v l_v that brings C_n_beta to `target_per_rad`, given the sum of
// the wing (Eq 17) and fuselage (Eq 18) contributions; negative when they already exceed it.
[[nodiscard]] double stability_tail_volume_m3(double target_per_rad,
                                              double wings_and_fuselage_per_rad,
                                              double tail_yaw_stiffness_per_volume);

// Eq 23: N_E = n_w sum_i T y_i, the yaw moment of the thrust T per engine of the working side,
// with the engines at lateral arms y_i on each of n_w wings (2 for the tandem: Eq 23's factor 2).
[[nodiscard]] double engine_out_yaw_moment_n_m(std::span<const double> engine_y_m,
                                               double thrust_per_engine_n, double wings);

// Eq 23 on a rotor layout: N_E = T sum_{y_i > 0} y_i, every starboard rotor of every wing out and
// the port ones at thrust T (the same moment, mirrored, for the port side out). Rotors on the
// plane of symmetry give no arm.
[[nodiscard]] double one_side_out_yaw_moment_n_m(std::span<const double> rotor_y_m,
                                                 double thrust_per_engine_n);

// Eq 22 (missing in the text, erratum 3) with Eq 24: N_a = N_E + N_D, N_D = k_D N_E (k_D = 0.25
// for variable-pitch propellers).
[[nodiscard]] double asymmetric_yaw_moment_n_m(double engine_yaw_moment_n_m,
                                               double drag_moment_factor);

// Rudder design variables (Table 2).
struct RudderDesign {
  double span_ratio;   // b_r / b_v
  double chord_ratio;  // c_r / c_v
  double max_deflection_rad;
};

// Eq 26: C_n_delta_r = -CL_alpha_v S_v l_v / (S b) tau_r b_r / b_v, per rad of rudder.
[[nodiscard]] double rudder_control_derivative_per_rad(double tail_lift_slope_per_rad,
                                                       double tail_volume_m3,
                                                       double rudder_effectiveness,
                                                       double span_ratio,
                                                       const LateralReference& reference);

// Eq 25-28: the yaw moment the rudder holds at full deflection per m3 of tail volume,
// q_MC CL_alpha_v tau_r (b_r/b_v) delta_r,max, in N m per m3. Eq 28 is N_a divided by it.
[[nodiscard]] double rudder_yaw_moment_per_volume(double dynamic_pressure_pa,
                                                  double tail_lift_slope_per_rad,
                                                  double rudder_effectiveness,
                                                  const RudderDesign& rudder);

// Eq 11: the class-I tail area V_v S b / l_v.
[[nodiscard]] double class_one_area_m2(double volume_coefficient, const LateralReference& reference,
                                       double arm_m);

// A tail area found for a required tail volume S_v l_v.
struct SizedTail {
  double area_m2;
  double arm_m;      // l_v used
  double volume_m3;  // area_m2 * arm_m, >= the required volume when `meets`
  bool meets;
};

// Eq 21 or 28 at a given arm (the class-I refinement the paper describes): S_v = volume / l_v,
// 0 for a requirement that needs no tail (volume <= 0).
[[nodiscard]] SizedTail area_at_fixed_arm(double required_volume_m3, double arm_m);

// Where a tail of some area sits: its shape, its root and the CG it is sized about.
struct TailPlacement {
  VerticalTailShape shape;
  FinRoot root;
  double x_cg_m;
  ArmChord arm_chord;
};

// Eq 21 or 28 with the arm of the tail being sized, l_v(S_v) = x_ac(S_v) - x_cg (Eq 14): the
// smallest S_v with S_v l_v(S_v) >= the required volume, a 1-D fixed point solved by bisection.
// When the tail's chords, growing with sqrt(S_v), move its aerodynamic centre forward (a root
// trailing edge at the fuselage end), the volume has a maximum; a requirement beyond it cannot be
// met and gives the tail of largest volume with meets = false. Area 0 for a volume <= 0.
// Requires x_cg < root.x_m. For a pair of tip fins, S_v is the area of one fin.
[[nodiscard]] SizedTail area_with_own_arm(double required_volume_m3,
                                          const TailPlacement& placement);

}  // namespace tandem::tail
