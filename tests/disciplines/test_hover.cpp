// Hover controllability (paper section IV; Du et al. 2015): ACAI, rotor failures, the closed-form
// thrust-to-weight sizing, the hover model's controllability rank and the rotor layout. The
// component is in test_hover_component.cpp, the CLI in test_hover_cli.cpp.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "disciplines/hover/acai.hpp"
#include "disciplines/hover/hover_model.hpp"
#include "tests/support/hover_fixtures.hpp"

using namespace tandem;
using namespace tandem::hover;
using namespace tandem::testing::hover_fixtures;

namespace {

struct RotorSet {
  std::vector<Column> columns;
  std::vector<double> max_thrust_n;
};

RotorSet columns_of(const std::vector<Rotor>& rotors, double cg_x_m, double cg_y_m = 0.0) {
  RotorSet set;
  for (const Rotor& r : rotors) {
    set.columns.push_back(effectiveness_column(r, cg_x_m, cg_y_m));
    set.max_thrust_n.push_back(r.max_thrust_n);
  }
  return set;
}

FacetTable facets_of(const std::vector<Rotor>& rotors, double cg_x_m, double cg_y_m = 0.0) {
  const RotorSet set = columns_of(rotors, cg_x_m, cg_y_m);
  FacetTable table;
  build_facets(set.columns, set.max_thrust_n, table);
  return table;
}

double wigeon_acai(double cg_x_m, double mass_kg = kWigeonMassKg,
                   double max_thrust_n = kWigeonThrustN, double k_mu = 0.1,
                   double outer_y_m = 4.1) {
  return acai(facets_of(wigeon_rotors(max_thrust_n, k_mu, outer_y_m), cg_x_m), mass_kg * kG);
}

// Independent of the facet enumeration: for any unit direction u the slab {x: -h(-u) <= u.x <=
// h(u)}, h(u) = sum_k max(0, u.b_k) K_k, contains the set, so min(h(u) - u.G, h(-u) + u.G)
// bounds the distance from G to the boundary from above. Random directions, then a (1+1)
// evolution strategy from the best one, drive the bound down towards the ACAI.
double support_bound(const RotorSet& set, const Column& u, double weight_n) {
  double norm2 = 0.0;
  for (double x : u) norm2 += x * x;
  const double inv = 1.0 / std::sqrt(norm2);
  double up = 0.0, down = 0.0;
  for (std::size_t k = 0; k < set.columns.size(); ++k) {
    const Column& b = set.columns[k];
    const double dot = (u[0] * b[0] + u[1] * b[1] + u[2] * b[2] + u[3] * b[3]) * inv;
    (dot > 0.0 ? up : down) += std::abs(dot) * set.max_thrust_n[k];
  }
  const double g = u[0] * inv * weight_n;
  return std::min(up - g, down + g);
}

// The optimum lies where u is orthogonal to three generators (a kink of the bound): from a
// searched direction, snap to the null vector (Eigen, not our cross product) of the three
// generators most nearly orthogonal to it.
Column snapped(const RotorSet& set, const Column& u) {
  std::vector<std::pair<double, std::size_t>> angle;
  double un = 0.0;
  for (double x : u) un += x * x;
  for (std::size_t k = 0; k < set.columns.size(); ++k) {
    const Column& b = set.columns[k];
    double dot = 0.0, bn = 0.0;
    for (int r = 0; r < 4; ++r) dot += u[r] * b[r], bn += b[r] * b[r];
    angle.emplace_back(bn > 0.0 ? std::abs(dot) / std::sqrt(bn * un) : 1.0, k);
  }
  std::sort(angle.begin(), angle.end());
  Eigen::Matrix<double, 3, 4> m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) m(r, c) = set.columns[angle[r].second][c];
  }
  const Eigen::Vector4d n = Eigen::FullPivLU<Eigen::Matrix<double, 3, 4>>(m).kernel().col(0);
  const double sign = n.dot(Eigen::Vector4d(u[0], u[1], u[2], u[3])) < 0.0 ? -1.0 : 1.0;
  return {sign * n[0], sign * n[1], sign * n[2], sign * n[3]};
}

