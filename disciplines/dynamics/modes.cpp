#include "disciplines/dynamics/modes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tandem::dynamics {

std::vector<std::complex<double>> eigenvalues(const Eigen::Matrix4d& a) {
  const Eigen::EigenSolver<Eigen::Matrix4d> solver(a, false);
  std::vector<std::complex<double>> roots(solver.eigenvalues().begin(), solver.eigenvalues().end());
  std::sort(roots.begin(), roots.end(), [](const auto& x, const auto& y) {
    if (x.real() != y.real()) return x.real() < y.real();
    return x.imag() > y.imag();
  });
  return roots;
}

std::string mode_name(ModeKind kind, int aperiodic_root) {
  std::string name;
  switch (kind) {
    case ModeKind::short_period:
      name = "short period";
      break;
    case ModeKind::phugoid:
      name = "phugoid";
      break;
    case ModeKind::aperiodic_roll:
      name = "aperiodic roll";
      break;
    case ModeKind::dutch_roll:
      name = "Dutch roll";
      break;
    case ModeKind::spiral:
      name = "spiral";
      break;
    case ModeKind::coupled_roll_spiral:
      name = "coupled roll-spiral";
      break;
  }
  if (aperiodic_root > 0) name += " (aperiodic " + std::to_string(aperiodic_root) + ")";
  return name;
}

namespace {

Mode make_mode(ModeKind kind, int aperiodic_root, std::complex<double> root,
               double reference_time_s) {
  Mode mode;
  mode.kind = kind;
  mode.aperiodic_root = aperiodic_root;
  mode.name = mode_name(kind, aperiodic_root);
  const double tolerance = 1e-12 * std::max(1.0, std::abs(root));
  mode.oscillatory = std::abs(root.imag()) > tolerance;
  mode.eigenvalue_per_s = mode.oscillatory
                              ? std::complex<double>(root.real(), std::abs(root.imag()))
                              : std::complex<double>(root.real(), 0.0);
  mode.normalised = mode.eigenvalue_per_s * reference_time_s;
  mode.natural_frequency_rad_s = std::abs(mode.eigenvalue_per_s);
  mode.damping_ratio = mode.natural_frequency_rad_s > 0
                           ? -mode.eigenvalue_per_s.real() / mode.natural_frequency_rad_s
                           : 0.0;
  mode.period_s = mode.oscillatory ? 2.0 * std::numbers::pi / mode.eigenvalue_per_s.imag() : 0.0;
  const double re = mode.eigenvalue_per_s.real();
  mode.half_or_double_time_s = re != 0.0 ? std::log(2.0) / std::abs(re) : 0.0;
  mode.stable = re < 0.0;
  return mode;
}

struct Group {
  std::complex<double> root;  // Im >= 0 for a pair
  bool pair;
};

std::vector<Group> group_roots(const std::vector<std::complex<double>>& roots) {
  std::vector<Group> groups;
  std::vector<bool> used(roots.size(), false);
  for (std::size_t i = 0; i < roots.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    const double tolerance = 1e-12 * std::max(1.0, std::abs(roots[i]));
    if (std::abs(roots[i].imag()) <= tolerance) {
      groups.push_back({{roots[i].real(), 0.0}, false});
      continue;
    }
    for (std::size_t j = i + 1; j < roots.size(); ++j) {
      if (!used[j] && std::abs(roots[j] - std::conj(roots[i])) <= 1e-8 * std::abs(roots[i])) {
        used[j] = true;
        break;
      }
    }
    groups.push_back({{roots[i].real(), std::abs(roots[i].imag())}, true});
  }
  return groups;
}

}  // namespace

std::vector<Mode> classify_modes(const std::vector<std::complex<double>>& roots, Motion motion,
                                 double reference_time_s) {
  std::vector<Group> groups = group_roots(roots);
  // Fastest first.
  std::sort(groups.begin(), groups.end(),
            [](const Group& x, const Group& y) { return std::abs(x.root) > std::abs(y.root); });
  std::vector<Group> pairs, reals;
  for (const auto& g : groups) (g.pair ? pairs : reals).push_back(g);
  std::vector<Mode> modes;
  const auto add = [&](ModeKind kind, const Group& g, int aperiodic_root = 0) {
    modes.push_back(make_mode(kind, aperiodic_root, g.root, reference_time_s));
  };
  using enum ModeKind;
  if (motion == Motion::symmetric) {
    if (pairs.size() == 2) {
      add(short_period, pairs[0]);
      add(phugoid, pairs[1]);
    } else if (pairs.size() == 1) {
      // Two real roots and one pair: the real roots are the short period when they are faster.
      const bool reals_fast = std::abs(reals.back().root) > std::abs(pairs[0].root);
      const ModeKind split = reals_fast ? short_period : phugoid;
      add(split, reals[0], 1);
      add(split, reals[1], 2);
      add(reals_fast ? phugoid : short_period, pairs[0]);
    } else {
      add(short_period, reals[0], 1);
      add(short_period, reals[1], 2);
      add(phugoid, reals[2], 1);
      add(phugoid, reals[3], 2);
    }
  } else {
    if (pairs.size() == 1) {
      add(aperiodic_roll, reals.front());
      add(dutch_roll, pairs[0]);
      add(spiral, reals.back());
    } else if (pairs.size() == 2) {
      add(dutch_roll, pairs[0]);
      add(coupled_roll_spiral, pairs[1]);
    } else {
      add(aperiodic_roll, reals[0]);
      add(dutch_roll, reals[1], 1);
      add(dutch_roll, reals[2], 2);
      add(spiral, reals[3]);
    }
  }
  return modes;
}

std::array<double, 5> characteristic_polynomial(const Eigen::Matrix4d& a) {
  // Faddeev-LeVerrier: M_0 = 0, c_n = 1; M_k = A M_{k-1} + c_{n-k+1} I, c_{n-k} = -tr(A M_k)/k.
  std::array<double, 5> coefficients{1.0, 0.0, 0.0, 0.0, 0.0};
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  double c = 1.0;
  for (int k = 1; k <= 4; ++k) {
    m = a * m + c * Eigen::Matrix4d::Identity();
    c = -a.cwiseProduct(m.transpose()).sum() / k;  // tr(A M_k)
    coefficients[static_cast<std::size_t>(k)] = c;
  }
  return coefficients;
}

}  // namespace tandem::dynamics
