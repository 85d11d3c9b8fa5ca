#include "disciplines/aero/tandem_polar.hpp"

namespace tandem::aero {

double winglet_aspect_ratio_factor(double winglet_height_m, double span_m,
                                   double winglet_constant) {
  const double root = 1.0 + (2.0 / winglet_constant) * winglet_height_m / span_m;
  return root * root;
}

double tandem_effective_aspect_ratio(double front_area_share, double front_aspect_ratio,
                                     double rear_aspect_ratio, double winglet_factor) {
  const double rear_area_share = 1.0 - front_area_share;
  return 0.5 * (front_area_share * front_aspect_ratio + rear_area_share * rear_aspect_ratio) *
         winglet_factor;
}

double tandem_span_efficiency(double planar_span_efficiency, double gap_to_span) {
  const double r = gap_to_span;
  return planar_span_efficiency / (0.5 + (1.0 - 0.66 * r) / (2.1 + 7.4 * r));
}

}  // namespace tandem::aero
