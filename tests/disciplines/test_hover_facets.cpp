// The facet table under a CG shift (shear_facets) and the one-pass single-failure sweeps: they
// must give what a full facet search at the shifted CG gives, to rounding, and the hover component
// that reuses its tables across evaluations must not depend on what it evaluated before.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/problem.hpp"
#include "disciplines/hover/acai.hpp"
#include "disciplines/hover/hover_component.hpp"
#include "disciplines/hover/hover_model.hpp"
#include "tests/support/hover_fixtures.hpp"

using namespace tandem;
using namespace tandem::hover;
using tandem::testing::hover_fixtures::wigeon_columns;

namespace {

constexpr double kWeightN = 2790.1 * 9.80665;  // paper Table 1 MTOM, g of wigeon.md section 2

FacetTable built_at(double cg_x_m, double cg_y_m = 0.0) {
  const std::vector<Column> columns = wigeon_columns(cg_x_m, cg_y_m);
  const std::vector<double> unit(columns.size(), 1.0);
  FacetTable table;
  build_facets(columns, unit, table);
  return table;
}

// Tolerance of a sheared table against a rebuilt one: both are rounding away from the exact value;
// the contributions are the same numbers, the normals differ by a few roundings of the shear.
constexpr double kRoundingRelative = 1e-12;

}  // namespace

TEST_CASE("A sheared facet table gives the full search's ACAI, failures and sizing at the new CG",
          "[hover][acai][shear]") {
  const double reference_x_m = 3.0;
  const FacetTable reference = built_at(reference_x_m);
  FacetFrame frame;
  for (const double cg_x_m : {2.5, 2.541, 2.609, 3.0, 3.4999}) {
    for (const double cg_y_m : {0.0, 0.05}) {
      INFO("CG " << cg_x_m << ", " << cg_y_m);
      REQUIRE(shear_facets(reference, cg_x_m - reference_x_m, cg_y_m, frame));
      const FacetTable rebuilt = built_at(cg_x_m, cg_y_m);
      CHECK(rebuilt.facet_count == reference.facet_count);
      const double thrust_n = 3745.0;
      CHECK(acai(reference, frame, kWeightN, thrust_n) ==
            Approx(acai(rebuilt, kWeightN, thrust_n)).epsilon(kRoundingRelative));
      std::vector<double> sheared(12), full(12);
      single_failure_acai(reference, frame, kWeightN, thrust_n, sheared);
      single_failure_acai(rebuilt, kWeightN, thrust_n, full);
      for (std::size_t k = 0; k < 12; ++k) {
        CHECK(sheared[k] == Approx(full[k]).epsilon(kRoundingRelative));
      }
      std::size_t deciding = static_cast<std::size_t>(-1);
      double full_worst = 0.0;
      for (std::size_t k = 0; k < 12; ++k) {
        full_worst =
            std::max(full_worst, required_thrust_scale(rebuilt, kWeightN, 1.0, RotorMask{1} << k));
      }
      CHECK(worst_single_failure_required_thrust_scale(reference, frame, kWeightN, 1.0, deciding) ==
            Approx(full_worst).epsilon(kRoundingRelative));
      const RotorMask pair = 0b000100000100;
      CHECK(acai(reference, frame, kWeightN, thrust_n, pair) ==
            Approx(acai(rebuilt, kWeightN, thrust_n, pair)).epsilon(kRoundingRelative));
    }
  }
}

TEST_CASE("A shear that could move a subset across the rank test is refused",
          "[hover][acai][shear]") {
  // The Wigeon has rank-2 subsets (three rotors of one half wing share x and spin), so a large
  // enough shear could in principle lift one above the tolerance: 100 m is refused, 1 m is not.
  const FacetTable reference = built_at(3.0);
  REQUIRE(reference.largest_rejected_ratio >= 0.0);
  FacetFrame frame;
  CHECK(shear_facets(reference, 1.0, 0.0, frame));
  CHECK_FALSE(shear_facets(reference, 100.0, 0.0, frame));
  CHECK_FALSE(shear_facets(reference, 0.0, -100.0, frame));
}

