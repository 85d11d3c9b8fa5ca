#include "disciplines/derivatives/lateral_criteria.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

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

namespace {

// A polynomial in C_n_beta: p_k = z_k + c s_k (one coefficient of det(lI - A)), and a cubic.
using Affine = std::array<double, 2>;
using Cubic = std::array<double, 4>;  // ascending powers of C_n_beta

Cubic product(const Affine& a, const Affine& b, const Affine& c) {
  const double ab0 = a[0] * b[0], ab1 = a[0] * b[1] + a[1] * b[0], ab2 = a[1] * b[1];
  return {ab0 * c[0], ab0 * c[1] + ab1 * c[0], ab1 * c[1] + ab2 * c[0], ab2 * c[1]};
}

double horner(const Cubic& q, double cnb) {
  return ((q[3] * cnb + q[2]) * cnb + q[1]) * cnb + q[0];
}

// Eq 65 as a cubic in C_n_beta, R = p1 p2 p3 - p0 p3^2 - p1^2 p4, with the size of its terms at
// the largest C_n_beta of the scan: both this cubic and the affine evaluation of the scan compute
// R with an error of a few tens of ulps of that size, so where |cubic| exceeds kProof of it the
// scan's sign is the cubic's.
struct RouthCubic {
  Cubic r{};
  double term_size = 0;
  static constexpr double kProof = 1e-8;
};

RouthCubic routh_cubic(const std::array<Affine, 5>& p, double max_cnb) {
  RouthCubic cubic;
  const Cubic bcd = product(p[1], p[2], p[3]), ad2 = product(p[0], p[3], p[3]),
              b2e = product(p[1], p[1], p[4]);
  for (std::size_t j = 0; j < cubic.r.size(); ++j) cubic.r[j] = bcd[j] - ad2[j] - b2e[j];
  std::array<double, 5> size;
  for (std::size_t k = 0; k < size.size(); ++k) {
    size[k] = std::abs(p[k][0]) + max_cnb * std::abs(p[k][1]);
  }
  cubic.term_size =
      size[1] * size[2] * size[3] + size[0] * size[3] * size[3] + size[1] * size[1] * size[4];
  return cubic;
}

// The ends of the pieces on which the cubic is monotone, up to `to`: its stationary points inside
// (from, to) in ascending order, then `to`.
struct MonotonePieces {
  std::array<double, 3> ends{};
  std::size_t count = 0;
};

MonotonePieces monotone_pieces(const Cubic& q, double from, double to) {
  // The slope 3 q3 c^2 + 2 q2 c + q1 is 0 at the stationary points.
  const double a = 3.0 * q[3], b = 2.0 * q[2], c = q[1];
  std::array<double, 2> stationary{};
  std::size_t found = 0;
  if (a == 0.0) {
    if (b != 0.0) stationary[found++] = -c / b;
  } else if (const double discriminant = b * b - 4.0 * a * c; discriminant >= 0.0) {
    const double root = std::sqrt(discriminant);
    stationary = {(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)};
    if (stationary[1] < stationary[0]) std::swap(stationary[0], stationary[1]);
    found = 2;
  }
  MonotonePieces pieces;
  for (std::size_t i = 0; i < found; ++i) {
    if (stationary[i] > from && stationary[i] < to) pieces.ends[pieces.count++] = stationary[i];
  }
  pieces.ends[pieces.count++] = to;
  return pieces;
}

// The scan's grid, C_n_beta = max_cnb i / points for i = 1 .. points, as the scan computes it.
struct Grid {
  double max_cnb;
  int points;
  [[nodiscard]] double at(int i) const { return max_cnb * i / points; }
  // The last grid index whose C_n_beta is at most `cnb` (0 when none).
  [[nodiscard]] int last_at_or_below(double cnb) const {
    int i = std::clamp(static_cast<int>(std::floor(cnb / max_cnb * points)), 0, points);
    while (i < points && at(i + 1) <= cnb) ++i;
    while (i > 0 && at(i) > cnb) --i;
    return i;
  }
};

// The last grid index k such that Eq 65 has, provably, the sign it has at index 1 at every index
// 1 .. k: there the first sign change of the scan cannot lie, so the scan may start at k. Between
// its stationary points the cubic is monotone, so on each such piece the indices where it keeps
// that sign by the proof margin (twice it, for the rounding of this evaluation) are a prefix,
// bounded by its end points. 1 when nothing is proven.
int last_proven_index(const RouthCubic& cubic, const Grid& grid) {
  const double threshold = 2.0 * RouthCubic::kProof * cubic.term_size;
  const double first = horner(cubic.r, grid.at(1));
  if (!(threshold > 0.0) || !(std::abs(first) >= threshold)) return 1;
  const double sign = first > 0.0 ? 1.0 : -1.0;
  const auto proven = [&](int i) { return sign * horner(cubic.r, grid.at(i)) >= threshold; };
  const MonotonePieces pieces = monotone_pieces(cubic.r, grid.at(1), grid.max_cnb);
  int last = 1;
  for (std::size_t piece = 0; piece < pieces.count; ++piece) {
    const double end = pieces.ends[piece];
    const int from = last + 1, to = grid.last_at_or_below(end);
    if (to < from) continue;
    if (!proven(from)) return last;
    if (proven(to)) {
      last = to;
      continue;
    }
    int low = from, high = to;  // proven at low, not at high
    while (high - low > 1) {
      const int mid = low + (high - low) / 2;
      (proven(mid) ? low : high) = mid;
    }
    return low;
  }
  return last;
}

}  // namespace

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
  std::array<Affine, 5> affine;
  for (std::size_t k = 0; k < affine.size(); ++k) affine[k] = {at_zero[k], at_one[k] - at_zero[k]};
  const auto routh_at = [&](double cnb) {
    std::array<double, 5> p;
    for (std::size_t k = 0; k < p.size(); ++k) p[k] = affine[k][0] + cnb * affine[k][1];
    return routh_discriminant(p);
  };
  // The first sign change of Eq 65 on a grid of C_n_beta, then bisected. The grid points where
  // the cubic proves the sign are skipped: the result is the full scan's, bit for bit.
  const Grid grid{.max_cnb = max_cnb, .points = 200};
  const int start = last_proven_index(routh_cubic(affine, max_cnb), grid);
  double low = grid.at(start), r_low = routh_at(low);
  boundary.dutch_roll_cnb = max_cnb;
  for (int i = start + 1; i <= grid.points; ++i) {
    const double high = grid.at(i);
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
