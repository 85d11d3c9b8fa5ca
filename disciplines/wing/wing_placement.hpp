#pragma once

#include "disciplines/aero/downwash.hpp"
#include "disciplines/aero/pitching_moment.hpp"
#include "disciplines/aero/planform.hpp"

// Wing placement and sizing of a tandem (paper III.A-B, Eq 1-10, Fig 5-6): the geometry of both
// wings from the total area and S_rear/S_fwd, the cruise neutral point and static margin, and the
// forward CG limit for pitch control at stall. x from the nose, positive aft; z up; SI units,
// angles in rad.
namespace tandem::wing {

// Areas of the two wings at constant total area: S_fwd = S / (1 + sigma), S_rear = sigma S /
// (1 + sigma), sigma = S_rear / S_fwd (Eq 2 with the design variable of III.B).
struct WingAreas {
  double front_m2;
  double rear_m2;
};

[[nodiscard]] WingAreas split_area(double total_area_m2, double area_ratio);

// Lift coefficient of each wing when both carry the weight at the same C_L: W / (q S).
[[nodiscard]] double equal_lift_coefficient(double weight_n, double dynamic_pressure_pa,
                                            double total_area_m2);

// Wing mass scaling with its area (areal mass in kg/m2).
[[nodiscard]] double wing_mass_kg(double area_m2, double areal_mass_kg_m2);

// One wing's description: planform, aerofoil data and position.
struct WingSpec {
  double aspect_ratio;
  double taper;
  double sweep_quarter_chord_rad;
  double airfoil_lift_slope_per_rad;  // Cl_alpha of Eq 10
  double moment_coefficient_ac;       // C_m_ac
  double zero_lift_drag_coefficient;  // wing C_D0
  double oswald_factor;               // e
  double x_ac_m;
  double z_ac_m;
  double cruise_lift_coefficient;    // C_L in cruise, on the wing's own area
  double max_lift_coefficient;       // C_L at stall
  double elevon_delta_cl;            // |Delta C_L| of the elevon at full deflection (Eq 30)
  double cruise_thrust_coefficient;  // C_T = T / (q S_i) in cruise, for Eq 1 only
};

struct WingPlacementInput {
  double total_area_m2;
  double area_ratio;  // S_rear / S_fwd
  WingSpec front;
  WingSpec rear;
  double lift_slope_efficiency;       // eta of Eq 10
  double downwash_correction_factor;  // eta_eps of Eq 6
  double rear_velocity_ratio;         // V_r / V
  double shaft_power_per_engine_w;    // P_br of Eq 7, cruise
  double density_kg_m3;               // cruise
  double mach;                        // cruise
  double weight_n;                    // W of Eq 7
  double z_cg_m;
  double x_cg_aft_m;  // Eq 5 and the static margin are evaluated here
};

// What one wing contributes.
struct WingResult {
  aero::Planform planform;
  double lift_slope_per_rad;  // Eq 10
  double drag_slope_per_rad;  // Eq 8, at the cruise C_L
  double cruise_drag_coefficient;
  double cruise_induced_drag_coefficient;
  double stall_lift_coefficient;  // C_L at stall with the elevon fully deflected (Eq 30)
  double stall_drag_coefficient;
};

struct WingPlacementResult {
  WingResult front;
  WingResult rear;
  aero::ReferenceGeometry reference;  // S and c-bar, Eq 2-3
  aero::TandemSpacing spacing;        // r, m_tv
  double separation_angle_rad;        // phi of Eq 7
  aero::DownwashGradient downwash;    // Eq 6 + Eq 7
  double cm_alpha_aft_cg_per_rad;     // Eq 5 at the aft CG
  double neutral_point_x_m;           // Eq 9
  double static_margin_aft_cg;        // (x_np - x_cg,aft) / c-bar
  double cg_limit_fwd_x_m;            // Eq 4 at stall, full elevons, thrust dropped
  double cruise_cm_aft_cg;            // Eq 1 at the aft CG in cruise, with thrust terms
  // Of the wing pair on S and the free-stream q (the rear wing's weighted by (V_r/V)^2).
  double cruise_induced_drag_coefficient;
  double cruise_drag_coefficient;  // C_D0 + induced
  // Denominators of Eq 9 and Eq 4: the neutral point (the limit) exists only when > 0.
  double neutral_point_lift_sum_per_rad;
  double stall_lift_sum;
};

// The whole analysis of one design point. At stall the front elevon raises the front wing's C_L
// by its Delta C_L and the rear elevon lowers the rear wing's (paper III.C.2: the pitch-up
// control the forward CG limit needs); the drag follows the parabolic polar.
// Preconditions: x_ac_rear > x_ac_fwd, positive areas and aspect ratios, mach in [0, 1).
[[nodiscard]] WingPlacementResult analyse_wing_placement(const WingPlacementInput& input);

}  // namespace tandem::wing
