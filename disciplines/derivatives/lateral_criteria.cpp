#include "disciplines/derivatives/lateral_criteria.hpp"

#include "disciplines/dynamics/modes.hpp"

namespace tandem::derivatives {

LateralCriteria lateral_criteria(const dynamics::AsymmetricDerivatives& d,
                                 const dynamics::ReferenceQuantities& r) {
  LateralCriteria criteria;
  criteria.spiral_e = r.CL * (d.Clb * d.Cnr - d.Cnb * d.Clr);  // Eq 64
  // Eq 65 on the monic characteristic polynomial: scaling the polynomial by c > 0 scales R by
  // c^3, and the time scale b/V0 scales every term of R alike, so the sign is that of the AE3202
  // coefficients.
  const auto p = dynamics::characteristic_polynomial(dynamics::asymmetric_state_space(d, r).A);
  const double a = p[0], b = p[1], c = p[2], dd = p[3], e = p[4];
  criteria.routh_discriminant = b * c * dd - a * dd * dd - b * b * e;
  return criteria;
}

}  // namespace tandem::derivatives
