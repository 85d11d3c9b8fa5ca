#pragma once

#include "disciplines/dynamics/state_space.hpp"

// Lateral stability criteria in the (-C_l_beta, C_n_beta) plane (paper III.D.10, Eq 64-65).
namespace tandem::derivatives {

struct LateralCriteria {
  // Eq 64: E = C_L (C_l_beta C_n_r - C_n_beta C_l_r); the spiral is stable for E > 0.
  double spiral_e = 0;
  // Eq 65: Routh's discriminant R = B C D - A D^2 - B^2 E of the asymmetric characteristic
  // equation A l^4 + B l^3 + C l^2 + D l + E (the AE3202 coefficients, here those of det(lI - A)
  // of the state-space form, which have the same signs); the Dutch roll converges for R > 0.
  double routh_discriminant = 0;
};

[[nodiscard]] LateralCriteria lateral_criteria(const dynamics::AsymmetricDerivatives& d,
                                               const dynamics::ReferenceQuantities& r);

}  // namespace tandem::derivatives

namespace tandem::derivatives {

struct Aircraft;

// The dihedral pair for a convergent Dutch roll (paper III.D.10, automated): along the line from
// no dihedral to the most negative pair the configuration allows, t (front_limit, rear_limit) with
// t in [0, 1], the smallest t whose Dutch-roll damping ratio reaches `min_damping` (bisection on
// the damping of the asymmetric eigenmotions). `feasible` is false when even t = 1 falls short;
// the pair is then the limit pair.
struct DihedralChoice {
  double front_rad = 0;
  double rear_rad = 0;
  double dutch_roll_damping = 0;
  // Dutch-roll damping with the limit pair: the best the limits allow.
  double limit_damping = 0;
  bool feasible = false;
};

[[nodiscard]] DihedralChoice dihedral_for_dutch_roll(const Aircraft& aircraft,
                                                     const dynamics::ReferenceQuantities& r,
                                                     double front_limit_rad, double rear_limit_rad,
                                                     double min_damping);

}  // namespace tandem::derivatives

namespace tandem::derivatives {

// Paper Fig 15: the spiral (E = 0) and Dutch-roll (R = 0) boundaries in the (-C_l_beta, C_n_beta)
// plane, all other derivatives held. For each -C_l_beta in `minus_clb`: the C_n_beta of E = 0
// (C_n_beta = C_l_beta C_n_r / C_l_r), and the smallest C_n_beta in (0, max_cnb] where Routh's
// discriminant changes sign (found = false and the value max_cnb when it does not there).
struct StabilityBoundary {
  double spiral_cnb = 0;
  double dutch_roll_cnb = 0;
  bool dutch_roll_found = false;
};

[[nodiscard]] StabilityBoundary stability_boundary(dynamics::AsymmetricDerivatives d,
                                                   const dynamics::ReferenceQuantities& r,
                                                   double minus_clb, double max_cnb);

}  // namespace tandem::derivatives
