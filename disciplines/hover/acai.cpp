#include "disciplines/hover/acai.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>

namespace tandem::hover {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A 3-subset whose cross product is this small relative to |u||v||w| has rank < 3. Nearly
// dependent subsets that pass give a valid (if not facet) direction: for any unit direction the
// slab distance bounds the true distance from above, so they cannot lower a positive ACAI.
constexpr double kRankTolerance = 1e-12;

// |ACAI| below this fraction of the problem's scale (weight plus sum |b_k| K_k) is rounding: a
// set with G on its boundary (Du's hexacopter with a rotor out) gives +-1e-16 instead of 0.
constexpr double kZeroTolerance = 1e-10;

// Bound on the rounding error of a computed rank ratio |n| / (|u| |v| |w|): each of the four
// 3x3 minors sums three products of a column entry and a 2x2 minor, about 30 unit roundoffs of
// |u| |v| |w| each, and the norm of four of them doubles it.
constexpr double kRatioRounding = 64.0 * std::numeric_limits<double>::epsilon();

// Largest singular value of the shear S = I + d u e0^T (|u| = 1, u orthogonal to e0): that of
// [[1, 0], [d, 1]], (sqrt(d^2 + 4) + d) / 2; the smallest is its inverse (det S = 1).
double shear_largest_singular_value(double d) { return 0.5 * (std::sqrt(d * d + 4.0) + d); }

std::size_t choose3(std::size_t m) { return m < 3 ? 0 : m * (m - 1) * (m - 2) / 6; }

double norm(const Column& c) {
  return std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
}

// Facet j's two support values h_j(+n), h_j(-n) without the failed generators, at the columns
// of `frame`.
void supports_without(const FacetTable& table, const FacetFrame& frame, std::size_t j,
                      RotorMask failed, double& positive, double& negative) {
  positive = table.positive_support[j];
  negative = table.negative_support[j];
  const double* row = &table.contribution[j * table.rotor_count];
  for (RotorMask bits = failed; bits != 0; bits &= bits - 1) {
    const double c = row[std::countr_zero(bits)];
    if (c > 0.0) {
      positive -= c;
    } else {
      negative += c;
    }
  }
  positive *= frame.inverse_length[j];
  negative *= frame.inverse_length[j];
}

// Du's toolbox rule: the smallest facet distance when none is negative, else minus the smallest
// |facet distance|. No facet (fewer than three independent generators): the set has no interior.
double du_index(std::size_t facets_used, double min_distance, double min_abs_distance,
                double tolerance) {
  if (facets_used == 0) return 0.0;
  const double index = min_distance >= 0.0 ? min_distance : -min_abs_distance;
  return std::abs(index) <= tolerance ? 0.0 : index;
}

// Raises scale (>= 0) to the smallest s >= 0 with s * slope >= needed (slope >= 0) when that is
// larger. The product test skips the division where the quotient cannot exceed scale: a margin of
// four roundings keeps the result that of max(scale, needed / slope).
constexpr double kRaiseMargin = 1.0 - 4.0 * std::numeric_limits<double>::epsilon();
void raise_to_lower_bound(double slope, double needed, double& scale) {
  if (needed <= 0.0 || needed < kRaiseMargin * scale * slope) return;
  scale = std::max(scale, slope > 0.0 ? needed / slope : kInfinity);
}

}  // namespace

Column effectiveness_column(const Rotor& rotor, double cg_x_m, double cg_y_m) {
  const double eta = rotor.efficiency;
  return {eta, -eta * (rotor.y_m - cg_y_m), eta * (cg_x_m - rotor.x_m),
          eta * rotor.spin * rotor.torque_coefficient_m};
}

