#pragma once

// Induced drag of a tandem wing pair treated as one lifting system (reference section 5.4, the
// design code's Preliminary_Lift/Drag.py, type "tandem"): the pair of span b flies on the total
// area with an effective aspect ratio raised by winglets and a span efficiency raised by the
// vertical gap between the wings.
namespace tandem::aero {

// Winglet factor k_wl = (1 + (2/k) h_wl / b)^2 on the aspect ratio (reference section 5.4;
// k = 2 in the design code).
[[nodiscard]] double winglet_aspect_ratio_factor(double winglet_height_m, double span_m,
                                                 double winglet_constant);

// Effective aspect ratio A_eff = ((s_f A_f + s_r A_r) / 2) k_wl, s_i = S_i / S.
[[nodiscard]] double tandem_effective_aspect_ratio(double front_area_share,
                                                   double front_aspect_ratio,
                                                   double rear_aspect_ratio, double winglet_factor);

// Span efficiency of the pair, e_t = e_0 / (0.5 + (1 - 0.66 r) / (2.1 + 7.4 r)), r = gap / b
// (reference section 5.4).
[[nodiscard]] double tandem_span_efficiency(double planar_span_efficiency, double gap_to_span);

}  // namespace tandem::aero
