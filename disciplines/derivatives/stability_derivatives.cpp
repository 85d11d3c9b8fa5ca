#include "disciplines/derivatives/stability_derivatives.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "disciplines/aero/drag.hpp"
#include "disciplines/aero/pitching_moment.hpp"
#include "disciplines/tail/aileron.hpp"
#include "disciplines/tail/vertical_tail.hpp"

namespace tandem::derivatives {

namespace {

// (V_r/V)^2, the rear wing's dynamic-pressure ratio.
double rear_factor(const Aircraft& a) {
  return a.state.rear_velocity_ratio * a.state.rear_velocity_ratio;
}

aero::TandemGeometry moment_geometry(const Aircraft& a) {
  return {.front = {a.front.area_m2, a.front.mac_m, a.front.x_ac_m, a.front.z_m},
          .rear = {a.rear.area_m2, a.rear.mac_m, a.rear.x_ac_m, a.rear.z_m},
          .z_cg_m = a.state.z_cg_m,
          .rear_velocity_ratio = a.state.rear_velocity_ratio};
}

double drag_slope(const Wing& w) {
  return aero::drag_slope_per_rad(w.lift_slope_per_rad, w.lift_coefficient, w.aspect_ratio(),
                                  w.oswald);  // Eq 8
}

double wing_drag(const Wing& w) {
  return aero::wing_drag_coefficient(w.zero_lift_drag, w.lift_coefficient, w.aspect_ratio(),
                                     w.oswald);
}

tail::RollWing roll_wing(const Wing& w) {
  return {.area_m2 = w.area_m2,
          .span_m = w.span_m,
          .root_chord_m = w.root_chord_m,
          .taper = w.taper,
          .lift_slope_per_rad = w.lift_slope_per_rad,
          .airfoil_lift_slope_per_rad = w.airfoil_lift_slope_per_rad,
          .airfoil_zero_lift_drag = w.airfoil_zero_lift_drag};
}

// S_i b_i / (S b): the share of a wing in a lateral coefficient (Eq 36, 58, 60, 62, 63).
double lateral_share(const Wing& w, const Reference& r) {
  return w.area_m2 * w.span_m / (r.area_m2 * r.span_m);
}

// Compressibility: C_L_M = M / (1 - M^2) C_L (Prandtl-Glauert, Caughey), so M C_L_M =
// M^2 / (1 - M^2) C_L.
double mach_lift_factor(double mach) { return mach * mach / (1.0 - mach * mach); }

// The fins' side-force slope, CL_alpha,v cos^2(cant) (CL_alpha,v for a centreline fin).
double side_force_slope(const Tail& t) {
  return tail::canted_side_force_slope_per_rad(t.lift_slope_per_rad, t.cant_rad);
}

// The fins' height above their root, b_v cos(cant): the arm of the side load in roll (Eq 59).
double projected_span(const Tail& t) { return t.span_m * std::cos(t.cant_rad); }

// The tail's side-force slope with its dynamic pressure: CL_alpha,v cos^2(cant) (V_v/V)^2.
double tail_slope(const Tail& t) { return side_force_slope(t) * t.dynamic_pressure_ratio; }

}  // namespace

Reference reference_of(const Aircraft& a) {
  const auto r = aero::tandem_reference(moment_geometry(a).front, moment_geometry(a).rear);
  return {r.area_m2, r.mac_m, std::max(a.front.span_m, a.rear.span_m)};
}

double aircraft_lift_slope_per_rad(const Aircraft& a) {
  const Reference r = reference_of(a);
  return a.front.lift_slope_per_rad * a.front.area_m2 / r.area_m2 +
         a.rear.lift_slope_per_rad * (1.0 - a.state.downwash_gradient) * rear_factor(a) *
             a.rear.area_m2 / r.area_m2;
}

double aircraft_drag_slope_per_rad(const Aircraft& a) {
  const Reference r = reference_of(a);
  return drag_slope(a.front) * a.front.area_m2 / r.area_m2 +
         drag_slope(a.rear) * (1.0 - a.state.downwash_gradient) * rear_factor(a) * a.rear.area_m2 /
             r.area_m2;
}

double aircraft_lift_coefficient(const Aircraft& a) {
  const Reference r = reference_of(a);
  return a.front.lift_coefficient * a.front.area_m2 / r.area_m2 +
         a.rear.lift_coefficient * rear_factor(a) * a.rear.area_m2 / r.area_m2;
}

dynamics::SymmetricDerivatives symmetric_derivatives(const Aircraft& a) {
  const Reference r = reference_of(a);
  const double k = rear_factor(a);
  const double c = r.mac_m;
  const double s_f = a.front.area_m2 / r.area_m2;
  const double s_r = a.rear.area_m2 / r.area_m2;
  const double arm_f = a.state.x_cg_m - a.front.x_ac_m;  // x_cg - x_ac,fwd
  const double arm_r = a.rear.x_ac_m - a.state.x_cg_m;   // x_ac,rear - x_cg
  const double z_f = a.state.z_cg_m - a.front.z_m;       // z_cg,fwd of Eq 1
  const double z_r = a.rear.z_m - a.state.z_cg_m;        // z_cg,rear of Eq 1
  const double cl = aircraft_lift_coefficient(a);
  const double cl_alpha = aircraft_lift_slope_per_rad(a);
  const double cd_alpha = aircraft_drag_slope_per_rad(a);
  const double alpha0 = a.state.alpha0_rad;
  const double m_factor = mach_lift_factor(a.state.mach);
  const double deps = a.state.downwash_gradient;
  const double l_w = a.rear.x_ac_m - a.front.x_ac_m;  // Eq 53

  dynamics::SymmetricDerivatives d;
  // Eq 43 with C_D_M = 0 (incompressible drag) and C_D the total cruise drag (section 4 item 6).
  d.CXu = m_factor * cl * alpha0 - 3.0 * a.state.drag_coefficient -
          3.0 * cl * std::tan(a.state.flight_path_rad);
  // Eq 44 with C_D_M = 0.
  d.CZu = -m_factor * cl;
  // Eq 45: C_T_u,i = -3 C_T,i at constant power (T V constant, so C_T ~ V^-3), with the trim's
  // C_T,i, or C_D,i where none is given (section 4 item 9).
  const double ct_u_f = -3.0 * a.front.thrust_coefficient.value_or(wing_drag(a.front));
  const double ct_u_r = -3.0 * a.rear.thrust_coefficient.value_or(wing_drag(a.rear));
  d.Cmu = m_factor * (a.front.lift_coefficient * arm_f * s_f / c -
                      a.rear.lift_coefficient * arm_r * s_r / c * k) +
          ct_u_f * z_f * s_f / c - ct_u_r * z_r * s_r / c * k;
  // Eq 46 (C_T_alpha = 0) and Eq 47 with the aircraft slopes of section 4 item 8.
  d.CXa = cl_alpha * alpha0 + cl - cd_alpha;
  d.CZa = -cl_alpha - cd_alpha * alpha0 - a.state.drag_coefficient;
  // Eq 5.
  d.Cma = aero::pitching_moment_slope_per_rad(
      moment_geometry(a), a.state.x_cg_m, {a.front.lift_slope_per_rad, drag_slope(a.front)},
      {a.rear.lift_slope_per_rad, drag_slope(a.rear)}, deps);
  // Eq 51 and 52 (C_X_q = 0).
  d.CXq = 0.0;
  d.CZq = a.front.lift_slope_per_rad * arm_f / c * s_f -
          a.rear.lift_slope_per_rad * arm_r / c * s_r * k;
  d.Cmq = -(a.front.lift_slope_per_rad * s_f * arm_f * arm_f / (c * c) +
            a.rear.lift_slope_per_rad * s_r * arm_r * arm_r / (c * c) * k);
  // Eq 55 and 56 (C_X_alphadot = 0).
  d.CXadot = 0.0;
  d.CZadot = -a.rear.lift_slope_per_rad * s_r * k * deps * l_w / c;
  d.Cmadot = -a.rear.lift_slope_per_rad * s_r * k * deps * l_w * arm_r / (c * c);
  // Table 4: C_X_de = 0; the front elevon raises lift, the rear one lowers it ((-1)^i).
  const double elevon_f =
      a.controls.front.elevon_effectiveness * a.controls.front.elevon_span_ratio;
  const double elevon_r = a.controls.rear.elevon_effectiveness * a.controls.rear.elevon_span_ratio;
  d.CXde = 0.0;
  d.CZde =
      -elevon_f * s_f * a.front.lift_slope_per_rad + elevon_r * s_r * a.rear.lift_slope_per_rad * k;
  // Table 4 prints C_m_de without the rear (V_r/V)^2 that its C_Z_de has; we apply it to both
  // (no difference at V_r/V = 1).
  d.Cmde = -(elevon_f * s_f * a.front.lift_slope_per_rad * std::abs(arm_f) / c +
             elevon_r * s_r * a.rear.lift_slope_per_rad * std::abs(arm_r) / c * k);
  return d;
}

dynamics::AsymmetricDerivatives asymmetric_derivatives(const Aircraft& a) {
  const Reference r = reference_of(a);
  const tail::LateralReference lateral{r.area_m2, r.span_m};
  const double k = rear_factor(a);
  const Tail& t = a.tail;
  const double b = r.span_m;
  const double share_f = lateral_share(a.front, r);
  const double share_r = lateral_share(a.rear, r) * k;
  const double cl = aircraft_lift_coefficient(a);

  dynamics::AsymmetricDerivatives d;
  // Eq 57: side force of the tail, with C_Y_v_alpha = -CL_alpha,v (sidewash 0), cos^2(cant) for
  // tip fins.
  d.CYb = -tail_slope(t) * t.area_m2 / r.area_m2;
  // Eq 17 (each wing), 18-19 (fuselage, erratum 2) and 20 (tail).
  d.Cnb =
      tail::wing_yaw_stiffness_per_rad(a.front.lift_coefficient, a.front.area_m2, a.front.span_m,
                                       lateral) +
      tail::wing_yaw_stiffness_per_rad(a.rear.lift_coefficient, a.rear.area_m2, a.rear.span_m,
                                       lateral) +
      tail::fuselage_yaw_stiffness_per_rad(
          tail::fuselage_effective_volume_m3(a.fuselage.length_m, a.fuselage.width_m), lateral) +
      tail_slope(t) * t.area_m2 * t.arm_m / (r.area_m2 * b);
  // Eq 58: dihedral and wing-fuselage terms of each wing, and the tail above the CG.
  const auto wing_roll_stiffness = [&](const Wing& w) {
    const double dihedral = -w.lift_slope_per_rad * w.dihedral_rad / 4.0 * (2.0 / 3.0) *
                            (1.0 + 2.0 * w.taper) / (1.0 + w.taper);
    const double fuselage = -1.2 * std::sqrt(w.aspect_ratio()) * w.wing_fuselage_height_m *
                            (a.fuselage.length_m + a.fuselage.width_m) / (w.span_m * w.span_m);
    return dihedral + fuselage;
  };
  d.Clb = wing_roll_stiffness(a.front) * share_f + wing_roll_stiffness(a.rear) * share_r +
          d.CYb * t.height_m / b;
  d.CYbdot = 0.0;
  d.Cnbdot = 0.0;
  // Eq 59: elliptical side-force distribution on the tail (of a canted fin: its height and its
  // side-force slope).
  d.CYp = -8.0 / (3.0 * std::numbers::pi) * t.dynamic_pressure_ratio * projected_span(t) *
          t.area_m2 / (b * r.area_m2) * side_force_slope(t);
  // Eq 35 per wing, combined by Eq 36; the front wing counts its exposed span only (section 4
  // item 3).
  d.Clp = tail::tandem_roll_coefficient(
      tail::wing_roll_damping(roll_wing(a.front)) * a.front.roll_damping_span_share,
      roll_wing(a.front),
      tail::wing_roll_damping(roll_wing(a.rear)) * a.rear.roll_damping_span_share,
      roll_wing(a.rear), a.state.rear_velocity_ratio);
  // Eq 60 with both wing terms (the design code dropped the rear one, section 4 item 2).
  d.Cnp = -t.arm_m / b * d.CYp -
          (a.front.lift_coefficient * share_f + a.rear.lift_coefficient * share_r) / 8.0;
  // Eq 61-63 (the wing drag C_D,i = C_D0,i + C_L,i^2 / (pi A e) in Eq 63).
  d.CYr = 2.0 * tail_slope(t) * t.area_m2 * t.arm_m / (r.area_m2 * b);
  d.Clr = t.height_m / b * d.CYr +
          (a.front.lift_coefficient * share_f + a.rear.lift_coefficient * share_r) / 4.0;
  d.Cnr = -t.arm_m / b * d.CYr - (wing_drag(a.front) * share_f + wing_drag(a.rear) * share_r) / 4.0;
  // Table 4, aileron: C_Y_da = 0; Eq 34 per wing combined by Eq 36; C_n_da = -0.2 C_L C_l_da.
  d.CYda = 0.0;
  const auto aileron = [](const Wing& w, const WingControls& c) {
    return tail::wing_aileron_derivative_per_rad(roll_wing(w), c.aileron_effectiveness,
                                                 c.aileron_inner_y_m, c.aileron_outer_y_m);
  };
  d.Clda = tail::tandem_roll_coefficient(aileron(a.front, a.controls.front), roll_wing(a.front),
                                         aileron(a.rear, a.controls.rear), roll_wing(a.rear),
                                         a.state.rear_velocity_ratio);
  d.Cnda = -0.2 * cl * d.Clda;
  // Table 4, rudder, on S (the design code used S_v/b_v here: section 4 item 1), with the tail's
  // dynamic pressure as in Eq 57-61.
  const double rudder = tail_slope(t) * t.rudder_effectiveness * t.rudder_span_ratio;
  d.CYdr = rudder * t.area_m2 / r.area_m2;
  d.Cldr = t.height_m / b * d.CYdr;
  d.Cndr = tail::rudder_control_derivative_per_rad(
      tail_slope(t), t.area_m2 * t.arm_m, t.rudder_effectiveness, t.rudder_span_ratio, lateral);
  return d;
}

}  // namespace tandem::derivatives
