#include "disciplines/tail/vertical_tail.hpp"

#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include "disciplines/aero/lift_slope.hpp"
#include "disciplines/aero/planform.hpp"
#include "disciplines/tail/requirement_search.hpp"

namespace tandem::tail {

WingTip wing_tip(const aero::Planform& wing, double x_ac_m, double z_m, double dihedral_rad) {
  const double half_span_m = 0.5 * wing.span_m;
  return {.y_m = half_span_m,
          .leading_edge_x_m =
              x_ac_m + (half_span_m - wing.y_mac_m) * std::tan(wing.sweep_quarter_chord_rad) -
              0.25 * wing.tip_chord_m,
          .z_m = z_m + half_span_m * std::tan(dihedral_rad)};
}

double vertical_tail_sweep_rad(const VerticalTailShape& shape, double chord_fraction) {
  // A half wing of aspect ratio AR_v converts like a full wing of aspect ratio 2 AR_v.
  return aero::sweep_at_rad(shape.sweep_trailing_edge_rad, 1.0, chord_fraction,
                            2.0 * shape.aspect_ratio, shape.sweep_conversion_taper);
}

namespace {

// The angles of a fin shape, which do not depend on its area (Eq 12-16 try many areas of one
// shape in area_with_own_arm).
struct FinAngles {
  aero::PlanformAngles mirrored;  // of the symmetric wing of area 2 S_v and aspect ratio 2 AR_v
  double sweep_leading_edge_rad;
  double tan_sweep_leading_edge;
  double sweep_half_chord_rad;
};

FinAngles fin_angles(const VerticalTailShape& shape) {
  const double sweep_leading_edge_rad = vertical_tail_sweep_rad(shape, 0.0);
  return {.mirrored = aero::planform_angles(2.0 * shape.aspect_ratio, shape.taper,
                                            vertical_tail_sweep_rad(shape, 0.25)),
          .sweep_leading_edge_rad = sweep_leading_edge_rad,
          .tan_sweep_leading_edge = std::tan(sweep_leading_edge_rad),
          .sweep_half_chord_rad = vertical_tail_sweep_rad(shape, 0.5)};
}

VerticalTailGeometry fin_geometry(double area_m2, const VerticalTailShape& shape,
                                  const FinAngles& angles, FinRoot root, ArmChord arm_chord) {
  const aero::Planform mirrored = aero::trapezoidal_planform(
      2.0 * area_m2, 2.0 * shape.aspect_ratio, shape.taper, angles.mirrored);
  const double x_lemac_m = mirrored.y_mac_m * angles.tan_sweep_leading_edge;
  const double chord_m = arm_chord == ArmChord::mac
                             ? mirrored.mac_m
                             : 0.5 * (mirrored.root_chord_m + mirrored.tip_chord_m);
  const double root_leading_edge_x_m =
      root.edge == RootEdge::trailing ? root.x_m - mirrored.root_chord_m : root.x_m;
  return {.area_m2 = area_m2,
          .span_m = 0.5 * mirrored.span_m,
          .root_chord_m = mirrored.root_chord_m,
          .tip_chord_m = mirrored.tip_chord_m,
          .mac_m = mirrored.mac_m,
          .y_mac_m = mirrored.y_mac_m,
          .sweep_leading_edge_rad = angles.sweep_leading_edge_rad,
          .sweep_half_chord_rad = angles.sweep_half_chord_rad,
          .x_lemac_m = x_lemac_m,
          .x_ac_m = root_leading_edge_x_m + x_lemac_m + 0.25 * chord_m};
}

}  // namespace

VerticalTailGeometry vertical_tail_geometry(double area_m2, const VerticalTailShape& shape,
                                            FinRoot root, ArmChord arm_chord) {
  return fin_geometry(area_m2, shape, fin_angles(shape), root, arm_chord);
}

double canted_side_force_slope_per_rad(double lift_slope_per_rad, double cant_rad) {
  const double cos_cant = std::cos(cant_rad);
  return lift_slope_per_rad * cos_cant * cos_cant;
}

double vertical_tail_lift_slope_per_rad(const VerticalTailShape& shape,
                                        double airfoil_lift_slope_per_rad, double mach,
                                        double efficiency) {
  return aero::lift_slope_per_rad(airfoil_lift_slope_per_rad, shape.aspect_ratio,
                                  aero::prandtl_glauert_beta(mach), efficiency,
                                  vertical_tail_sweep_rad(shape, 0.5));
}

double wing_yaw_stiffness_per_rad(double cruise_lift_coefficient, double area_m2, double span_m,
                                  const LateralReference& reference) {
  const double aspect_ratio = span_m * span_m / area_m2;
  return cruise_lift_coefficient * cruise_lift_coefficient /
         (4.0 * std::numbers::pi * aspect_ratio) * area_m2 * span_m /
         (reference.area_m2 * reference.span_m);
}

double fuselage_effective_volume_m3(double length_m, double max_width_m) {
  return std::numbers::pi * max_width_m * max_width_m * length_m / 24.0;
}

double fuselage_yaw_stiffness_per_rad(double effective_volume_m3,
                                      const LateralReference& reference) {
  return -2.0 * effective_volume_m3 / (reference.area_m2 * reference.span_m);
}

double tail_yaw_stiffness_per_volume(double tail_lift_slope_per_rad, const TailFlow& flow,
                                     const LateralReference& reference) {
  return tail_lift_slope_per_rad * (1.0 - flow.sidewash_gradient) * flow.velocity_ratio *
         flow.velocity_ratio / (reference.area_m2 * reference.span_m);
}

double stability_tail_volume_m3(double target_per_rad, double wings_and_fuselage_per_rad,
                                double tail_yaw_stiffness_per_volume) {
  return (target_per_rad - wings_and_fuselage_per_rad) / tail_yaw_stiffness_per_volume;
}

double engine_out_yaw_moment_n_m(std::span<const double> engine_y_m, double thrust_per_engine_n,
                                 double wings) {
  double sum_y_m = 0.0;
  for (const double y : engine_y_m) sum_y_m += y;
  return wings * thrust_per_engine_n * sum_y_m;
}

double one_side_out_yaw_moment_n_m(std::span<const double> rotor_y_m, double thrust_per_engine_n) {
  double sum_y_m = 0.0;
  for (const double y : rotor_y_m) {
    if (y > 0.0) sum_y_m += y;
  }
  return thrust_per_engine_n * sum_y_m;
}

double asymmetric_yaw_moment_n_m(double engine_yaw_moment_n_m, double drag_moment_factor) {
  return engine_yaw_moment_n_m * (1.0 + drag_moment_factor);
}

double rudder_control_derivative_per_rad(double tail_lift_slope_per_rad, double tail_volume_m3,
                                         double rudder_effectiveness, double span_ratio,
                                         const LateralReference& reference) {
  return -tail_lift_slope_per_rad * tail_volume_m3 / (reference.area_m2 * reference.span_m) *
         rudder_effectiveness * span_ratio;
}

double rudder_yaw_moment_per_volume(double dynamic_pressure_pa, double tail_lift_slope_per_rad,
                                    double rudder_effectiveness, const RudderDesign& rudder) {
  return dynamic_pressure_pa * tail_lift_slope_per_rad * rudder_effectiveness * rudder.span_ratio *
         rudder.max_deflection_rad;
}

double class_one_area_m2(double volume_coefficient, const LateralReference& reference,
                         double arm_m) {
  return volume_coefficient * reference.area_m2 * reference.span_m / arm_m;
}

SizedTail area_at_fixed_arm(double required_volume_m3, double arm_m) {
  assert(arm_m > 0.0);
  if (required_volume_m3 <= 0.0) {
    return {.area_m2 = 0.0, .arm_m = arm_m, .volume_m3 = 0.0, .meets = true};
  }
  double area_m2 = required_volume_m3 / arm_m;
  // Round up where the division rounded down, so that area * arm reaches the requirement.
  if (area_m2 * arm_m < required_volume_m3)
    area_m2 = std::nextafter(area_m2, std::numeric_limits<double>::infinity());
  return {.area_m2 = area_m2, .arm_m = arm_m, .volume_m3 = area_m2 * arm_m, .meets = true};
}

SizedTail area_with_own_arm(double required_volume_m3, const TailPlacement& placement) {
  const double root_arm_m = placement.root.x_m - placement.x_cg_m;
  assert(root_arm_m > 0.0);
  if (required_volume_m3 <= 0.0) {
    return {.area_m2 = 0.0, .arm_m = root_arm_m, .volume_m3 = 0.0, .meets = true};
  }
  const FinAngles angles = fin_angles(placement.shape);
  const auto arm_m = [&](double area_m2) {
    return fin_geometry(area_m2, placement.shape, angles, placement.root, placement.arm_chord)
               .x_ac_m -
           placement.x_cg_m;
  };
  const auto sized = [&](double area_m2, bool meets) -> SizedTail {
    const double arm = arm_m(area_m2);
    return {.area_m2 = area_m2, .arm_m = arm, .volume_m3 = area_m2 * arm, .meets = meets};
  };
  // Every length of the tail scales with sqrt(S_v): x_ac = x_root + g sqrt(S_v), so the volume
  // S_v (L + g sqrt(S_v)), L = x_root - x_cg, peaks at sqrt(S_v) = 2 L / (3 |g|) when g < 0.
  const double shift_per_root_area = arm_m(1.0) - root_arm_m;  // g, m per sqrt(m2)
  double upper_m2 = 2.0 * required_volume_m3 / root_arm_m;     // enough when g >= 0
  if (shift_per_root_area < 0.0) {
    const double root = 2.0 * root_arm_m / (3.0 * -shift_per_root_area);
    const SizedTail largest = sized(root * root, false);
    if (largest.volume_m3 < required_volume_m3) return largest;
    upper_m2 = largest.area_m2;
  }
  const auto area_m2 = closest_meeting(0.0, upper_m2, [&](double area) {
    return area > 0.0 && area * arm_m(area) >= required_volume_m3;
  });
  assert(area_m2);
  return sized(*area_m2, true);
}

}  // namespace tandem::tail