struct SearchedBound {
  double random_search;  // best of the random search alone
  double snapped;        // after snapping each refined start to its kink
};

SearchedBound searched_distance_bound(const RotorSet& set, double weight_n) {
  std::mt19937 random(12345);
  std::normal_distribution<double> normal(0.0, 1.0);
  // The bound has several local minima on the sphere: refine the best few random directions.
  std::vector<std::pair<double, Column>> starts;
  for (int i = 0; i < 20000; ++i) {
    const Column u{normal(random), normal(random), normal(random), normal(random)};
    starts.emplace_back(support_bound(set, u, weight_n), u);
  }
  std::partial_sort(starts.begin(), starts.begin() + 20, starts.end(),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
  SearchedBound result{std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity()};
  for (int s = 0; s < 20; ++s) {
    auto [best_value, best] = starts[s];
    double step = 0.05;
    for (int i = 0; i < 3000 && step > 1e-10; ++i) {
      Column trial = best;
      for (double& x : trial) x += step * normal(random);
      const double value = support_bound(set, trial, weight_n);
      if (value < best_value) {
        best = trial, best_value = value, step *= 1.5;
      } else {
        step *= 0.9;  // about the 1/5 success rule
      }
    }
    result.random_search = std::min(result.random_search, best_value);
    result.snapped =
        std::min({result.snapped, best_value, support_bound(set, snapped(set, best), weight_n)});
  }
  return result;
}

// The worst single-failure ACAI of the Wigeon layout at both CG extremes, by direct evaluation.
double worst_single_failure(double max_thrust_n, double cg_fwd_m, double cg_aft_m) {
  double worst = std::numeric_limits<double>::infinity();
  for (const double cg : {cg_fwd_m, cg_aft_m}) {
    const FacetTable table = facets_of(wigeon_rotors(max_thrust_n), cg);
    std::vector<double> singles(12);
    single_failure_acai(table, kWigeonMassKg * kG, 1.0, singles);
    for (double v : singles) worst = std::min(worst, v);
  }
  return worst;
}

}  // namespace

TEST_CASE("Control effectiveness columns follow the paper's axes", "[hover][acai]") {
  // Hand-computed: rotor at x = 0.5 m, y = -4.1 m, CG at x = 2.604 m: thrust 1, roll
  // -(y - y_cg) = 4.1, pitch x_cg - x = 2.104, yaw spin k_mu = 0.1; efficiency scales all.
  const Rotor rotor{
      .x_m = 0.5, .y_m = -4.1, .spin = 1, .torque_coefficient_m = 0.1, .efficiency = 0.5};
  const Column c = effectiveness_column(rotor, 2.604, 0.0);
  CHECK(c[0] == Approx(0.5));
  CHECK(c[1] == Approx(0.5 * 4.1));
  CHECK(c[2] == Approx(0.5 * 2.104));
  CHECK(c[3] == Approx(0.05));
}

