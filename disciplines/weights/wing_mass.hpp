#pragma once

// Class-II wing mass laws for one wing of a tandem pair, as collected in
// shared/reference/wigeon.md section 5.1. Each law is written in its published English form and
// converted at the boundary: masses in kg, areas in m2, pressures in Pa, angles in rad. Each wing
// carries half the take-off mass (the design code's and the reference's convention for a tandem
// with equal lift shares).
namespace tandem::weights {

struct WingMassInput {
  double take_off_mass_kg;      // MTOM of the current iterate (both wings together)
  double area_m2;               // S_i of this wing
  double aspect_ratio;          // A_i
  double ultimate_load_factor;  // n_ult (Roskam, AFDD) = N_z (Raymer)
  double thickness_to_chord;    // t/c of the wing section (Raymer, AFDD)
  double taper;                 // lambda (Raymer)
  double sweep_quarter_chord_rad;
  double dynamic_pressure_pa;  // cruise q (Raymer)
};

// Roskam, Airplane Design Part V, Cessna class-II cantilever wing (design code
// structures/Weight.py, class Wing): W [lb] = 0.04674 (W_TO/2)^0.397 S^0.360 n_ult^0.397 A^1.712,
// W_TO in lb, S in ft2, returned here in kg. The design code used the pound figure as kilograms
// at the paper's design point (reference 5.1: 311.99 "kg" is 141.51 kg).
[[nodiscard]] double roskam_cessna_wing_mass_kg(const WingMassInput& wing);

// Raymer, Aircraft Design: A Conceptual Approach, eq. 15.46 (general-aviation wing), with no fuel
// in the wing (the W_fw term set to 1, reference 5.1): W [lb] = 0.036 S^0.758 (A/cos^2 L)^0.6
// q^0.006 lambda^0.04 (100 t/c / cos L)^-0.3 (N_z W_dg)^0.49, S in ft2, q in lbf/ft2, W_dg in lb.
[[nodiscard]] double raymer_general_aviation_wing_mass_kg(const WingMassInput& wing);

// AFDD wing model (NDARC, as in the Vahana team's HYDRA theory manual, reference 5.1):
// W [lb] = 5.6641 (L_w/1000)^0.847 n_z^0.4 S^0.21 A^0.5 / (t/c)^0.0936, L_w the wing's design
// lift in lbf, S in ft2.
[[nodiscard]] double afdd_wing_mass_kg(const WingMassInput& wing);

}  // namespace tandem::weights
