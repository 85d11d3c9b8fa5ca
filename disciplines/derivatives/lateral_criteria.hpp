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