TEST_CASE("ACAI of a plus quadcopter matches the parallelotope formula", "[hover][acai]") {
  // Hand-derived: four independent generators make a parallelotope. The hover point is
  // f = m g / 4 on every rotor; the face normal opposite rotor i is n ~ [k, 0, -2k/d, 1], with
  // |n.b_i| = 4k / sqrt(1 + k^2 + 4k^2/d^2), so ACAI = min(m g/4, K - m g/4) |n.b_i|.
  const double d = 0.25, k = 0.1, thrust = 4.0, weight = 9.8;
  const std::vector<Rotor> plus = {
      {.x_m = d, .y_m = 0.0, .max_thrust_n = thrust, .spin = 1, .torque_coefficient_m = k},
      {.x_m = 0.0, .y_m = d, .max_thrust_n = thrust, .spin = -1, .torque_coefficient_m = k},
      {.x_m = -d, .y_m = 0.0, .max_thrust_n = thrust, .spin = 1, .torque_coefficient_m = k},
      {.x_m = 0.0, .y_m = -d, .max_thrust_n = thrust, .spin = -1, .torque_coefficient_m = k}};
  const double root = std::sqrt(1.0 + k * k + 4.0 * k * k / (d * d));
  const double expected = std::min(weight / 4.0, thrust - weight / 4.0) * 4.0 * k / root;
  const FacetTable table = facets_of(plus, 0.0);
  CHECK(table.facet_count == 4);
  // Tolerance: floating-point rounding only.
  CHECK(acai(table, weight) == Approx(expected).epsilon(1e-12));
  SECTION("with a rotor out the set is 3-D: Du's rule gives minus |n.G| of the remaining face") {
    CHECK(acai(table, weight, 1.0, 0b0001) == Approx(-weight * k / root).epsilon(1e-12));
  }
  SECTION("closed-form sizing: ACAI >= tau needs K >= m g / 4 + tau / |n.b|") {
    const FacetTable unit =
        facets_of({{.x_m = d, .max_thrust_n = 1.0, .spin = 1, .torque_coefficient_m = k},
                   {.y_m = d, .max_thrust_n = 1.0, .spin = -1, .torque_coefficient_m = k},
                   {.x_m = -d, .max_thrust_n = 1.0, .spin = 1, .torque_coefficient_m = k},
                   {.y_m = -d, .max_thrust_n = 1.0, .spin = -1, .torque_coefficient_m = k}},
                  0.0);
    const double tau = 0.3;
    CHECK(required_thrust_scale(unit, weight, tau) ==
          Approx(weight / 4.0 + tau * root / (4.0 * k)).epsilon(1e-12));
    // The lower faces cap the index at (m g / 4) |n.b| whatever the thrust: beyond it, no scale.
    CHECK(std::isinf(required_thrust_scale(unit, weight, 1.01 * weight * k / root)));
  }
}

TEST_CASE("Du et al.'s hexacopter: 1.4861, and 0 with any rotor out", "[hover][acai][published]") {
  // Published: Du et al. 2015 (wigeon.md section 2), printed to 4 decimals: tolerance 5e-5.
  const FacetTable table = facets_of(du_hexacopter(), 0.0);
  const double weight = kDuMassKg * kDuGravity;
  CHECK(acai(table, weight) == Approx(1.4861).margin(5e-5));
  std::vector<double> singles(6);
  single_failure_acai(table, weight, 1.0, singles);
  for (std::size_t k = 0; k < 6; ++k) {
    INFO("rotor " << k);
    CHECK(singles[k] == 0.0);  // exactly: within rounding of 0 is reported as 0
    // Rebuilding with efficiency 0 gives the same as reusing the nominal facets.
    auto rotors = du_hexacopter();
    rotors[k].efficiency = 0.0;
    CHECK(acai(facets_of(rotors, 0.0), weight) == 0.0);
  }
  // Not controllable after a failure at any thrust: no finite thrust scale gives ACAI > 0.
  CHECK(std::isinf(required_thrust_scale(table, weight, 1e-3, 0b000001)));
}

TEST_CASE("The Wigeon layout gives about 714 at x_cg = 2.604 m", "[hover][acai][published]") {
  // wigeon.md section 2: "about 714 at x_cg = 2.604 m (g = 9.80665)"; the paper's 350.0 does not
  // reproduce and is not a target. 714.00875 is from an independent Python implementation of
  // Du's facet formula (not published); tolerance: rounding.
  CHECK(wigeon_acai(2.604) == Approx(714.0087486670302).epsilon(1e-10));
  CHECK(wigeon_acai(2.604) == Approx(714.0).margin(0.5));
  // The same implementation at the calibrated CG envelope 2.541 / 2.609 m (wigeon.md section 1).
  CHECK(wigeon_acai(2.541) == Approx(699.6643749689274).epsilon(1e-10));
  CHECK(wigeon_acai(2.609) == Approx(715.1471865069161).epsilon(1e-10));
}

