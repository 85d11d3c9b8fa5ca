#pragma once

#include <array>

// Stability conditions on the characteristic polynomials (issue 22): margins that are smooth in
// the design where the eigenvalue conditions have kinks (a complex pair that splits into two real
// roots, the largest real part passing from one mode to another), so that finite-difference
// gradients can follow them. Coefficients of det(sI - A), highest power first (modes.hpp), each
// made scale-free: a ratio whose terms all scale alike under a change of time unit, or the
// coefficient times the reference time tau (c/V0 symmetric, b/V0 asymmetric) to its order.
namespace tandem::dynamics {

// Lienard-Chipart for s^4 + a3 s^3 + a2 s^2 + a1 s + a0: every root in the left half-plane iff
// a0 > 0, a2 > 0, a3 > 0 and the Hurwitz determinant Delta_3 = a3 a2 a1 - a1^2 - a3^2 a0 > 0.
struct SymmetricConditions {
  double hurwitz;   // Delta_3 / |a3 a2 a1|, 1 at most; < 0: an oscillatory mode grows
  double constant;  // a0 / a2^2; < 0: a real root in the right half-plane (a divergence)
  double square;    // a2 tau^2
  double cubic;     // a3 tau
};
[[nodiscard]] SymmetricConditions symmetric_conditions(const std::array<double, 5>& p,
                                                       double reference_time_s);

// The asymmetric motion with the spiral allowed unstable (paper III.D.10): the Dutch roll
// converges for Routh's discriminant R = B C D - A D^2 - B^2 E > 0 (Eq 65), and the aperiodic
// roll is stable while B > 0 (its root is about -B/A, the largest by far). A full Hurwitz test
// would also demand E > 0, a stable spiral, which the requirements do not.
struct AsymmetricConditions {
  double routh;  // R / |B C D|; < 0: the Dutch roll diverges
  double roll;   // B tau
};
[[nodiscard]] AsymmetricConditions asymmetric_conditions(const std::array<double, 5>& p,
                                                         double reference_time_s);

}  // namespace tandem::dynamics
