// The single-failure sweeps skip the facets their bounds rule out (acai.hpp): over layouts, CGs,
// weights and thrusts where the weight is inside the set, on its edge and outside it, they must
// give what one full search per failure gives, bit for bit, and the nominal index acai() gives.
// A bound on the wrong side of a rounded value, or one that ignored a facet a failure needs,
// shows here as a difference.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "disciplines/hover/acai.hpp"
#include "disciplines/hover/hover_model.hpp"
#include "tests/support/hover_fixtures.hpp"

using namespace tandem::hover;
using tandem::testing::hover_fixtures::wigeon_columns;  // mirror-image rotors tie

namespace {

// n rotors at random on a 6 m x 9 m field, spins at random, k_mu 0.1, thrusts 1 N.
std::vector<Column> random_columns(std::mt19937& random, std::size_t n, double cg_x_m,
                                   double cg_y_m) {
  std::uniform_real_distribution<double> x(0.0, 6.0), y(-4.5, 4.5);
  std::bernoulli_distribution ccw(0.5);
  std::vector<Column> columns;
  for (std::size_t k = 0; k < n; ++k) {
    columns.push_back(effectiveness_column({.x_m = x(random),
                                            .y_m = y(random),
                                            .max_thrust_n = 1.0,
                                            .spin = ccw(random) ? 1 : -1,
                                            .torque_coefficient_m = 0.1},
                                           cg_x_m, cg_y_m));
  }
  return columns;
}

// Both sweeps against one full search per failure, at thrust scales from none (where the
// failure sweep's +infinity supports of a spanned facet give NaN distances, which it must ignore)
// and far too little (every failure outside the set) to plenty, and the sizing at several
// thresholds.
void check_against_full_search(const std::vector<Column>& columns, double weight_n) {
  const std::vector<double> unit(columns.size(), 1.0);
  FacetTable table;
  build_facets(columns, unit, table);
  const std::size_t n = columns.size();
  std::vector<double> singles(n), scales(n);
  for (const double per_rotor : {0.0, 0.02, 0.1, 0.15, 0.2, 0.3, 0.5, 1.0}) {
    const double thrust_n = per_rotor * weight_n;
    INFO("thrust per rotor " << thrust_n << " N");
    CHECK(single_failure_acai(table, weight_n, thrust_n, singles) ==
          acai(table, weight_n, thrust_n));
    for (std::size_t k = 0; k < n; ++k) {
      CHECK(singles[k] == acai(table, weight_n, thrust_n, RotorMask{1} << k));
    }
  }
  for (const double threshold : {1e-3 * weight_n, 0.01 * weight_n, 0.1 * weight_n}) {
    INFO("threshold " << threshold << " N");
    double full = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      full = std::max(full, required_thrust_scale(table, weight_n, threshold, RotorMask{1} << k));
    }
    // Whatever facet the sizing visits first (none, each facet, one past the table), it gives the
    // same bits, and the facet it reports decides that result when visited first.
    std::size_t deciding = static_cast<std::size_t>(-1);
    const double worst = worst_single_failure_required_thrust_scale(table, table.frame, weight_n,
                                                                    threshold, deciding);
    CHECK(worst == full);
    for (std::size_t first = 0; first <= table.facet_count; ++first) {
      std::size_t guess = first;
      CHECK(worst_single_failure_required_thrust_scale(table, table.frame, weight_n, threshold,
                                                       guess) == full);
    }
    // Stopped at a ceiling below the answer, it reports at least the ceiling.
    if (std::isfinite(full) && full > 0.0) {
      std::size_t guess = static_cast<std::size_t>(-1);
      CHECK(worst_single_failure_required_thrust_scale(table, table.frame, weight_n, threshold,
                                                       guess, 0.5 * full) >= 0.5 * full);
    }
  }
}

}  // namespace

TEST_CASE("The bounded single-failure sweeps equal a full search per failure, bit for bit",
          "[hover][acai][bounds]") {
  SECTION("the Wigeon's rotors, CG inside, at and beyond the rotor lines") {
    for (const double cg_x_m : {0.5, 1.8, 2.47, 2.541, 2.609, 3.3, 6.1, 6.4}) {
      INFO("CG " << cg_x_m);
      check_against_full_search(wigeon_columns(cg_x_m), 2325.0 * 9.80665);
    }
  }
  SECTION("random layouts of 4 to 16 rotors, CG off the centre line") {
    std::mt19937 random(19);
    for (const std::size_t n : {4U, 5U, 6U, 8U, 12U, 16U}) {
      for (int trial = 0; trial < 6; ++trial) {
        INFO(n << " rotors, trial " << trial);
        check_against_full_search(random_columns(random, n, 3.0, 0.2), 1000.0 * 9.80665);
      }
    }
  }
}
