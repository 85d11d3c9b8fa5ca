#pragma once

// Geometry of a straight-tapered (trapezoidal) wing, full and symmetric: both halves together
// have the given area and aspect ratio. Lengths in m, angles in rad.
namespace tandem::aero {

struct Planform {
  double area_m2;
  double aspect_ratio;  // b^2 / S
  double taper;         // tip chord / root chord
  double sweep_quarter_chord_rad;
  double span_m;
  double root_chord_m;
  double tip_chord_m;
  double mac_m;      // mean aerodynamic chord
  double y_mac_m;    // spanwise position of the MAC from the root, on one half
  double x_lemac_m;  // x of the MAC leading edge behind the root leading edge
};

// b = sqrt(S AR), c_r = 2 S / (b (1 + l)), c_t = l c_r, MAC = 2/3 c_r (1 + l + l^2)/(1 + l),
// y_MAC = b/6 (1 + 2 l)/(1 + l), x_LEMAC = y_MAC tan(L_LE) (paper Eq 12, 13, 15, 16 in their
// full-wing form). Requires area > 0, aspect ratio > 0, taper in (0, 1].
[[nodiscard]] Planform trapezoidal_planform(double area_m2, double aspect_ratio, double taper,
                                            double sweep_quarter_chord_rad);

// The angles of a trapezoidal planform, which do not depend on its area: a sizing that tries
// many areas of one shape computes them once (planform_angles) and the lengths per area.
struct PlanformAngles {
  double sweep_quarter_chord_rad;
  double tan_sweep_leading_edge;  // tan(L_LE), from sweep_at_rad
};
[[nodiscard]] PlanformAngles planform_angles(double aspect_ratio, double taper,
                                             double sweep_quarter_chord_rad);
// trapezoidal_planform with the angles given: the same numbers.
[[nodiscard]] Planform trapezoidal_planform(double area_m2, double aspect_ratio, double taper,
                                            const PlanformAngles& angles);

// Sweep at another chord fraction of a full trapezoidal wing:
// tan L_n = tan L_m - 4/AR (n - m) (1 - l)/(1 + l), chord fractions n, m in [0, 1]
// (0 leading edge, 0.25 quarter chord, 0.5 half chord, 1 trailing edge).
[[nodiscard]] double sweep_at_rad(double known_sweep_rad, double known_chord_fraction,
                                  double wanted_chord_fraction, double aspect_ratio, double taper);

}  // namespace tandem::aero