void build_facets(std::span<const Column> columns, std::span<const double> max_thrust_n,
                  FacetTable& table) {
  assert(columns.size() == max_thrust_n.size() && columns.size() <= kMaxRotors);
  const std::size_t m = columns.size();
  const std::size_t capacity = choose3(m);
  table.rotor_count = m;
  table.facet_count = 0;
  table.members.resize(capacity);
  table.contribution.resize(capacity * m);
  table.positive_support.resize(capacity);
  table.negative_support.resize(capacity);
  table.largest_positive_contribution.resize(capacity);
  table.largest_negative_contribution.resize(capacity);
  table.positive_support_without.resize(capacity * m);
  table.negative_support_without.resize(capacity * m);
  table.unspanned_facet_count.fill(0);
  for (std::vector<double>& component : table.normal) component.resize(capacity);
  table.generator.resize(m);
  table.smallest_facet_ratio = kInfinity;
  table.largest_rejected_ratio = -kInfinity;
  std::array<double, kMaxRotors> column_norm{};
  double generator_norm_sum = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    column_norm[k] = norm(columns[k]);
    generator_norm_sum += column_norm[k] * max_thrust_n[k];
    for (std::size_t r = 0; r < 4; ++r) table.generator[k][r] = columns[k][r] * max_thrust_n[k];
  }
  // Rows (a, b) of the 2x2 minors of two columns, and for each row r left out of the 3x3 minor
  // the three rows kept, as indices into the minor list.
  static constexpr int kPairRows[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  static constexpr int kPairIndex[4][4] = {
      {-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i + 1; j < m; ++j) {
      const Column& v = columns[i];
      const Column& w = columns[j];
      std::array<double, 6> minor{};
      for (int p = 0; p < 6; ++p) {
        const int a = kPairRows[p][0], b = kPairRows[p][1];
        minor[p] = v[a] * w[b] - v[b] * w[a];
      }
      for (std::size_t k = j + 1; k < m; ++k) {
        const Column& u = columns[k];
        // Generalised cross product: n_r = (-1)^r det of [u v w] without row r, expanded along u.
        Column n{};
        for (int r = 0; r < 4; ++r) {
          int rows[3], c = 0;
          for (int q = 0; q < 4; ++q) {
            if (q != r) rows[c++] = q;
          }
          const double det = u[rows[0]] * minor[kPairIndex[rows[1]][rows[2]]] -
                             u[rows[1]] * minor[kPairIndex[rows[0]][rows[2]]] +
                             u[rows[2]] * minor[kPairIndex[rows[0]][rows[1]]];
          n[r] = (r % 2 == 0) ? det : -det;
        }
        const double length = norm(n);
        const double norms = column_norm[i] * column_norm[j] * column_norm[k];
        // A zero column stays zero under any shear: its subsets are left out in every frame.
        const double ratio = norms > 0.0 ? length / norms : 0.0;
        if (!(length > kRankTolerance * norms)) {
          if (norms > 0.0)
            table.largest_rejected_ratio = std::max(table.largest_rejected_ratio, ratio);
          continue;
        }
        table.smallest_facet_ratio = std::min(table.smallest_facet_ratio, ratio);
        for (double& x : n) x /= length;
        const std::size_t f = table.facet_count++;
        const RotorMask spanning = (RotorMask{1} << i) | (RotorMask{1} << j) | (RotorMask{1} << k);
        double* row = &table.contribution[f * m];
        double positive = 0.0, negative = 0.0, largest_positive = 0.0, largest_negative = 0.0;
        for (std::size_t g = 0; g < m; ++g) {
          const Column& b = columns[g];
          const double c =
              ((spanning >> g) & 1U) != 0U
                  ? 0.0
                  : (n[0] * b[0] + n[1] * b[1] + n[2] * b[2] + n[3] * b[3]) * max_thrust_n[g];
          row[g] = c;
          if (c > 0.0) {
            positive += c;
            largest_positive = std::max(largest_positive, c);
          } else {
            negative -= c;
            largest_negative = std::max(largest_negative, -c);
          }
        }
        for (std::size_t r = 0; r < n.size(); ++r) table.normal[r][f] = n[r];
        table.members[f] = spanning;
        table.positive_support[f] = positive;
        table.negative_support[f] = negative;
        table.largest_positive_contribution[f] = largest_positive;
        table.largest_negative_contribution[f] = largest_negative;
        double* positive_without = &table.positive_support_without[f * m];
        double* negative_without = &table.negative_support_without[f * m];
        for (std::size_t g = 0; g < m; ++g) {
          const bool spans = ((spanning >> g) & 1U) != 0U;
          const double c = row[g];
          positive_without[g] = spans ? kInfinity : c > 0.0 ? positive - c : positive;
          negative_without[g] = spans ? kInfinity : c > 0.0 ? negative : negative + c;
          if (!spans) ++table.unspanned_facet_count[g];
        }
      }
    }
  }
  FacetFrame& frame = table.frame;
  frame.thrust_normal.resize(table.facet_count);
  frame.inverse_length.assign(table.facet_count, 1.0);
  std::copy_n(table.normal[0].begin(), table.facet_count, frame.thrust_normal.begin());
  frame.generator_norm_sum = generator_norm_sum;
}

