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

std::size_t choose3(std::size_t m) { return m < 3 ? 0 : m * (m - 1) * (m - 2) / 6; }

double norm(const Column& c) {
  return std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
}

// Removes the failed generators' contributions from facet j's two support values.
void remove_failed(const FacetTable& table, std::size_t j, RotorMask failed, double& positive,
                   double& negative) {
  const double* row = &table.contribution[j * table.rotor_count];
  for (RotorMask bits = failed; bits != 0; bits &= bits - 1) {
    const double c = row[std::countr_zero(bits)];
    if (c > 0.0) {
      positive -= c;
    } else {
      negative += c;
    }
  }
}

// Du's toolbox rule: the smallest facet distance when none is negative, else minus the smallest
// |facet distance|. No facet (fewer than three independent generators): the set has no interior.
double du_index(std::size_t facets_used, double min_distance, double min_abs_distance,
                double tolerance) {
  if (facets_used == 0) return 0.0;
  const double index = min_distance >= 0.0 ? min_distance : -min_abs_distance;
  return std::abs(index) <= tolerance ? 0.0 : index;
}

// Smallest s >= 0 with s * slope >= needed.
double lower_bound_on_scale(double slope, double needed) {
  if (needed <= 0.0) return 0.0;
  return slope > 0.0 ? needed / slope : kInfinity;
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
  table.thrust_normal.resize(capacity);
  table.members.resize(capacity);
  table.contribution.resize(capacity * m);
  table.positive_support.resize(capacity);
  table.negative_support.resize(capacity);
  std::array<double, kMaxRotors> column_norm{};
  table.generator_norm_sum = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    column_norm[k] = norm(columns[k]);
    table.generator_norm_sum += column_norm[k] * max_thrust_n[k];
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
        if (!(length > kRankTolerance * column_norm[i] * column_norm[j] * column_norm[k])) {
          continue;
        }
        for (double& x : n) x /= length;
        const std::size_t f = table.facet_count++;
        const RotorMask spanning = (RotorMask{1} << i) | (RotorMask{1} << j) | (RotorMask{1} << k);
        double* row = &table.contribution[f * m];
        double positive = 0.0, negative = 0.0;
        for (std::size_t g = 0; g < m; ++g) {
          const Column& b = columns[g];
          const double c =
              ((spanning >> g) & 1U) != 0U
                  ? 0.0
                  : (n[0] * b[0] + n[1] * b[1] + n[2] * b[2] + n[3] * b[3]) * max_thrust_n[g];
          row[g] = c;
          if (c > 0.0) {
            positive += c;
          } else {
            negative -= c;
          }
        }
        table.thrust_normal[f] = n[0];
        table.members[f] = spanning;
        table.positive_support[f] = positive;
        table.negative_support[f] = negative;
      }
    }
  }
}

double acai(const FacetTable& table, double weight_n, double thrust_scale, RotorMask failed) {
  double min_distance = kInfinity, min_abs_distance = kInfinity;
  std::size_t used = 0;
  for (std::size_t j = 0; j < table.facet_count; ++j) {
    if ((table.members[j] & failed) != 0U) continue;
    double positive = table.positive_support[j], negative = table.negative_support[j];
    remove_failed(table, j, failed, positive, negative);
    const double g = table.thrust_normal[j] * weight_n;
    const double distance = std::min(thrust_scale * positive - g, thrust_scale * negative + g);
    min_distance = std::min(min_distance, distance);
    min_abs_distance = std::min(min_abs_distance, std::abs(distance));
    ++used;
  }
  const double scale = weight_n + thrust_scale * table.generator_norm_sum;
  return du_index(used, min_distance, min_abs_distance, kZeroTolerance * scale);
}

void single_failure_acai(const FacetTable& table, double weight_n, double thrust_scale,
                         std::span<double> result) {
  assert(result.size() == table.rotor_count);
  for (std::size_t k = 0; k < table.rotor_count; ++k) {
    result[k] = acai(table, weight_n, thrust_scale, RotorMask{1} << k);
  }
}

double required_thrust_scale(const FacetTable& table, double weight_n, double threshold,
                             RotorMask failed) {
  assert(threshold > 0.0);
  double scale = 0.0;
  std::size_t used = 0;
  for (std::size_t j = 0; j < table.facet_count; ++j) {
    if ((table.members[j] & failed) != 0U) continue;
    double positive = table.positive_support[j], negative = table.negative_support[j];
    remove_failed(table, j, failed, positive, negative);
    const double g = table.thrust_normal[j] * weight_n;
    // min(s h+ - g, s h- + g) >= threshold, one linear condition per side of the slab.
    scale = std::max(scale, lower_bound_on_scale(positive, threshold + g));
    scale = std::max(scale, lower_bound_on_scale(negative, threshold - g));
    ++used;
  }
  return used == 0 ? kInfinity : scale;
}

}  // namespace tandem::hover
