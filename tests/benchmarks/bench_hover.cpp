// Hover controllability on the Wigeon layout (12 rotors, 220 facets): the nominal ACAI, the
// single-failure sweep, the closed-form thrust sizing at both CG extremes, the same from a table
// sheared to the CG, one evaluation of the whole component, and the cost against the rotor count.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/problem.hpp"
#include "disciplines/hover/acai.hpp"
#include "disciplines/hover/hover_component.hpp"
#include "disciplines/hover/hover_model.hpp"

using namespace tandem;
using namespace tandem::hover;

namespace {

constexpr double kWeightN = 2790.1 * 9.80665;  // paper Table 1 MTOM
constexpr double kCgFwdM = 2.541, kCgAftM = 2.609;

struct Layout {
  std::vector<Column> columns;
  std::vector<double> max_thrust_n;
};

Layout wigeon(double cg_x_m, double max_thrust_n) {
  std::vector<RotorPlacement> placed(12);
  place_wing_rotors(0.5, 1.0, 4.1, SpinDirection::inboard, std::span(placed).first(6));
  place_wing_rotors(6.1, 1.0, 4.1, SpinDirection::inboard, std::span(placed).subspan(6));
  Layout layout;
  for (const auto& p : placed) {
    const Rotor rotor{.x_m = p.x_m,
                      .y_m = p.y_m,
                      .max_thrust_n = max_thrust_n,
                      .spin = p.spin,
                      .torque_coefficient_m = 0.1};
    layout.columns.push_back(effectiveness_column(rotor, cg_x_m, 0.0));
    layout.max_thrust_n.push_back(max_thrust_n);
  }
  return layout;
}

// Facets built from the columns, then the index: what one nominal evaluation costs.
void BM_NominalAcai(benchmark::State& state) {
  const Layout layout = wigeon(2.604, 3745.0);
  FacetTable table;
  for (auto _ : state) {
    build_facets(layout.columns, layout.max_thrust_n, table);
    benchmark::DoNotOptimize(acai(table, kWeightN));
  }
}
BENCHMARK(BM_NominalAcai);

// Only the index from an existing table (the part a failure case repeats).
void BM_AcaiFromFacets(benchmark::State& state) {
  const Layout layout = wigeon(2.604, 3745.0);
  FacetTable table;
  build_facets(layout.columns, layout.max_thrust_n, table);
  for (auto _ : state) benchmark::DoNotOptimize(acai(table, kWeightN));
}
BENCHMARK(BM_AcaiFromFacets);

// Nominal plus all 12 single failures, reusing the nominal facets.
void BM_SingleFailureSweep(benchmark::State& state) {
  const Layout layout = wigeon(2.604, 3745.0);
  FacetTable table;
  std::vector<double> singles(12);
  for (auto _ : state) {
    build_facets(layout.columns, layout.max_thrust_n, table);
    benchmark::DoNotOptimize(acai(table, kWeightN));
    single_failure_acai(table, kWeightN, 1.0, singles);
    benchmark::DoNotOptimize(singles.data());
  }
}
BENCHMARK(BM_SingleFailureSweep);

// The sizing of the component: facets at both CG extremes at 1 N per rotor, the closed-form
// thrust for every single failure, then the nominal and failure ACAIs at that thrust.
void BM_ThrustSizing(benchmark::State& state) {
  const Layout fwd = wigeon(kCgFwdM, 1.0), aft = wigeon(kCgAftM, 1.0);
  FacetTable tables[2];
  std::vector<double> singles(12);
  for (auto _ : state) {
    build_facets(fwd.columns, fwd.max_thrust_n, tables[0]);
    build_facets(aft.columns, aft.max_thrust_n, tables[1]);
    double thrust_n = 0.0;
    for (const auto& table : tables) {
      for (std::size_t k = 0; k < 12; ++k) {
        thrust_n =
            std::max(thrust_n, required_thrust_scale(table, kWeightN, 1.0, RotorMask{1} << k));
      }
    }
    for (const auto& table : tables) {
      benchmark::DoNotOptimize(acai(table, kWeightN, thrust_n));
      single_failure_acai(table, kWeightN, thrust_n, singles);
      benchmark::DoNotOptimize(singles.data());
    }
  }
}
BENCHMARK(BM_ThrustSizing);

// What a Fig 26 case costs in the ACAI: a table built at a reference CG sheared to the case's CG
// (shear_facets), then the nominal index and every single failure in one pass.
void BM_ShearedSingleFailureSweep(benchmark::State& state) {
  const Layout layout = wigeon(3.0, 3745.0);
  FacetTable table;
  build_facets(layout.columns, layout.max_thrust_n, table);
  FacetFrame frame;
  std::vector<double> singles(12);
  for (auto _ : state) {
    if (!shear_facets(table, 2.604 - 3.0, 0.0, frame)) state.SkipWithError("shear refused");
    benchmark::DoNotOptimize(acai(table, frame, kWeightN));
    single_failure_acai(table, frame, kWeightN, 1.0, singles);
    benchmark::DoNotOptimize(singles.data());
  }
}
BENCHMARK(BM_ShearedSingleFailureSweep);

// n rotors of 3745 N on a circle of 3 m radius about the CG, spins alternating (any even n).
Layout ring(std::size_t n) {
  Layout layout;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    const Rotor rotor{.x_m = 3.0 * std::cos(angle),
                      .y_m = 3.0 * std::sin(angle),
                      .max_thrust_n = 3745.0,
                      .spin = k % 2 == 0 ? 1 : -1,
                      .torque_coefficient_m = 0.1};
    layout.columns.push_back(effectiveness_column(rotor, 0.0, 0.0));
    layout.max_thrust_n.push_back(rotor.max_thrust_n);
  }
  return layout;
}

