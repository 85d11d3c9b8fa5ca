#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

// Available control authority index (ACAI) of a hovering multirotor with fixed rotors (paper
// section IV, after Du, Quan, Yang, Cai, "Controllability analysis for multirotor helicopter rotor
// degradation and failure", JGCD 38(5), 2015, the paper's ref. 22, and their Matlab toolbox,
// ref. 23). Frame: x from the nose positive aft, y positive starboard; SI units.
//
// The control vector is u = F - G with F = [T L M N] (thrust N, roll, pitch, yaw moment N m) and
// G = [m g 0 0 0] (paper Eq 81). The attainable set of F is the zonotope Bf [0, K]. The ACAI is the
// distance from G to its boundary: positive when G is inside (the value is that distance, in the
// mixed N / N m units of F), zero on the boundary. When G is outside, the toolbox returns minus the
// smallest |facet distance|: the sign says "cannot hover in equilibrium with authority in every
// direction", the magnitude is not a distance to the set and is not used for anything here.
namespace tandem::hover {

// Facet bookkeeping keeps one bit per rotor in a 32-bit mask.
inline constexpr std::size_t kMaxRotors = 32;

// One rotor. spin = +1: turns counter-clockwise seen from above, so its reaction torque yaws the
// nose to starboard (+N); -1: clockwise. torque_coefficient_m is Du's k_mu (reaction torque per
// newton of thrust); efficiency is Du's eta in [0, 1] (0 = failed).
struct Rotor {
  double x_m = 0.0;
  double y_m = 0.0;
  double max_thrust_n = 0.0;
  int spin = 1;
  double torque_coefficient_m = 0.0;
  double efficiency = 1.0;
};

// A column of the control effectiveness matrix Bf per newton of thrust: [thrust, roll, pitch, yaw].
using Column = std::array<double, 4>;

// Du et al.'s Bf column in the paper's axes (inputs of Table 6):
// eta [1, -(y - y_cg), x_cg - x, spin k_mu].
// Roll is positive right wing down, pitch positive nose up, yaw positive nose to starboard. The
// ACAI does not depend on these sign choices: flipping a moment axis mirrors the set through G.
[[nodiscard]] Column effectiveness_column(const Rotor& rotor, double cg_x_m, double cg_y_m);

// What a CG shift changes in a facet table (see shear_facets): each facet's unit normal n_j, seen
// through its component n_j[0] along G, and the factor 1 / |S^-T n_j| that turns the table's
// contributions n_j . b_k K_k into those of the shifted columns (1 for the columns the table was
// built from).
struct FacetFrame {
  std::vector<double> thrust_normal;   // n_j[0] of the unit normal at these columns
  std::vector<double> inverse_length;  // factor on the table's contributions and supports
  double generator_norm_sum = 0.0;     // sum_k |b_k| K_k at these columns, the rounding scale
};

// The facets of the zonotope Bf [0, K]: one per 3-subset of generators of rank 3, with the
// subset's unit normal n (4-D generalised cross product) and every generator's contribution
// n . b_k K_k to the support function (exactly 0 for the subset's own generators). Filled by
// build_facets, which reuses the vectors' capacity, so a table kept between calls does not
// allocate. Contributions are linear in K, so one table serves any common thrust scale; a CG shift
// is a shear of the columns, so one table serves every CG near the one it was built at
// (shear_facets).
struct FacetTable {
  std::size_t rotor_count = 0;
  std::size_t facet_count = 0;
  std::vector<std::uint32_t> members;    // bit k set: generator k spans facet j
  std::vector<double> contribution;      // n_j . b_k K_k, facet-major, rotor_count per facet
  std::vector<double> positive_support;  // h_j(+n) = sum_k max(0, n_j . b_k K_k)
  std::vector<double> negative_support;  // h_j(-n) = sum_k max(0, -n_j . b_k K_k)
  // The most one generator adds to each support: max_k max(0, +-n_j . b_k K_k). A failure lowers
  // h_j(+-n) by at most these, which bounds the single-failure sweeps (they skip the facets that
  // cannot decide any failure's result).
  std::vector<double> largest_positive_contribution;
  std::vector<double> largest_negative_contribution;
  // Each facet's supports with one rotor failed, facet-major, rotor_count per facet: h_j(+-n)
  // less rotor k's contribution where it adds to that side, and +infinity where rotor k spans
  // facet j (the facet does not exist with k out). They do not change under a CG shift (the
  // contributions do not), so the single-failure sweep reads them instead of branching per rotor.
  std::vector<double> positive_support_without;
  std::vector<double> negative_support_without;
  // How many facets each rotor does not span (the facets left when it fails).
  std::array<std::size_t, kMaxRotors> unspanned_facet_count{};
  // n_j by component, n_j[r] = normal[r][j] (one array per component, so that a shear runs
  // over the facets in vector registers), unit at the columns built from.
  std::array<std::vector<double>, 4> normal;
  std::vector<Column> generator;  // b_k K_k of the columns built from
  // The rank test's margins (|cross product| / (|u| |v| |w|)): the smallest among the facets and
  // the largest among the subsets left out; shear_facets keeps every decision on its side.
  double smallest_facet_ratio = 0.0;
  double largest_rejected_ratio = 0.0;
  FacetFrame frame;  // the columns built from
};
// Builds the facets of Bf [0, K] from the columns b_k and the maximum thrusts K_k (equal sizes,
// at most kMaxRotors). Subsets of rank < 3 are skipped (Du: no hyperplane is defined).
void build_facets(std::span<const Column> columns, std::span<const double> max_thrust_n,
                  FacetTable& table);

// Rotors out of service, one bit per rotor (bit k: rotor k has efficiency 0).
using RotorMask = std::uint32_t;

// Eq 81 under a CG shift (dx, dy): every column gains dy b_k[0] in its roll row and dx b_k[0] in
// its pitch row, B' = S B with S = I + dy e1 e0^T + dx e2 e0^T (det S = 1). The zonotope's facets
// map with it: the same subsets, normals S^-T n = n - (dy n[1] + dx n[2]) e0, and unchanged
// contributions (S^-T n) . (S b) = n . b, so only each normal's length changes. Fills `frame` for
// the columns of `table` with the CG moved by (dx, dy) and returns true; returns false, leaving
// `frame` unspecified, when the shear could move a subset across the rank test's tolerance
// (ratios change by at most sigma_max(S)^4), so that build_facets on the shifted columns might
// choose other subsets: the caller then builds the table for them. The result equals
// build_facets on the shifted columns to rounding. No allocation once `frame` has the capacity.
[[nodiscard]] bool shear_facets(const FacetTable& table, double cg_shift_x_m, double cg_shift_y_m,
                                FacetFrame& frame);

// ACAI with every maximum thrust multiplied by thrust_scale and the rotors in `failed` removed,
// for the columns of `frame` (a frame of `table`). Facet j's distance (Du's
// sum_{k not in S} |n.b_k| K_k/2 - |n.(Fc - G)|, Fc = Bf K/2) is written as
// min(h_j(+n) - n.G, h_j(-n) + n.G); a failed rotor removes its generator, which keeps the other
// facets' normals and removes its contribution. Values within rounding of 0 are returned as 0. No
// allocation.
[[nodiscard]] double acai(const FacetTable& table, const FacetFrame& frame, double weight_n,
                          double thrust_scale = 1.0, RotorMask failed = 0);
// The same at the columns the table was built from.
[[nodiscard]] inline double acai(const FacetTable& table, double weight_n,
                                 double thrust_scale = 1.0, RotorMask failed = 0) {
  return acai(table, table.frame, weight_n, thrust_scale, failed);
}

// acai() for each single failure in turn: result[k] has rotor k out. result.size() must equal
// table.rotor_count. Reuses the nominal facets in one pass over them (no allocation); equal to
// acai(table, frame, weight_n, thrust_scale, 1 << k) for each k, bit for bit. A failure lowers a
// facet's distance by at most its largest contribution, and never raises it; so with U the
// largest over the rotors of the smallest nominal distance among the facets a rotor does not span
// (an upper bound on every result), a facet whose lowered distance exceeds U decides nothing and
// is skipped from the distances. When some result is negative (G outside the set, where Du's
// index is the smallest |distance|), a skipped facet is visited after all unless its distances,
// all at least its lowered one, stay farther from 0 than every negative failure's smallest
// |distance| found so far.
// Returns acai(table, frame, weight_n, thrust_scale), the index with every rotor working, which
// the bound computes on the way.
double single_failure_acai(const FacetTable& table, const FacetFrame& frame, double weight_n,
                           double thrust_scale, std::span<double> result);
// The same at the columns the table was built from.
inline double single_failure_acai(const FacetTable& table, double weight_n, double thrust_scale,
                                  std::span<double> result) {
  return single_failure_acai(table, table.frame, weight_n, thrust_scale, result);
}

// The smallest common thrust scale s >= 0 with acai(table, frame, weight_n, s, failed) >=
// threshold (threshold > 0). Every facet distance min(s h+ - g, s h- + g) is piecewise linear and
// non-decreasing in s, so each facet gives a closed-form lower bound on s; the answer is their
// maximum. +infinity when no scale suffices (a facet with h+ = 0 or h- = 0 in the way, or fewer
// than three independent generators left).
[[nodiscard]] double required_thrust_scale(const FacetTable& table, const FacetFrame& frame,
                                           double weight_n, double threshold, RotorMask failed = 0);
// The same at the columns the table was built from.
[[nodiscard]] inline double required_thrust_scale(const FacetTable& table, double weight_n,
                                                  double threshold, RotorMask failed = 0) {
  return required_thrust_scale(table, table.frame, weight_n, threshold, failed);
}

// The largest over the single failures k of required_thrust_scale(table, frame, weight_n,
// threshold, 1 << k): the smallest common scale that keeps every single failure controllable,
// bit for bit, in one pass over the facets (no allocation). That is the largest over the facets j
// and the rotors k that do not span j of j's required scale with k out, so a facet whose supports,
// lowered by their largest contributions, need no more than the largest found so far cannot raise
// it and is skipped (without a division). The pass visits `deciding_facet` first when it names a
// facet (the one that decided the last call, at a nearby CG or thrust, is a good guess; the result
// does not depend on it) and sets it to the facet that decided this result. It stops once the
// result reaches `ceiling` (a sizing capped there need not know by how much): the result is then
// >= ceiling, and not to be used otherwise. +infinity when no scale suffices.
[[nodiscard]] double worst_single_failure_required_thrust_scale(
    const FacetTable& table, const FacetFrame& frame, double weight_n, double threshold,
    std::size_t& deciding_facet, double ceiling = std::numeric_limits<double>::infinity());

}  // namespace tandem::hover
