#pragma once

// Parabolic drag polar of one wing (paper Eq 8 and the induced drag used with it).
namespace tandem::aero {

// Induced drag coefficient CL^2 / (pi AR e) of a wing with Oswald factor e.
[[nodiscard]] double induced_drag_coefficient(double lift_coefficient, double aspect_ratio,
                                              double oswald_factor);

// Wing drag coefficient of the polar: CD = CD0 + CL^2 / (pi AR e).
[[nodiscard]] double wing_drag_coefficient(double zero_lift_drag_coefficient,
                                           double lift_coefficient, double aspect_ratio,
                                           double oswald_factor);

// Eq 8: CD_alpha = 2 CL_alpha CL / (pi AR e), 1/rad (derivative of the polar along the lift curve).
[[nodiscard]] double drag_slope_per_rad(double lift_slope_per_rad, double lift_coefficient,
                                        double aspect_ratio, double oswald_factor);

}  // namespace tandem::aero
