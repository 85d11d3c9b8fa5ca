#pragma once

// Class-II fuselage mass (shared/reference/wigeon.md section 5.2): masses in kg, lengths in m.
namespace tandem::weights {

struct FuselageMassInput {
  double take_off_mass_kg;  // MTOM of the current iterate
  double length_m;          // l_f
  double max_perimeter_m;   // p_max, Roskam: the largest cross-section perimeter
  double occupants;         // N_pax, the pilot included
};

// Roskam, Airplane Design Part V, Cessna method: the mean of the high-wing and low-wing
// fuselage laws (design code structures/Weight.py, class Fuselage; a natural choice for a tandem
// with one low and one high wing). In lb and ft:
//   W_f,high = 14.86 W_TO^0.144 (l_f/p_max)^0.778 l_f^0.383 N_pax^0.455,
//   W_f,low = 0.04682 W_TO^0.692 p_max^0.379 l_f^0.590.
[[nodiscard]] double roskam_cessna_fuselage_mass_kg(const FuselageMassInput& fuselage);

// Perimeter of an elliptic cross-section of the given width and height (Ramanujan's second
// approximation, relative error below 1e-9 for any width/height ratio within 1:2).
[[nodiscard]] double elliptic_perimeter_m(double width_m, double height_m);

}  // namespace tandem::weights
