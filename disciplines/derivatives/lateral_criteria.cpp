#include "disciplines/derivatives/lateral_criteria.hpp"

#include <array>

#include "disciplines/derivatives/stability_derivatives.hpp"
#include "disciplines/dynamics/modes.hpp"

namespace tandem::derivatives {

namespace {

// Eq 65 on the coefficients of det(lI - A), highest power first.
double routh_discriminant(const std::array<double, 5>& p) {
  const double a = p[0], b = p[1], c = p[2], d = p[3], e = p[4];
  return b * c * d - a * d * d - b * b * e;
}

}  // namespace

LateralCriteria lateral_criteria(const dynamics::AsymmetricDerivatives& d,
                                 const dynamics::ReferenceQuantities& r) {
  LateralCriteria criteria;
  criteria.spiral_e = r.CL * (d.Clb * d.Cnr - d.Cnb * d.Clr);  // Eq 64
  // Eq 65 on the monic characteristic polynomial: scaling the polynomial by c > 0 scales R by
  // c^3, and the time scale b/V0 scales every term of R alike, so the sign is that of the AE3202
  // coefficients.
  criteria.routh_discriminant = routh_discriminant(
      dynamics::characteristic_polynomial(dynamics::asymmetric_system_matrix(d, r)));
  return criteria;
}

}  // namespace tandem::derivatives

namespace tandem::derivatives {

namespace {

// Damping ratio of the Dutch roll (1 when the asymmetric motion has no oscillatory pair).
double dutch_roll_damping(const Aircraft& aircraft, const dynamics::ReferenceQuantities& r) {
  const auto a = asymmetric_derivatives(aircraft);
  const auto roots = dynamics::eigenvalues(dynamics::asymmetric_state_space(a, r).A);
  for (const auto& mode :
       dynamics::classify_modes(roots, dynamics::Motion::asymmetric, r.span_m / r.V0_m_s)) {
    if (mode.kind == dynamics::ModeKind::dutch_roll && mode.oscillatory) return mode.damping_ratio;
  }
  return 1.0;
}

}  // namespace

DihedralChoice dihedral_for_dutch_roll(const Aircraft& aircraft,
                                       const dynamics::ReferenceQuantities& r,
                                       double front_limit_rad, double rear_limit_rad,
                                       double min_damping) {
  Aircraft trial = aircraft;
  const auto damping_at = [&](double t) {
    trial.front.dihedral_rad = t * front_limit_rad;
    trial.rear.dihedral_rad = t * rear_limit_rad;
    return dutch_roll_damping(trial, r);
  };
  DihedralChoice choice;
  choice.limit_damping = damping_at(1.0);
  double low = 0.0, high = 1.0;
  if (damping_at(0.0) >= min_damping) {
    high = 0.0;
  } else if (choice.limit_damping < min_damping) {
    choice.front_rad = front_limit_rad;
    choice.rear_rad = rear_limit_rad;
    choice.dutch_roll_damping = choice.limit_damping;
    return choice;
  } else {
    for (int i = 0; i < 60 && high - low > 1e-12; ++i) {
      const double mid = 0.5 * (low + high);
      (damping_at(mid) >= min_damping ? high : low) = mid;
    }
  }
  choice.front_rad = high * front_limit_rad;
  choice.rear_rad = high * rear_limit_rad;
  choice.dutch_roll_damping = damping_at(high);
  choice.feasible = true;
  return choice;
}

}  // namespace tandem::derivatives

namespace tandem::derivatives {

StabilityBoundary stability_boundary(dynamics::AsymmetricDerivatives d,
                                     const dynamics::ReferenceQuantities& r, double minus_clb,
                                     double max_cnb) {
  StabilityBoundary boundary;
  d.Clb = -minus_clb;
  boundary.spiral_cnb = d.Clb * d.Cnr / d.Clr;  // Eq 64 = 0
  // C_n_beta enters only C2 (Eq 71), so A(C_n_beta) = A(0) + C_n_beta u e_0^T (rank one) and
  // every coefficient of det(lI - A) is affine in C_n_beta: two polynomials give them all, and
  // Eq 65 is a cubic in C_n_beta.
  d.Cnb = 0.0;
  const auto at_zero =
      dynamics::characteristic_polynomial(dynamics::asymmetric_system_matrix(d, r));
  d.Cnb = 1.0;
  const auto at_one = dynamics::characteristic_polynomial(dynamics::asymmetric_system_matrix(d, r));
  const auto routh_at = [&](double cnb) {
    std::array<double, 5> p;
    for (std::size_t k = 0; k < p.size(); ++k) p[k] = at_zero[k] + cnb * (at_one[k] - at_zero[k]);
    return routh_discriminant(p);
  };
  // Scan for the first sign change of Eq 65 in C_n_beta, then bisect it.
  constexpr int kScan = 200;
  double low = max_cnb / kScan, r_low = routh_at(low);
  boundary.dutch_roll_cnb = max_cnb;
  for (int i = 2; i <= kScan; ++i) {
    const double high = max_cnb * i / kScan;
    const double r_high = routh_at(high);
    if ((r_low > 0.0) != (r_high > 0.0)) {
      double a = low, b = high;
      for (int k = 0; k < 60 && b - a > 1e-14; ++k) {
        const double mid = 0.5 * (a + b);
        ((routh_at(mid) > 0.0) == (r_low > 0.0) ? a : b) = mid;
      }
      boundary.dutch_roll_cnb = 0.5 * (a + b);
      boundary.dutch_roll_found = true;
      return boundary;
    }
    low = high;
    r_low = r_high;
  }
  return boundary;
}

}  // namespace tandem::derivatives
