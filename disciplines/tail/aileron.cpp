#include "disciplines/tail/aileron.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/text.hpp"

namespace tandem::tail {

double wing_aileron_derivative_per_rad(const RollWing& wing, double effectiveness,
                                       double inner_edge_y_m, double outer_edge_y_m) {
  const auto strip_integral = [&](double y) {
    return y * y / 2.0 + 2.0 / 3.0 * (wing.taper - 1.0) / wing.span_m * y * y * y;
  };
  return -wing.lift_slope_per_rad * effectiveness * wing.root_chord_m /
         (wing.area_m2 * wing.span_m) *
         (strip_integral(outer_edge_y_m) - strip_integral(inner_edge_y_m));
}

double wing_roll_damping(const RollWing& wing) {
  return -(wing.airfoil_lift_slope_per_rad + wing.airfoil_zero_lift_drag) * wing.root_chord_m *
         wing.span_m * (1.0 + 3.0 * wing.taper) / (24.0 * wing.area_m2);
}

double tandem_roll_coefficient(double front_coefficient, const RollWing& front,
                               double rear_coefficient, const RollWing& rear,
                               double rear_velocity_ratio) {
  const double sb = (front.area_m2 + rear.area_m2) * std::max(front.span_m, rear.span_m);
  return front_coefficient * front.area_m2 * front.span_m / sb +
         rear_coefficient * rear.area_m2 * rear.span_m / sb * rear_velocity_ratio *
             rear_velocity_ratio;
}

double steady_roll_rate_rad_s(double speed_m_s, double span_m, double aileron_derivative_per_rad,
                              double roll_damping, double max_deflection_rad) {
  return std::abs(2.0 * speed_m_s / span_m * aileron_derivative_per_rad / roll_damping *
                  max_deflection_rad);
}

double required_roll_rate_rad_s(double bank_angle_rad, double time_s) {
  return bank_angle_rad / time_s;
}

double aileron_area_ratio(double root_chord_m, double tip_chord_m, double inner_edge_y_m,
                          double outer_edge_y_m, double wing_area_m2) {
  return (tip_chord_m + root_chord_m) / 2.0 * 2.0 * (outer_edge_y_m - inner_edge_y_m) /
         wing_area_m2;
}

namespace {

void check_elevon(const TaperedElevon& elevon) {
  if (!(elevon.mean_chord_m > 0.0 && elevon.span_m > 0.0)) {
    throw std::invalid_argument("tapered elevon: mean chord " + format_number(elevon.mean_chord_m) +
                                " m and span " + format_number(elevon.span_m) +
                                " m must both be > 0");
  }
  if (!(elevon.taper > 0.0 && elevon.taper <= 1.0)) {
    throw std::invalid_argument("tapered elevon: taper " + format_number(elevon.taper) +
                                " is outside (0, 1]");
  }
}

}  // namespace

double elevon_root_chord_m(const TaperedElevon& elevon) {
  check_elevon(elevon);
  return 2.0 * elevon.mean_chord_m / (1.0 + elevon.taper);
}

double elevon_tip_chord_m(const TaperedElevon& elevon) {
  return elevon.taper * elevon_root_chord_m(elevon);
}

double elevon_chord_at_m(const TaperedElevon& elevon, double y_m) {
  const double root_chord_m = elevon_root_chord_m(elevon);
  const double tip_y_m = elevon.inner_edge_y_m + elevon.span_m / 2.0;
  if (!(y_m >= elevon.inner_edge_y_m && y_m <= tip_y_m)) {
    throw std::invalid_argument(
        "tapered elevon: y = " + format_number(y_m) + " m is off the elevon, which runs from " +
        format_number(elevon.inner_edge_y_m) + " to " + format_number(tip_y_m) + " m");
  }
  return root_chord_m *
         (1.0 - 2.0 * (1.0 - elevon.taper) * (y_m - elevon.inner_edge_y_m) / elevon.span_m);
}

double tapered_aileron_area_ratio(const TaperedElevon& elevon, double inner_edge_y_m,
                                  double outer_edge_y_m, double wing_area_m2) {
  if (!(outer_edge_y_m >= inner_edge_y_m)) {
    throw std::invalid_argument(
        "tapered aileron: outer edge y2 = " + format_number(outer_edge_y_m) +
        " m is inboard of y1 = " + format_number(inner_edge_y_m) + " m");
  }
  return aileron_area_ratio(elevon_chord_at_m(elevon, inner_edge_y_m), elevon_tip_chord_m(elevon),
                            inner_edge_y_m, outer_edge_y_m, wing_area_m2);
}

}  // namespace tandem::tail
