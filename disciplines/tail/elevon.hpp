#pragma once

#include "disciplines/aero/pitching_moment.hpp"

// Elevon sizing (paper III.C.2, Eq 29-31 with Eq 37 and Eq 1). An elevon runs on each side of a
// wing from the fuselage clearance to a fraction of the half span, with a chord that is a fixed
// fraction of the wing's MAC (reference section 1: S_e/S_i = (c_e/c-bar)(b_e/b) c-bar b / S_i).
// Lengths in m, areas in m2, angles in rad.
namespace tandem::tail {

struct ElevonLayout {
  double outer_edge_fraction;   // outer edge over the half span: 0.99 (III.C.2)
  double fuselage_clearance_m;  // inner edge from the plane of symmetry: 0.5 m (III.C.2)
};

// b_e / b_i = (f_o b_i - 2 w_clear) / b_i, both sides together: 0.868 for the Wigeon.
[[nodiscard]] double elevon_span_ratio(double wing_span_m, const ElevonLayout& layout);

// S_e / S_i = c_e (b_e / b_i) b_i / S_i with the elevon chord c_e = (c_e / c-bar) c-bar.
[[nodiscard]] double elevon_area_ratio(double elevon_chord_m, double span_ratio, double wing_span_m,
                                       double wing_area_m2);

// Eq 31: C_L_delta_e,i = tau_e (b_e / b_i) CL_alpha,i, per rad, tau_e from Eq 37 at S_e / S_i.
[[nodiscard]] double elevon_lift_derivative_per_rad(double effectiveness, double span_ratio,
                                                    double lift_slope_per_rad);

// Eq 30: the largest change of a wing's C_L, C_L_delta_e,i delta_e,max (a magnitude).
[[nodiscard]] double elevon_lift_change(double lift_derivative_per_rad, double max_deflection_rad);

// A wing at stall as Eq 1 sees it.
struct StallWing {
  double max_lift_coefficient;  // C_L,max without elevon deflection
  double zero_lift_drag;        // C_D0 of the wing
  double aspect_ratio;
  double oswald_factor;
  double moment_ac;  // C_m_ac
};

// Eq 1 at stall with full elevon and thrust neglected (III.A): the front wing at C_L,max +
// dC_L,fwd, the rear wing at C_L,max - dC_L,rear (III.C.2: the front elevon raises C_L,fwd, the
// rear one lowers C_L,rear), each with the drag of its parabolic polar at that C_L. Positive
// nose up: the aircraft can trim and still pitch up when > 0.
[[nodiscard]] double stall_pitch_moment(const aero::TandemGeometry& geometry, double x_cg_m,
                                        const StallWing& front, const StallWing& rear,
                                        double front_lift_change, double rear_lift_change);

}  // namespace tandem::tail