TEST_CASE("The facet ACAI agrees with an independent support-function search",
          "[hover][acai][independent]") {
  const double weight = kWigeonMassKg * kG;
  const auto check = [&](const std::vector<Rotor>& rotors, double cg_x_m) {
    const RotorSet set = columns_of(rotors, cg_x_m);
    FacetTable table;
    build_facets(set.columns, set.max_thrust_n, table);
    const double index = acai(table, weight);
    REQUIRE(index > 0.0);
    const SearchedBound bound = searched_distance_bound(set, weight);
    // Upper bounds, never below; the random search alone gets within 2 %, the snapped kink
    // within rounding.
    CHECK(bound.random_search >= index * (1.0 - 1e-12));
    CHECK(bound.snapped >= index * (1.0 - 1e-12));
    CHECK(bound.random_search == Approx(index).epsilon(0.02));
    CHECK(bound.snapped == Approx(index).epsilon(1e-9));
  };
  SECTION("nominal, forward CG") { check(wigeon_rotors(), 2.541); }
  SECTION("front inner port rotor out, forward CG (the worst failure)") {
    auto rotors = wigeon_rotors();
    rotors.erase(rotors.begin() + 2);
    check(rotors, 2.541);
  }
  SECTION("Du hexacopter") {
    const SearchedBound bound =
        searched_distance_bound(columns_of(du_hexacopter(), 0.0), kDuMassKg * kDuGravity);
    CHECK(bound.random_search >= 1.4860525549 * (1.0 - 1e-9));
    CHECK(bound.random_search == Approx(1.4860525549).epsilon(0.02));
    CHECK(bound.snapped == Approx(1.4860525549).epsilon(1e-9));
  }
}

TEST_CASE("The single-failure sweep equals rebuilding without the rotor", "[hover][acai]") {
  const double weight = kWigeonMassKg * kG;
  const FacetTable table = facets_of(wigeon_rotors(), 2.541);
  std::vector<double> singles(12);
  single_failure_acai(table, weight, 1.0, singles);
  for (std::size_t k = 0; k < 12; ++k) {
    auto rotors = wigeon_rotors();
    rotors[k].efficiency = 0.0;
    INFO("rotor " << k);
    CHECK(singles[k] == Approx(acai(facets_of(rotors, 2.541), weight)).epsilon(1e-12));
  }
  // Mirror symmetry of the layout: port and starboard failures match; the front inner rotors
  // are the worst (the forward CG loads the front wing).
  CHECK(singles[2] == Approx(singles[3]).epsilon(1e-12));
  CHECK(singles[0] == Approx(singles[5]).epsilon(1e-12));
  CHECK(singles[2] == Approx(238.26).margin(0.01));  // independent Python implementation
  for (double v : singles) CHECK(v >= singles[2] * (1.0 - 1e-12));
}

TEST_CASE("ACAI trends of paper IV (Figs 26, 27 and the text)", "[hover][acai]") {
  SECTION("more thrust raises it, more mass lowers it") {
    CHECK(wigeon_acai(2.604, kWigeonMassKg, 4000.0) > wigeon_acai(2.604));
    CHECK(wigeon_acai(2.604, 3000.0) < wigeon_acai(2.604));
  }
  SECTION("x_cg: best between the wings, symmetric about their mid point 3.3 m (Fig 26)") {
    CHECK(wigeon_acai(2.541) < wigeon_acai(2.609));
    CHECK(wigeon_acai(2.609) < wigeon_acai(3.3));
    CHECK(wigeon_acai(3.3) >= wigeon_acai(3.0) * (1.0 - 1e-12));  // a plateau in the middle
    CHECK(wigeon_acai(2.9) == Approx(wigeon_acai(3.7)).epsilon(1e-12));
    CHECK(wigeon_acai(0.0) < 0.0);  // CG ahead of every rotor: cannot trim in pitch
  }
  SECTION("spreading the rotors out laterally raises it") {
    CHECK(wigeon_acai(2.604, kWigeonMassKg, kWigeonThrustN, 0.1, 3.5) < wigeon_acai(2.604));
  }
  SECTION("k_mu: any positive value is controllable, 0 is not (Fig 27)") {
    for (const double k_mu : {0.01, 0.05, 0.2}) {
      CHECK(wigeon_acai(2.604, kWigeonMassKg, kWigeonThrustN, k_mu) > 0.0);
    }
    CHECK(wigeon_acai(2.604, kWigeonMassKg, kWigeonThrustN, 0.0) == 0.0);
  }
  SECTION("too heavy for the rotors: G outside the set, negative") {
    CHECK(wigeon_acai(2.604, 12.0 * kWigeonThrustN / kG * 1.01) < 0.0);
  }
}