// One ACAI from scratch against the rotor count: the facet search (n choose 3 subsets) and the
// index.
void BM_AcaiByRotorCount(benchmark::State& state) {
  const Layout layout = ring(static_cast<std::size_t>(state.range(0)));
  FacetTable table;
  for (auto _ : state) {
    build_facets(layout.columns, layout.max_thrust_n, table);
    benchmark::DoNotOptimize(acai(table, kWeightN));
  }
  state.counters["facets"] = static_cast<double>(table.facet_count);
}
BENCHMARK(BM_AcaiByRotorCount)->Arg(4)->Arg(6)->Arg(8)->Arg(12)->Arg(16)->Arg(24);

// The same ACAI from a table sheared to a CG 0.3 m aft, without the facet search.
void BM_ShearedAcaiByRotorCount(benchmark::State& state) {
  const Layout layout = ring(static_cast<std::size_t>(state.range(0)));
  FacetTable table;
  build_facets(layout.columns, layout.max_thrust_n, table);
  FacetFrame frame;
  for (auto _ : state) {
    if (!shear_facets(table, 0.3, 0.0, frame)) state.SkipWithError("shear refused");
    benchmark::DoNotOptimize(acai(table, frame, kWeightN));
  }
}
BENCHMARK(BM_ShearedAcaiByRotorCount)->Arg(4)->Arg(6)->Arg(8)->Arg(12)->Arg(16)->Arg(24);

// Nominal plus every single failure from a sheared table, against the rotor count.
void BM_ShearedSingleFailuresByRotorCount(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Layout layout = ring(n);
  FacetTable table;
  build_facets(layout.columns, layout.max_thrust_n, table);
  FacetFrame frame;
  std::vector<double> singles(n);
  for (auto _ : state) {
    if (!shear_facets(table, 0.3, 0.0, frame)) state.SkipWithError("shear refused");
    benchmark::DoNotOptimize(acai(table, frame, kWeightN));
    single_failure_acai(table, frame, kWeightN, 1.0, singles);
    benchmark::DoNotOptimize(singles.data());
  }
}
BENCHMARK(BM_ShearedSingleFailuresByRotorCount)->Arg(4)->Arg(6)->Arg(8)->Arg(12)->Arg(16)->Arg(24);

// One compute of the hover component inside a model (layout, sizing, failures, rank, masses).
void BM_ComponentCompute(benchmark::State& state) {
  nlohmann::json section = discipline().example;
  section["coupled"] = {{"mass.mtom_kg", 2790.1},       {"cg.hover_x_fwd_m", kCgFwdM},
                        {"cg.hover_x_aft_m", kCgAftM},  {"wing.front_x_ac_m", 0.5},
                        {"wing.rear_x_ac_m", 6.1},      {"wing.front_span_m", 8.209297},
                        {"wing.rear_span_m", 8.209297}, {"mass.ixx_kg_m2", 8223.42},
                        {"mass.iyy_kg_m2", 17849.35},   {"mass.izz_kg_m2", 32689.13}};
  const DisciplineEntry entry = discipline();
  const Problem problem = assemble_single(entry, ConfigDocument::from_json(section, "bench"));
  std::vector<double> values = problem.start;
  for (auto _ : state) {
    problem.model->run(values);
    benchmark::DoNotOptimize(values.data());
  }
}
BENCHMARK(BM_ComponentCompute);

}  // namespace
