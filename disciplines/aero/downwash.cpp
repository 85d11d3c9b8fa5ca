#include "disciplines/aero/downwash.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tandem::aero {

TandemSpacing tandem_spacing(double x_ac_front_m, double x_ac_rear_m, double z_front_m,
                             double z_rear_m, double front_span_m) {
  return {.r = 2.0 * (x_ac_rear_m - x_ac_front_m) / front_span_m,
          .m_tv = 2.0 * std::abs(z_rear_m - z_front_m) / front_span_m};
}

double downwash_sweep_factor(double front_sweep_quarter_chord_rad, double r) {
  const double sweep = front_sweep_quarter_chord_rad;
  const double common = 0.1024 / r + 2.0;
  const double swept = (0.1124 + 0.1265 * sweep + 0.1766 * sweep * sweep) / (r * r) + common;
  const double unswept = 0.1124 / (r * r) + common;
  return swept / unswept;
}

double wing_downwash_gradient(double front_lift_slope_per_rad, double front_aspect_ratio,
                              const TandemSpacing& spacing, double sweep_factor,
                              double correction_factor) {
  const double r2 = spacing.r * spacing.r;
  const double m2 = spacing.m_tv * spacing.m_tv;
  const double vortex_term = spacing.r / (r2 + m2) * 0.4876 / std::sqrt(r2 + 0.6319 + m2);
  const double sheet_term = (1.0 + std::pow(r2 / (r2 + 0.7915 + 5.0734 * m2), 0.3113)) *
                            (1.0 - std::sqrt(m2 / (1.0 + m2)));
  return correction_factor * sweep_factor * front_lift_slope_per_rad /
         (std::numbers::pi * front_aspect_ratio) * (vortex_term + sheet_term);
}

double wing_separation_angle_rad(const TandemSpacing& spacing) {
  return std::asin(std::min(spacing.m_tv / spacing.r, 1.0));
}

double propeller_downwash_gradient(const PropellerDownwashInput& input) {
  const double phi = input.separation_angle_rad;
  if (!(phi > 0.0 && phi < std::numbers::pi / 6.0)) return 0.0;
  const double area3 = input.front_area_m2 * input.front_area_m2 * input.front_area_m2;
  const double cl3 =
      input.front_lift_coefficient * input.front_lift_coefficient * input.front_lift_coefficient;
  const double distance2 = input.wing_distance_m * input.wing_distance_m;
  const double weight3 = input.weight_n * input.weight_n * input.weight_n;
  const double group = input.density_kg_m3 * input.shaft_power_per_engine_w *
                       input.shaft_power_per_engine_w * area3 * cl3 /
                       (distance2 * distance2 * weight3);
  return 6.5 * std::pow(std::sin(6.0 * phi), 2.5) * std::pow(group, 0.25);
}

DownwashGradient total_downwash_gradient(double wing_part, double propeller_part) {
  return {.wing = wing_part, .propeller = propeller_part, .total = wing_part + propeller_part};
}

}  // namespace tandem::aero
