#pragma once

#include <optional>

#include "disciplines/dynamics/state_space.hpp"

// Stability and control derivatives of a tandem-wing aircraft in cruise (paper III.D, Eq 39-63,
// Table 4). Stability axes; x from the nose aft, z up; lengths in m, angles in rad. Coefficients
// on the aircraft's S = S_fwd + S_rear (Eq 2), c-bar (Eq 3) and span b (the larger wing span).
namespace tandem::derivatives {

// One wing of the tandem in the cruise condition.
struct Wing {
  double area_m2 = 0;
  double span_m = 0;
  double mac_m = 0;
  double root_chord_m = 0;
  double taper = 0;
  double x_ac_m = 0;
  double z_m = 0;                         // height of its aerodynamic centre
  double lift_slope_per_rad = 0;          // CL_alpha,i (Eq 10)
  double lift_coefficient = 0;            // cruise C_L,i
  double zero_lift_drag = 0;              // wing C_D0,i of the polar
  double oswald = 0;                      // e_i
  double airfoil_lift_slope_per_rad = 0;  // Cl_alpha of its aerofoil (Eq 35)
  double airfoil_zero_lift_drag = 0;      // Cd0 of its aerofoil (Eq 35)
  double dihedral_rad = 0;                // Gamma_w (Eq 58)
  // Eq 58 Z_wf: height of the wing above the fuselage centre line (design-code choice,
  // reference section 4 item 5: z - h_fus/2 for the front wing, +h_fus/2 for the rear one).
  double wing_fuselage_height_m = 0;
  // Reference section 4 item 3: share of the span that damps roll (1 - w_fus/b for a wing that
  // passes through the fuselage, 1 for one on top of it).
  double roll_damping_span_share = 1;
  // Cruise C_T,i of its engines (on q S_i; the rear on (V_r/V)^2 q S_r as Eq 1 writes it), from
  // the trim. Unset: C_T,i = C_D,i, the design code's assumption (reference section 4 item 9).
  std::optional<double> thrust_coefficient = std::nullopt;
  [[nodiscard]] double aspect_ratio() const { return span_m * span_m / area_m2; }
};

// The vertical tail as the derivatives see it (the sized tail, reference section 4 item 10).
struct Tail {
  double area_m2 = 0;             // S_v
  double span_m = 0;              // b_v
  double arm_m = 0;               // l_v = x_ac,v - x_cg
  double height_m = 0;            // z_v: its MAC above the CG
  double lift_slope_per_rad = 0;  // CL_alpha,v (Eq 10 for the tail)
  // Cant of the fins from the vertical: 0 for the paper's centreline fin; a pair of tip fins
  // canted by it has the side-force slope CL_alpha,v cos^2(cant) and the height b_v cos(cant)
  // (docs/equations.md). Only a centreline fin carries a rudder.
  double cant_rad = 0;
  // (V_v/V)^2 of Eq 20, 57, 59, 61 and of the rudder terms of Table 4.
  double dynamic_pressure_ratio = 1;
  double rudder_effectiveness = 0;  // tau_r (Eq 27)
  double rudder_span_ratio = 0;     // b_r / b_v
};

// Elevon and aileron of one wing (Table 4).
struct WingControls {
  double elevon_effectiveness = 0;   // tau_e (Eq 37 at S_e/S_i)
  double elevon_span_ratio = 0;      // b_e / b_i
  double aileron_effectiveness = 0;  // tau_a (Eq 37 at S_a/S_i)
  double aileron_inner_y_m = 0;      // b1
  double aileron_outer_y_m = 0;      // b2
};

struct Controls {
  WingControls front;
  WingControls rear;
};

struct Fuselage {
  double length_m = 0;
  double width_m = 0;
  double height_m = 0;
};

struct CruiseState {
  double mach = 0;
  // Total cruise drag coefficient of the aircraft (reference section 4 item 6: C_X_u = -3 C_D).
  double drag_coefficient = 0;
  double x_cg_m = 0;
  double z_cg_m = 0;
  double downwash_gradient = 0;    // d(eps)/d(alpha) at the rear wing
  double rear_velocity_ratio = 1;  // V_r / V
  double alpha0_rad = 0;
  double flight_path_rad = 0;  // gamma_0
};

struct Aircraft {
  Wing front;
  Wing rear;
  Tail tail;
  Controls controls;
  Fuselage fuselage;
  CruiseState state;
};

// Aircraft S (Eq 2), c-bar (Eq 3) and span b.
struct Reference {
  double area_m2;
  double mac_m;
  double span_m;
};
[[nodiscard]] Reference reference_of(const Aircraft& aircraft);

// Aircraft-level slopes aggregated as Eq 5 does (reference section 4 item 8):
// CL_alpha = CL_a,f S_f/S + CL_a,r (1 - deps) k S_r/S, the same for CD_alpha (Eq 8 per wing).
[[nodiscard]] double aircraft_lift_slope_per_rad(const Aircraft& aircraft);
[[nodiscard]] double aircraft_drag_slope_per_rad(const Aircraft& aircraft);
// Aircraft cruise lift coefficient: sum of C_L,i S_i/S (rear with (V_r/V)^2).
[[nodiscard]] double aircraft_lift_coefficient(const Aircraft& aircraft);

// Eq 43, 44, 45 (velocity), 46, 47, 5 (angle of attack), 51, 52 (pitch rate), 55, 56 (alpha
// rate), and Table 4 (elevator): every symmetric derivative; C_X0 and C_Z0 are left 0 (they
// follow from the weight, Eq 75-76).
[[nodiscard]] dynamics::SymmetricDerivatives symmetric_derivatives(const Aircraft& aircraft);

// Eq 57, Eq 17-20, 58 (sideslip), 59, 35, 60 (roll rate), 61-63 (yaw rate) and Table 4
// (aileron, rudder): every asymmetric derivative.
[[nodiscard]] dynamics::AsymmetricDerivatives asymmetric_derivatives(const Aircraft& aircraft);

}  // namespace tandem::derivatives
