#pragma once

// Longitudinal moment balance of a tandem wing (paper III.A, Eq 1-5 and 9). x from the nose,
// positive aft; z positive up; lengths in m, slopes per rad. Pitching moments positive nose up.
namespace tandem::aero {

// One wing of the tandem as the moment equations see it.
struct TandemWing {
  double area_m2;  // S_i
  double mac_m;    // c-bar_i
  double x_ac_m;   // x of its aerodynamic centre
  double z_ac_m;   // z of its aerodynamic centre
};

// Both wings, the CG height and the velocity ratio V_r/V at the rear wing (1 in the paper).
// Vertical arms of Eq 1: z_cg,fwd = z_cg - z_ac,fwd (front wing below the CG when > 0) and
// z_cg,rear = z_ac,rear - z_cg (rear wing above the CG when > 0), as in reference section 1.
struct TandemGeometry {
  TandemWing front;
  TandemWing rear;
  double z_cg_m;
  double rear_velocity_ratio;
};

// Aircraft reference area and chord: S = S_fwd + S_rear (Eq 2),
// c-bar = s_fwd c-bar_fwd + s_rear c-bar_rear with s_i = S_i / S (Eq 3).
struct ReferenceGeometry {
  double area_m2;
  double mac_m;
};

[[nodiscard]] ReferenceGeometry tandem_reference(const TandemWing& front, const TandemWing& rear);

// z_cg,fwd and z_cg,rear of Eq 1 (see TandemGeometry).
[[nodiscard]] double front_vertical_arm_m(const TandemGeometry& geometry);
[[nodiscard]] double rear_vertical_arm_m(const TandemGeometry& geometry);

// Coefficients of one wing at a flight condition, on its own area S_i.
struct WingCoefficients {
  double lift;          // C_L,i
  double drag;          // C_D,i
  double moment_ac;     // C_m_ac,i
  double thrust = 0.0;  // C_T,i = T_i / (q S_i); 0 drops the thrust terms
};

// Eq 1: C_m about the CG at x_cg_m, on S and c-bar of Eq 2-3.
[[nodiscard]] double pitching_moment_coefficient(const TandemGeometry& geometry, double x_cg_m,
                                                 const WingCoefficients& front,
                                                 const WingCoefficients& rear);

// Lift and drag slopes of one wing (Eq 10 and Eq 8), 1/rad.
struct WingSlopes {
  double lift_per_rad;
  double drag_per_rad;
};

// Eq 5: C_m_alpha about the CG at x_cg_m, 1/rad; the rear wing sees alpha (1 - d(eps)/d(alpha)).
[[nodiscard]] double pitching_moment_slope_per_rad(const TandemGeometry& geometry, double x_cg_m,
                                                   const WingSlopes& front, const WingSlopes& rear,
                                                   double downwash_gradient);

// Eq 9, derived from Eq 5 = 0 (erratum 8: S_rear/S_fwd multiplies both rear terms), with
// k = (V_r/V)^2 (1 - d(eps)/d(alpha)) and sigma = S_rear/S_fwd:
// x_np = (CL_a,f x_f + CD_a,f z_cg,f + (CL_a,r x_r - CD_a,r z_cg,r) sigma k) /
//        (CL_a,f + CL_a,r sigma k).
[[nodiscard]] double neutral_point_x_m(const TandemGeometry& geometry, const WingSlopes& front,
                                       const WingSlopes& rear, double downwash_gradient);

// Eq 4, derived from Eq 1 = 0 (erratum 9: the rear C_m_ac term has the sign opposite to the
// print), with k = (V_r/V)^2 and sigma = S_rear/S_fwd:
// x_lim = (CL_f x_f + (CD_f - CT_f) z_cg,f - Cm_f c_f
//          - k sigma (-CL_r x_r + Cm_r c_r + (CD_r - CT_r) z_cg,r)) / (CL_f + CL_r sigma k).
// The paper drops thrust here (C_T = 0). C_m > 0 for every CG behind x_lim when the wings lift
// (CL_f + CL_r sigma k > 0): the forward CG must lie behind it for pitch-up control.
[[nodiscard]] double controllability_limit_x_m(const TandemGeometry& geometry,
                                               const WingCoefficients& front,
                                               const WingCoefficients& rear);

// Static margin (x_np - x_cg) / c-bar: positive when the CG is ahead of the neutral point.
[[nodiscard]] double static_margin(double neutral_point_x_m, double x_cg_m, double mac_m);

}  // namespace tandem::aero
