#include "disciplines/aero/pitching_moment.hpp"

namespace tandem::aero {

ReferenceGeometry tandem_reference(const TandemWing& front, const TandemWing& rear) {
  const double area_m2 = front.area_m2 + rear.area_m2;
  return {.area_m2 = area_m2,
          .mac_m = (front.area_m2 * front.mac_m + rear.area_m2 * rear.mac_m) / area_m2};
}

double front_vertical_arm_m(const TandemGeometry& geometry) {
  return geometry.z_cg_m - geometry.front.z_ac_m;
}

double rear_vertical_arm_m(const TandemGeometry& geometry) {
  return geometry.rear.z_ac_m - geometry.z_cg_m;
}

double pitching_moment_coefficient(const TandemGeometry& geometry, double x_cg_m,
                                   const WingCoefficients& front, const WingCoefficients& rear) {
  const TandemWing& f = geometry.front;
  const TandemWing& r = geometry.rear;
  const ReferenceGeometry reference = tandem_reference(f, r);
  const double z_f = front_vertical_arm_m(geometry);
  const double z_r = rear_vertical_arm_m(geometry);
  const double q_ratio = geometry.rear_velocity_ratio * geometry.rear_velocity_ratio;
  const double front_moment = f.area_m2 * (front.moment_ac * f.mac_m - front.drag * z_f +
                                           front.thrust * z_f + front.lift * (x_cg_m - f.x_ac_m));
  const double rear_moment = r.area_m2 * (rear.drag * z_r - rear.lift * (r.x_ac_m - x_cg_m) +
                                          rear.moment_ac * r.mac_m - rear.thrust * z_r);
  return (front_moment + q_ratio * rear_moment) / (reference.area_m2 * reference.mac_m);
}

double pitching_moment_slope_per_rad(const TandemGeometry& geometry, double x_cg_m,
                                     const WingSlopes& front, const WingSlopes& rear,
                                     double downwash_gradient) {
  const TandemWing& f = geometry.front;
  const TandemWing& r = geometry.rear;
  const ReferenceGeometry reference = tandem_reference(f, r);
  const double k =
      geometry.rear_velocity_ratio * geometry.rear_velocity_ratio * (1.0 - downwash_gradient);
  const double front_slope = f.area_m2 * (-front.drag_per_rad * front_vertical_arm_m(geometry) +
                                          front.lift_per_rad * (x_cg_m - f.x_ac_m));
  const double rear_slope =
      r.area_m2 * k *
      (rear.drag_per_rad * rear_vertical_arm_m(geometry) - rear.lift_per_rad * (r.x_ac_m - x_cg_m));
  return (front_slope + rear_slope) / (reference.area_m2 * reference.mac_m);
}

double neutral_point_x_m(const TandemGeometry& geometry, const WingSlopes& front,
                         const WingSlopes& rear, double downwash_gradient) {
  const TandemWing& f = geometry.front;
  const TandemWing& r = geometry.rear;
  const double sigma_k = r.area_m2 / f.area_m2 * geometry.rear_velocity_ratio *
                         geometry.rear_velocity_ratio * (1.0 - downwash_gradient);
  const double numerator =
      front.lift_per_rad * f.x_ac_m + front.drag_per_rad * front_vertical_arm_m(geometry) +
      (rear.lift_per_rad * r.x_ac_m - rear.drag_per_rad * rear_vertical_arm_m(geometry)) * sigma_k;
  return numerator / (front.lift_per_rad + rear.lift_per_rad * sigma_k);
}

double controllability_limit_x_m(const TandemGeometry& geometry, const WingCoefficients& front,
                                 const WingCoefficients& rear) {
  const TandemWing& f = geometry.front;
  const TandemWing& r = geometry.rear;
  const double sigma_k =
      r.area_m2 / f.area_m2 * geometry.rear_velocity_ratio * geometry.rear_velocity_ratio;
  const double front_terms = front.lift * f.x_ac_m +
                             (front.drag - front.thrust) * front_vertical_arm_m(geometry) -
                             front.moment_ac * f.mac_m;
  const double rear_terms = -rear.lift * r.x_ac_m + rear.moment_ac * r.mac_m +
                            (rear.drag - rear.thrust) * rear_vertical_arm_m(geometry);
  return (front_terms - sigma_k * rear_terms) / (front.lift + rear.lift * sigma_k);
}

double static_margin(double neutral_point_x_m, double x_cg_m, double mac_m) {
  return (neutral_point_x_m - x_cg_m) / mac_m;
}

}  // namespace tandem::aero