TEST_CASE("The one-pass single-failure sweeps equal one acai() per failure, bit for bit",
          "[hover][acai]") {
  const FacetTable table = built_at(2.541);
  std::vector<double> singles(12);
  single_failure_acai(table, kWeightN, 3745.0, singles);
  double worst_scale = 0.0;
  for (std::size_t k = 0; k < 12; ++k) {
    INFO("rotor " << k);
    CHECK(singles[k] == acai(table, kWeightN, 3745.0, RotorMask{1} << k));
    worst_scale =
        std::max(worst_scale, required_thrust_scale(table, kWeightN, 1.0, RotorMask{1} << k));
  }
  std::size_t deciding = static_cast<std::size_t>(-1);
  CHECK(worst_single_failure_required_thrust_scale(table, table.frame, kWeightN, 1.0, deciding) ==
        worst_scale);
}

TEST_CASE("The hover component's results do not depend on what it evaluated before",
          "[hover][component][shear]") {
  nlohmann::json section = discipline().example;
  section["coupled"] = {{"mass.mtom_kg", 2790.1},       {"cg.hover_x_fwd_m", 2.541},
                        {"cg.hover_x_aft_m", 2.609},    {"wing.front_x_ac_m", 0.5},
                        {"wing.rear_x_ac_m", 6.1},      {"wing.front_span_m", 8.209297},
                        {"wing.rear_span_m", 8.209297}, {"mass.ixx_kg_m2", 8223.42},
                        {"mass.iyy_kg_m2", 17849.35},   {"mass.izz_kg_m2", 32689.13}};
  const DisciplineEntry entry = discipline();
  const Problem problem = assemble_single(entry, ConfigDocument::from_json(section, "test"));
  const Model& model = *problem.model;
  const std::size_t fwd = model.variable("cg.hover_x_fwd_m").start;
  const std::size_t aft = model.variable("cg.hover_x_aft_m").start;
  const auto run_at = [&](double fwd_m, double aft_m) {
    std::vector<double> values = problem.start;
    values[fwd] = fwd_m;
    values[aft] = aft_m;
    model.run(values);
    return values;
  };
  // Every CG of the rotor span, the rotor lines included (there the shear from a reference may be
  // refused and the facets searched at the CG itself): the same numbers in either order.
  const std::vector<std::pair<double, double>> cases = {{2.541, 2.609}, {0.5, 0.5}, {6.1, 6.1},
                                                        {1.49, 1.51},   {3.3, 3.3}, {2.541, 2.609}};
  std::vector<std::vector<double>> forward;
  for (const auto& [f, a] : cases) forward.push_back(run_at(f, a));
  for (std::size_t i = cases.size(); i-- > 0;) {
    INFO("case " << i);
    CHECK(run_at(cases[i].first, cases[i].second) == forward[i]);
  }
  // At the calibrated envelope (wigeon.md section 1) the component's worst single failure
  // equals the full search at the CG where it occurs.
  const std::vector<double>& values = forward.front();
  const double worst = values[model.variable("hover.worst_single_failure_acai").start];
  const double worst_cg = values[model.variable("hover.worst_failure_cg_x_m").start];
  const double thrust_n = values[model.variable("hover.max_thrust_per_rotor_n").start];
  const auto rotor =
      static_cast<std::size_t>(values[model.variable("hover.worst_failure_rotor").start]);
  const FacetTable full = built_at(worst_cg);
  // The sizing puts it on the threshold (1 N): the rounding is that of the weight, not of 1 N.
  CHECK(worst == Approx(acai(full, kWeightN, thrust_n, RotorMask{1} << rotor))
                     .margin(kRoundingRelative * kWeightN));
}
