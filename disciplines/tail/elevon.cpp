#include "disciplines/tail/elevon.hpp"

#include "disciplines/aero/drag.hpp"

namespace tandem::tail {

double elevon_span_ratio(double wing_span_m, const ElevonLayout& layout) {
  return (layout.outer_edge_fraction * wing_span_m - 2.0 * layout.fuselage_clearance_m) /
         wing_span_m;
}

double elevon_area_ratio(double elevon_chord_m, double span_ratio, double wing_span_m,
                         double wing_area_m2) {
  return elevon_chord_m * span_ratio * wing_span_m / wing_area_m2;
}

double elevon_lift_derivative_per_rad(double effectiveness, double span_ratio,
                                      double lift_slope_per_rad) {
  return effectiveness * span_ratio * lift_slope_per_rad;
}

double elevon_lift_change(double lift_derivative_per_rad, double max_deflection_rad) {
  return lift_derivative_per_rad * max_deflection_rad;
}

namespace {

aero::WingCoefficients at_stall(const StallWing& wing, double lift_coefficient) {
  return {.lift = lift_coefficient,
          .drag = aero::wing_drag_coefficient(wing.zero_lift_drag, lift_coefficient,
                                              wing.aspect_ratio, wing.oswald_factor),
          .moment_ac = wing.moment_ac};
}

}  // namespace

double stall_pitch_moment(const aero::TandemGeometry& geometry, double x_cg_m,
                          const StallWing& front, const StallWing& rear, double front_lift_change,
                          double rear_lift_change) {
  return aero::pitching_moment_coefficient(
      geometry, x_cg_m, at_stall(front, front.max_lift_coefficient + front_lift_change),
      at_stall(rear, rear.max_lift_coefficient - rear_lift_change));
}

}  // namespace tandem::tail