bool shear_facets(const FacetTable& table, double cg_shift_x_m, double cg_shift_y_m,
                  FacetFrame& frame) {
  const double sigma = shear_largest_singular_value(std::hypot(cg_shift_x_m, cg_shift_y_m));
  const double ratio_factor = (sigma * sigma) * (sigma * sigma);
  const bool facets_stay =
      table.facet_count == 0 ||
      (table.smallest_facet_ratio - kRatioRounding) / ratio_factor - kRatioRounding >
          kRankTolerance;
  const bool rejected_stay =
      !(table.largest_rejected_ratio >= 0.0) ||
      (table.largest_rejected_ratio + kRatioRounding) * ratio_factor + kRatioRounding <
          kRankTolerance;
  if (!facets_stay || !rejected_stay) return false;
  frame.thrust_normal.resize(table.facet_count);
  frame.inverse_length.resize(table.facet_count);
  const double* n0 = table.normal[0].data();
  const double* n1 = table.normal[1].data();
  const double* n2 = table.normal[2].data();
  const double* n3 = table.normal[3].data();
  double* thrust_normal = frame.thrust_normal.data();
  double* inverse_length = frame.inverse_length.data();
  for (std::size_t f = 0; f < table.facet_count; ++f) {
    // S^-T n: only the thrust component changes.
    const double thrust = n0[f] - cg_shift_y_m * n1[f] - cg_shift_x_m * n2[f];
    inverse_length[f] =
        1.0 / std::sqrt(thrust * thrust + n1[f] * n1[f] + n2[f] * n2[f] + n3[f] * n3[f]);
    thrust_normal[f] = thrust * inverse_length[f];
  }
  frame.generator_norm_sum = 0.0;
  for (const Column& g : table.generator) {
    frame.generator_norm_sum +=
        norm({g[0], g[1] + cg_shift_y_m * g[0], g[2] + cg_shift_x_m * g[0], g[3]});
  }
  return true;
}

namespace {

// Calls visit(positive, negative, g) for every facet that no failed rotor spans, with its
// support values without the failed rotors (supports_without) and n.G at weight_n; returns how
// many facets it visited.
template <typename Visit>
std::size_t for_each_surviving_facet(const FacetTable& table, const FacetFrame& frame,
                                     double weight_n, RotorMask failed, Visit&& visit) {
  std::size_t used = 0;
  for (std::size_t j = 0; j < table.facet_count; ++j) {
    if ((table.members[j] & failed) != 0U) continue;
    double positive = 0.0, negative = 0.0;
    supports_without(table, frame, j, failed, positive, negative);
    visit(positive, negative, frame.thrust_normal[j] * weight_n);
    ++used;
  }
  return used;
}

}  // namespace

double acai(const FacetTable& table, const FacetFrame& frame, double weight_n, double thrust_scale,
            RotorMask failed) {
  double min_distance = kInfinity, min_abs_distance = kInfinity;
  const std::size_t used = for_each_surviving_facet(
      table, frame, weight_n, failed, [&](double positive, double negative, double g) {
        const double distance = std::min(thrust_scale * positive - g, thrust_scale * negative + g);
        min_distance = std::min(min_distance, distance);
        min_abs_distance = std::min(min_abs_distance, std::abs(distance));
      });
  const double scale = weight_n + thrust_scale * frame.generator_norm_sum;
  return du_index(used, min_distance, min_abs_distance, kZeroTolerance * scale);
}

