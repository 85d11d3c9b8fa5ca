#pragma once

// Class-II vertical-tail mass (shared/reference/wigeon.md section 5.2): masses in kg, lengths in
// m, areas in m2, angles in rad.
namespace tandem::weights {

struct VerticalTailMassInput {
  double take_off_mass_kg;  // MTOM of the current iterate
  double area_m2;           // S_v
  double aspect_ratio;      // A_v
  double root_thickness_m;  // t_r = c_r,v (t/c)
  double sweep_quarter_chord_rad;
};

// Roskam, Airplane Design Part V, Cessna method (design code structures/Weight.py, class Vtail):
// W_v [lb] = 1.68 W_TO^0.567 S_v^1.249 A_v^0.482 / (639.95 t_r^0.747 cos^0.882 L_c/4), W_TO in
// lb, S_v in ft2, t_r in ft; returned in kg.
[[nodiscard]] double roskam_cessna_vertical_tail_mass_kg(const VerticalTailMassInput& tail);

}  // namespace tandem::weights