TEST_CASE("Closed-form thrust sizing agrees with bisection", "[hover][sizing]") {
  const double weight = kWigeonMassKg * kG;
  const double tau = 100.0;
  double closed_form = 0.0;
  for (const double cg : {2.541, 2.609}) {
    const FacetTable unit = facets_of(wigeon_rotors(1.0), cg);
    for (std::size_t k = 0; k < 12; ++k) {
      closed_form =
          std::max(closed_form, required_thrust_scale(unit, weight, tau, RotorMask{1} << k));
    }
  }
  // At the closed-form thrust the worst failure sits on the threshold; just below it does not.
  CHECK(worst_single_failure(closed_form, 2.541, 2.609) == Approx(tau).epsilon(1e-9));
  CHECK(worst_single_failure(closed_form * (1.0 - 1e-6), 2.541, 2.609) < tau);
  double low = 1000.0, high = 10000.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (worst_single_failure(mid, 2.541, 2.609) >= tau ? high : low) = mid;
  }
  CHECK(closed_form == Approx(high).epsilon(1e-12));
  // Independent Python bisection of the same requirement: 3491.04936 N per rotor.
  CHECK(closed_form == Approx(3491.049361867507).epsilon(1e-9));
}

TEST_CASE("Hover model controllability rank (Eq 79-82)", "[hover][rank]") {
  // wigeon.md section 1 inertias: rank 8, as the paper finds for every case.
  CHECK(controllability_rank(hover_state_space(2722.32, 8223.42, 17849.35, 32689.13)) == 8);
  CHECK(controllability_rank(hover_state_space(kDuMassKg, 0.0411, 0.0478, 0.0599)) == 8);
  // A missing input channel (no yaw authority in B) loses psi and r.
  HoverStateSpace no_yaw = hover_state_space(1.0, 1.0, 1.0, 1.0);
  no_yaw.b(7, 3) = 0.0;
  CHECK(controllability_rank(no_yaw) == 6);
}

TEST_CASE("The closed-form hover rank is the rank of C(A, B) (Eq 82)", "[hover][rank]") {
  // Wigeon and Du's hexacopter, then inertias that put one channel's entry 1/I just above, at and
  // below Eigen's threshold (8 epsilon of the largest entry), and random magnitudes.
  const double eps8 = 8.0 * std::numeric_limits<double>::epsilon();
  std::vector<std::array<double, 4>> cases = {{2722.32, 8223.42, 17849.35, 32689.13},
                                              {kDuMassKg, 0.0411, 0.0478, 0.0599}};
  for (const double factor : {0.5, 0.999, 1.0, 1.001, 2.0}) {
    cases.push_back({1.0, 1.0, 1.0, factor / eps8});
    cases.push_back({factor / eps8, 1.0, factor / eps8, 1.0});
  }
  std::mt19937 random(82);
  std::uniform_real_distribution<double> exponent(-20.0, 20.0);
  for (int i = 0; i < 200; ++i) {
    cases.push_back({std::pow(10.0, exponent(random)), std::pow(10.0, exponent(random)),
                     std::pow(10.0, exponent(random)), std::pow(10.0, exponent(random))});
  }
  for (const auto& [m, ixx, iyy, izz] : cases) {
    INFO(m << " " << ixx << " " << iyy << " " << izz);
    CHECK(hover_controllability_rank(m, ixx, iyy, izz) ==
          controllability_rank(hover_state_space(m, ixx, iyy, izz)));
  }
}