namespace {

// Bounds on the single-failure sweeps are as safe as their bounding of rounded values: an
// ordinary slack of this fraction of the problem's scale (weight plus sum |b_k| K_k), on top of
// the monotonicity of every rounded operation, which alone keeps each bound on its side.
constexpr double kBoundSlack = 1e-12;

// Facets of a table at most (every 3-subset of kMaxRotors generators), and one value per facet,
// kept on the stack during a sweep.
constexpr std::size_t kMaxFacets = kMaxRotors * (kMaxRotors - 1) * (kMaxRotors - 2) / 6;
using FacetValues = std::array<double, kMaxFacets>;

// max over the rotors k of min over the facets j that k does not span of values[j]: every rotor
// but the three of the smallest facet may use that facet; a second pass finds the smallest facet
// each of those three does not span. -infinity with no rotor, +infinity when a rotor spans every
// facet. `smallest` is set to the smallest value (+infinity with no facet).
double largest_smallest_unspanned(const FacetTable& table, const FacetValues& values,
                                  double& smallest) {
  smallest = kInfinity;
  if (table.facet_count == 0) return kInfinity;
  std::size_t best = 0;
  for (std::size_t j = 1; j < table.facet_count; ++j) {
    if (values[j] < values[best]) best = j;
  }
  smallest = values[best];
  std::array<int, 3> own{};
  RotorMask bits = table.members[best];
  for (int& rotor : own) {
    rotor = std::countr_zero(bits);
    bits &= bits - 1;
  }
  std::array<double, 3> own_smallest = {kInfinity, kInfinity, kInfinity};
  for (std::size_t j = 0; j < table.facet_count; ++j) {
    for (std::size_t r = 0; r < own.size(); ++r) {
      if (((table.members[j] >> own[r]) & 1U) == 0U) {
        own_smallest[r] = std::min(own_smallest[r], values[j]);
      }
    }
  }
  double largest = table.rotor_count > 3 ? values[best] : -kInfinity;
  for (const double v : own_smallest) largest = std::max(largest, v);
  return largest;
}

// Facet j's distance min(s h+ - g, s h- + g) with its supports lowered by `lowered_*` (0 for
// the nominal distance), computed as FailureMinima::visit computes a failure's distance.
double facet_distance(const FacetTable& table, const FacetFrame& frame, std::size_t j,
                      double weight_n, double thrust_scale, double lowered_positive,
                      double lowered_negative) {
  const double inverse_length = frame.inverse_length[j];
  const double g = frame.thrust_normal[j] * weight_n;
  return std::min(
      thrust_scale * ((table.positive_support[j] - lowered_positive) * inverse_length) - g,
      thrust_scale * ((table.negative_support[j] - lowered_negative) * inverse_length) + g);
}

// True when no single failure can make facet j require more than `scale`: on each side the
// supports lowered by their largest contribution need nothing, or pass raise_to_lower_bound's own
// test for keeping `scale`. A failure's slope is at least the lowered one (rounding is monotone),
// so raise_to_lower_bound then keeps `scale` for every failure.
bool lowered_requirement_below(const FacetTable& table, const FacetFrame& frame, std::size_t j,
                               double weight_n, double threshold, double scale) {
  const double inverse_length = frame.inverse_length[j];
  const double g = frame.thrust_normal[j] * weight_n;
  const auto below = [&](double slope, double needed) {
    return needed <= 0.0 || needed < kRaiseMargin * scale * slope;
  };
  return below(
             (table.positive_support[j] - table.largest_positive_contribution[j]) * inverse_length,
             threshold + g) &&
         below(
             (table.negative_support[j] - table.largest_negative_contribution[j]) * inverse_length,
             threshold - g);
}

// Each failure's smallest facet distance and smallest |facet distance| over the facets visited.
struct FailureMinima {
  std::array<double, kMaxRotors> distance;
  std::array<double, kMaxRotors> abs_distance;

  FailureMinima() {
    distance.fill(kInfinity);
    abs_distance.fill(kInfinity);
  }

  // Facet j's distance for every failure, as acai() computes it for the facets a failure leaves.
  // Where rotor k spans the facet its supports without k are +infinity, so the distance is
  // +infinity (or NaN at thrust_scale 0), which std::min(minimum, d) never takes. Branch-free
  // over the rotors, so the loop vectorises.
  void visit(const FacetTable& table, const FacetFrame& frame, std::size_t j, double weight_n,
             double thrust_scale) {
    const std::size_t m = table.rotor_count;
    const double* positive = &table.positive_support_without[j * m];
    const double* negative = &table.negative_support_without[j * m];
    const double inverse_length = frame.inverse_length[j];
    const double g = frame.thrust_normal[j] * weight_n;
    for (std::size_t k = 0; k < m; ++k) {
      const double d = std::min(thrust_scale * (positive[k] * inverse_length) - g,
                                thrust_scale * (negative[k] * inverse_length) + g);
      distance[k] = std::min(distance[k], d);
      abs_distance[k] = std::min(abs_distance[k], std::abs(d));
    }
  }
};

}  // namespace

