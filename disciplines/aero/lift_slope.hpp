#pragma once

// Lift-curve slope of a finite wing (paper Eq 10, DATCOM / Raymer form). Angles in rad.
namespace tandem::aero {

// Prandtl-Glauert factor beta = sqrt(1 - M^2), for 0 <= M < 1.
[[nodiscard]] double prandtl_glauert_beta(double mach);

// Eq 10 with erratum 1 (reference section 3: the term under the root is (AR beta / eta)^2):
// CL_alpha = Cl_alpha AR / (2 + sqrt(4 + (AR beta / eta)^2 (1 + tan^2(L_c/2) / beta^2))), 1/rad.
// `efficiency` is eta (0.95 for the Wigeon). For AR -> inf and zero sweep it tends to
// Cl_alpha eta / beta; for AR -> 0 to Cl_alpha AR / 4.
[[nodiscard]] double lift_slope_per_rad(double airfoil_lift_slope_per_rad, double aspect_ratio,
                                        double beta, double efficiency,
                                        double sweep_half_chord_rad);

}  // namespace tandem::aero