TEST_CASE("Generated tandem layout, rotor mass law, thrust-to-weight", "[hover][layout]") {
  std::vector<RotorPlacement> placed(6);
  const double outer = outer_rotor_y_m(8.209297, 0.0046485);  // wigeon.md section 1 span
  CHECK(outer == Approx(4.1).epsilon(1e-12));
  place_wing_rotors(0.5, 1.0, outer, SpinDirection::inboard, placed);
  const double expected_y[6] = {-4.1, -2.55, -1.0, 1.0, 2.55, 4.1};  // paper IV / reference 1
  for (int k = 0; k < 6; ++k) {
    CHECK(placed[k].x_m == 0.5);
    CHECK(placed[k].y_m == Approx(expected_y[k]).epsilon(1e-12));
    CHECK(placed[k].spin == (k < 3 ? 1 : -1));  // inboard: port +1, starboard -1
  }
  place_wing_rotors(0.5, 1.0, outer, SpinDirection::outboard, placed);
  CHECK(placed[0].spin == -1);
  std::vector<RotorPlacement> single(2);
  place_wing_rotors(6.1, 1.0, 3.0, SpinDirection::inboard, single);
  CHECK(single[0].y_m == Approx(-2.0));
  CHECK(single[1].y_m == Approx(2.0));
  // wigeon.md section 1: 41.883 kg per group at 3745 N; the law passes through it.
  CHECK(rotor_group_mass_kg(3745.0, 41.883, 3745.0, 1.0) == Approx(41.883));
  CHECK(rotor_group_mass_kg(2.0 * 3745.0, 41.883, 3745.0, 1.5) ==
        Approx(41.883 * std::pow(2.0, 1.5)));
  // Paper Table 1: 12 x 3745 N over 2790.1 kg: T/W = 1.64245.
  CHECK(thrust_to_weight(3745.0, 12, kWigeonMassKg * kG) == Approx(1.642452).epsilon(1e-6));
}

TEST_CASE("A tilting rotor station: cruise ahead of the pivot, hover above it", "[hover]") {
  // Hand check: pivot (2, 1), hub 0.5 m ahead and 0.1 m above the chord line in cruise.
  const TiltedRotorStation up =
      tilted_rotor_station(2.0, 1.0, 0.5, 0.1, WingTilt(std::numbers::pi / 2.0));
  CHECK(up.cruise_x_m == 1.5);
  CHECK(up.cruise_z_m == 1.1);
  CHECK(up.hover_x_m == Approx(2.1).epsilon(1e-15));  // the hub's up offset now points aft
  CHECK(up.hover_z_m == Approx(1.5).epsilon(1e-15));
  // No tilt: the same place in both; 30 deg: rotated by 30 deg about the pivot.
  const TiltedRotorStation fixed = tilted_rotor_station(2.0, 1.0, 0.5, 0.1, WingTilt(0.0));
  CHECK(fixed.hover_x_m == fixed.cruise_x_m);
  CHECK(fixed.hover_z_m == fixed.cruise_z_m);
  const double t = std::numbers::pi / 6.0;
  const TiltedRotorStation part = tilted_rotor_station(2.0, 1.0, 0.5, 0.1, WingTilt(t));
  CHECK(part.hover_x_m == Approx(2.0 - 0.5 * std::cos(t) + 0.1 * std::sin(t)).epsilon(1e-15));
  CHECK(std::hypot(part.hover_x_m - 2.0, part.hover_z_m - 1.0) ==
        Approx(std::hypot(0.5, 0.1)).epsilon(1e-15));
}