double single_failure_acai(const FacetTable& table, const FacetFrame& frame, double weight_n,
                           double thrust_scale, std::span<double> result) {
  assert(result.size() == table.rotor_count);
  // Every facet's nominal distance (which also gives acai() with every rotor working) and its
  // distance with the supports lowered by their largest contributions, below any failure's.
  // (No reduction in this loop, so that it runs in vector registers.)
  FacetValues nominal, lowered;
  for (std::size_t j = 0; j < table.facet_count; ++j) {
    nominal[j] = facet_distance(table, frame, j, weight_n, thrust_scale, 0.0, 0.0);
    lowered[j] = facet_distance(table, frame, j, weight_n, thrust_scale,
                                table.largest_positive_contribution[j],
                                table.largest_negative_contribution[j]);
  }
  const double scale = weight_n + thrust_scale * frame.generator_norm_sum;
  double min_distance = kInfinity;
  const double bound =
      largest_smallest_unspanned(table, nominal, min_distance) + kBoundSlack * scale;
  // Du's index reads the smallest |distance| only when some distance is negative.
  double min_abs_distance = kInfinity;
  if (min_distance < 0.0) {
    for (std::size_t j = 0; j < table.facet_count; ++j) {
      min_abs_distance = std::min(min_abs_distance, std::abs(nominal[j]));
    }
  }
  FailureMinima minima;
  for (std::size_t j = 0; j < table.facet_count; ++j) {
    if (!(lowered[j] > bound)) minima.visit(table, frame, j, weight_n, thrust_scale);
  }
  // A negative failure reports its smallest |distance|: the facets left out whose distances,
  // all in [lowered, nominal], can come closer to 0 than the largest such |distance| found. The
  // facets left out cannot lower any failure's distance (each is above the bound), so the
  // negative failures are those found now, and their |distance|s only shrink as facets are
  // visited: the reach is taken again after each visit, and a facet skipped against it stays
  // out of reach of every negative failure's final |distance|.
  const auto largest_negative_abs = [&] {
    double largest = -kInfinity;
    for (std::size_t k = 0; k < table.rotor_count; ++k) {
      if (minima.distance[k] < 0.0) largest = std::max(largest, minima.abs_distance[k]);
    }
    return largest;
  };
  const double largest_abs = largest_negative_abs();
  if (largest_abs >= 0.0) {
    double reach = largest_abs + kBoundSlack * scale;
    for (std::size_t j = 0; j < table.facet_count; ++j) {
      if (!(lowered[j] > bound)) continue;  // visited above
      const double gap = lowered[j] > 0.0 ? lowered[j] : nominal[j] < 0.0 ? -nominal[j] : 0.0;
      if (gap > reach) continue;
      minima.visit(table, frame, j, weight_n, thrust_scale);
      reach = largest_negative_abs() + kBoundSlack * scale;
    }
  }
  const double tolerance = kZeroTolerance * scale;
  for (std::size_t k = 0; k < table.rotor_count; ++k) {
    result[k] = du_index(table.unspanned_facet_count[k], minima.distance[k], minima.abs_distance[k],
                         tolerance);
  }
  return du_index(table.facet_count, min_distance, min_abs_distance, tolerance);
}

double worst_single_failure_required_thrust_scale(const FacetTable& table, const FacetFrame& frame,
                                                  double weight_n, double threshold,
                                                  std::size_t& deciding_facet, double ceiling) {
  assert(threshold > 0.0);
  const std::size_t m = table.rotor_count;
  // A rotor that spans every facet leaves none when it fails: no scale suffices.
  for (std::size_t k = 0; k < m; ++k) {
    if (table.unspanned_facet_count[k] == 0) return kInfinity;
  }
  double largest = 0.0;
  const auto visit = [&](std::size_t j) {
    const double* positive = &table.positive_support_without[j * m];
    const double* negative = &table.negative_support_without[j * m];
    const double inverse_length = frame.inverse_length[j];
    const double g = frame.thrust_normal[j] * weight_n;
    const double before = largest;
    for (std::size_t k = 0; k < m; ++k) {
      if (((table.members[j] >> k) & 1U) != 0U) continue;
      raise_to_lower_bound(positive[k] * inverse_length, threshold + g, largest);
      raise_to_lower_bound(negative[k] * inverse_length, threshold - g, largest);
    }
    if (largest > before) deciding_facet = j;
  };
  const std::size_t first = deciding_facet;
  if (first < table.facet_count) visit(first);
  for (std::size_t j = 0; j < table.facet_count && largest < ceiling; ++j) {
    if (j == first || lowered_requirement_below(table, frame, j, weight_n, threshold, largest)) {
      continue;
    }
    visit(j);
  }
  return largest;
}

double required_thrust_scale(const FacetTable& table, const FacetFrame& frame, double weight_n,
                             double threshold, RotorMask failed) {
  assert(threshold > 0.0);
  double scale = 0.0;
  const std::size_t used = for_each_surviving_facet(
      table, frame, weight_n, failed, [&](double positive, double negative, double g) {
        // min(s h+ - g, s h- + g) >= threshold, one linear condition per side of the slab.
        raise_to_lower_bound(positive, threshold + g, scale);
        raise_to_lower_bound(negative, threshold - g, scale);
      });
  return used == 0 ? kInfinity : scale;
}

}  // namespace tandem::hover
