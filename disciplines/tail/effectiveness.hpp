#pragma once

// Control-surface effectiveness fits of paper III.C (dimensionless).
namespace tandem::tail {

// Eq 27 (paper ref [16]): rudder effectiveness tau_r = 1.129 (c_r/c_v)^0.4044 - 0.1772 from the
// rudder-to-tail chord ratio; 0.45674 at c_r/c_v = 0.24 (reference section 1). Ratio in (0, 1).
[[nodiscard]] double rudder_effectiveness(double chord_ratio);

// Eq 37 (paper ref [18]): control-surface effectiveness from the surface-to-wing area ratio,
// tau = -6.624 x^4 + 12.07 x^3 - 8.292 x^2 + 3.295 x + 0.004942 with x = S_a/S_i (aileron) or
// S_e/S_i (elevon, III.C.2). It rises up to x of about 0.70 and falls beyond.
[[nodiscard]] double area_ratio_effectiveness(double area_ratio);

}  // namespace tandem::tail
