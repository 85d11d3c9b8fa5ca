#include "disciplines/wing/wing_placement.hpp"

#include "disciplines/aero/drag.hpp"
#include "disciplines/aero/lift_slope.hpp"

namespace tandem::wing {

WingAreas split_area(double total_area_m2, double area_ratio) {
  const double front_m2 = total_area_m2 / (1.0 + area_ratio);
  return {.front_m2 = front_m2, .rear_m2 = total_area_m2 - front_m2};
}

double equal_lift_coefficient(double weight_n, double dynamic_pressure_pa, double total_area_m2) {
  return weight_n / (dynamic_pressure_pa * total_area_m2);
}

double wing_mass_kg(double area_m2, double areal_mass_kg_m2) { return area_m2 * areal_mass_kg_m2; }

namespace {

WingResult analyse_wing(const WingSpec& spec, double area_m2, double beta, double efficiency,
                        double stall_elevon_sign) {
  const aero::Planform planform = aero::trapezoidal_planform(area_m2, spec.aspect_ratio, spec.taper,
                                                             spec.sweep_quarter_chord_rad);
  const double sweep_half_chord_rad =
      aero::sweep_at_rad(spec.sweep_quarter_chord_rad, 0.25, 0.5, spec.aspect_ratio, spec.taper);
  const double lift_slope = aero::lift_slope_per_rad(
      spec.airfoil_lift_slope_per_rad, spec.aspect_ratio, beta, efficiency, sweep_half_chord_rad);
  const double stall_cl = spec.max_lift_coefficient + stall_elevon_sign * spec.elevon_delta_cl;
  return {.planform = planform,
          .lift_slope_per_rad = lift_slope,
          .drag_slope_per_rad = aero::drag_slope_per_rad(lift_slope, spec.cruise_lift_coefficient,
                                                         spec.aspect_ratio, spec.oswald_factor),
          .cruise_drag_coefficient = aero::wing_drag_coefficient(
              spec.zero_lift_drag_coefficient, spec.cruise_lift_coefficient, spec.aspect_ratio,
              spec.oswald_factor),
          .cruise_induced_drag_coefficient = aero::induced_drag_coefficient(
              spec.cruise_lift_coefficient, spec.aspect_ratio, spec.oswald_factor),
          .stall_lift_coefficient = stall_cl,
          .stall_drag_coefficient = aero::wing_drag_coefficient(
              spec.zero_lift_drag_coefficient, stall_cl, spec.aspect_ratio, spec.oswald_factor)};
}

aero::TandemWing tandem_wing(const WingSpec& spec, const WingResult& result) {
  return {.area_m2 = result.planform.area_m2,
          .mac_m = result.planform.mac_m,
          .x_ac_m = spec.x_ac_m,
          .z_ac_m = spec.z_ac_m};
}

}  // namespace

WingPlacementResult analyse_wing_placement(const WingPlacementInput& input) {
  const WingAreas areas = split_area(input.total_area_m2, input.area_ratio);
  const double beta = aero::prandtl_glauert_beta(input.mach);
  WingPlacementResult r{};
  r.front = analyse_wing(input.front, areas.front_m2, beta, input.lift_slope_efficiency, +1.0);
  r.rear = analyse_wing(input.rear, areas.rear_m2, beta, input.lift_slope_efficiency, -1.0);
  const aero::TandemGeometry geometry{.front = tandem_wing(input.front, r.front),
                                      .rear = tandem_wing(input.rear, r.rear),
                                      .z_cg_m = input.z_cg_m,
                                      .rear_velocity_ratio = input.rear_velocity_ratio};
  r.reference = aero::tandem_reference(geometry.front, geometry.rear);

  // Downwash at the rear wing, Eq 6 + Eq 7.
  r.spacing = aero::tandem_spacing(input.front.x_ac_m, input.rear.x_ac_m, input.front.z_ac_m,
                                   input.rear.z_ac_m, r.front.planform.span_m);
  r.separation_angle_rad = aero::wing_separation_angle_rad(r.spacing);
  const double wing_part = aero::wing_downwash_gradient(
      r.front.lift_slope_per_rad, input.front.aspect_ratio, r.spacing,
      aero::downwash_sweep_factor(input.front.sweep_quarter_chord_rad, r.spacing.r),
      input.downwash_correction_factor);
  const double propeller_part = aero::propeller_downwash_gradient(
      {.separation_angle_rad = r.separation_angle_rad,
       .density_kg_m3 = input.density_kg_m3,
       .shaft_power_per_engine_w = input.shaft_power_per_engine_w,
       .front_area_m2 = areas.front_m2,
       .front_lift_coefficient = input.front.cruise_lift_coefficient,
       .wing_distance_m = input.rear.x_ac_m - input.front.x_ac_m,
       .weight_n = input.weight_n});
  r.downwash = aero::total_downwash_gradient(wing_part, propeller_part);

  // Cruise static stability, Eq 5 and Eq 9.
  const aero::WingSlopes front_slopes{.lift_per_rad = r.front.lift_slope_per_rad,
                                      .drag_per_rad = r.front.drag_slope_per_rad};
  const aero::WingSlopes rear_slopes{.lift_per_rad = r.rear.lift_slope_per_rad,
                                     .drag_per_rad = r.rear.drag_slope_per_rad};
  r.cm_alpha_aft_cg_per_rad = aero::pitching_moment_slope_per_rad(
      geometry, input.x_cg_aft_m, front_slopes, rear_slopes, r.downwash.total);
  r.neutral_point_x_m =
      aero::neutral_point_x_m(geometry, front_slopes, rear_slopes, r.downwash.total);
  r.static_margin_aft_cg =
      aero::static_margin(r.neutral_point_x_m, input.x_cg_aft_m, r.reference.mac_m);
  const double sigma = areas.rear_m2 / areas.front_m2;
  const double q_ratio = input.rear_velocity_ratio * input.rear_velocity_ratio;
  r.neutral_point_lift_sum_per_rad = r.front.lift_slope_per_rad + r.rear.lift_slope_per_rad *
                                                                      sigma * q_ratio *
                                                                      (1.0 - r.downwash.total);

  // Pitch controllability at stall, Eq 4 (thrust dropped, as the paper does).
  r.cg_limit_fwd_x_m =
      aero::controllability_limit_x_m(geometry,
                                      {.lift = r.front.stall_lift_coefficient,
                                       .drag = r.front.stall_drag_coefficient,
                                       .moment_ac = input.front.moment_coefficient_ac},
                                      {.lift = r.rear.stall_lift_coefficient,
                                       .drag = r.rear.stall_drag_coefficient,
                                       .moment_ac = input.rear.moment_coefficient_ac});
  r.stall_lift_sum =
      r.front.stall_lift_coefficient + r.rear.stall_lift_coefficient * sigma * q_ratio;

  // Cruise moment about the aft CG, Eq 1 with its thrust terms.
  r.cruise_cm_aft_cg =
      aero::pitching_moment_coefficient(geometry, input.x_cg_aft_m,
                                        {.lift = input.front.cruise_lift_coefficient,
                                         .drag = r.front.cruise_drag_coefficient,
                                         .moment_ac = input.front.moment_coefficient_ac,
                                         .thrust = input.front.cruise_thrust_coefficient},
                                        {.lift = input.rear.cruise_lift_coefficient,
                                         .drag = r.rear.cruise_drag_coefficient,
                                         .moment_ac = input.rear.moment_coefficient_ac,
                                         .thrust = input.rear.cruise_thrust_coefficient});

  // Pair coefficients on S and the free-stream q: the rear wing flies at (V_r/V)^2 q.
  const double front_share = areas.front_m2 / input.total_area_m2;
  const double rear_share = q_ratio * areas.rear_m2 / input.total_area_m2;
  r.cruise_induced_drag_coefficient = front_share * r.front.cruise_induced_drag_coefficient +
                                      rear_share * r.rear.cruise_induced_drag_coefficient;
  r.cruise_drag_coefficient =
      front_share * r.front.cruise_drag_coefficient + rear_share * r.rear.cruise_drag_coefficient;
  return r;
}

}  // namespace tandem::wing
