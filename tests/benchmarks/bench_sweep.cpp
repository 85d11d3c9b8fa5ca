// Sweep throughput (issue 10): converged Wigeon designs per second on 1 and 2 threads, and
// one-discipline evaluations per second (the Fig 6 wing_placement map and the Fig 26 hover
// study). The study is read and the model assembled once, outside the timed loop, as
// `tandem sweep` does; the sink keeps the results in memory (no database).
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>
#include <vector>

#include "disciplines/all.hpp"
#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/study.hpp"

using namespace tandem;
using namespace tandem::sweep;

namespace {

const Registry& registry() {
  static const Registry r = make_registry();
  return r;
}

// Converged Wigeon designs (configs/wigeon.json) over the two wing design variables; `without`
// names the disciplines left out (the controller tuning costs about 0.1 s per design).
Study converge_study(int samples, const std::vector<std::string>& without) {
  const std::string root = TANDEM_SOURCE_DIR;
  nlohmann::json study = {
      {"base_config", root + "/configs/wigeon.json"},
      {"run", "converge"},
      {"design", {{"type", "sobol"}, {"samples", samples}, {"seed", 5}}},
      {"inputs",
       {{{"name", "wing.area_ratio"}, {"lower", 0.85}, {"upper", 1.15}},
        {{"name", "wing.front_aspect_ratio"}, {"lower", 6.0}, {"upper", 7.6}}}}};
  if (!without.empty()) study["without"] = without;
  return make_study(registry(), study, root + "/configs/studies/bench.json");
}

void run(benchmark::State& state, const Study& study) {
  std::size_t cases = 0;
  RunOptions options;
  options.threads = static_cast<std::size_t>(state.range(0));
  options.sink = [&](std::span<const CaseResult> batch) { cases += batch.size(); };
  for (auto _ : state) {
    const RunSummary summary = run_study(study, {}, options);
    benchmark::DoNotOptimize(summary.run);
  }
  state.counters["cases_per_s"] =
      benchmark::Counter(static_cast<double>(cases), benchmark::Counter::kIsRate);
}

// The coupled design loop and, once per design, the derivatives and open-loop dynamics.
void BM_ConvergedWigeonDesigns(benchmark::State& state) {
  static const Study study = converge_study(512, {"cruise_control"});
  run(state, study);
}
BENCHMARK(BM_ConvergedWigeonDesigns)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The coupled design loop alone (paper II-VI: wing, hover, mass, gear, tail and surfaces).
void BM_ConvergedWigeonDesignLoop(benchmark::State& state) {
  static const Study study =
      converge_study(512, {"cruise_control", "cruise_dynamics", "stability_derivatives"});
  run(state, study);
}
BENCHMARK(BM_ConvergedWigeonDesignLoop)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// configs/wigeon.json as shipped, with the NLopt tuning of both controllers per design.
void BM_ConvergedWigeonDesignsWithControlTuning(benchmark::State& state) {
  static const Study study = converge_study(8, {});
  run(state, study);
}
BENCHMARK(BM_ConvergedWigeonDesignsWithControlTuning)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_WingPlacementMap(benchmark::State& state) {
  static const Study study = read_study(
      registry(), std::string(TANDEM_SOURCE_DIR) + "/configs/studies/fig06_cm_alpha_map.json");
  run(state, study);
}
BENCHMARK(BM_WingPlacementMap)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_HoverAcaiStudy(benchmark::State& state) {
  static const Study study = read_study(
      registry(), std::string(TANDEM_SOURCE_DIR) + "/configs/studies/fig26_acai_cg.json");
  run(state, study);
}
BENCHMARK(BM_HoverAcaiStudy)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// One case on one thread, without the runner: the cost of the evaluation itself.
void BM_SingleWingPlacementCase(benchmark::State& state) {
  static const Study study = read_study(
      registry(), std::string(TANDEM_SOURCE_DIR) + "/configs/studies/fig06_cm_alpha_map.json");
  static const auto cases = all_cases(study);
  std::vector<double> values;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(run_case(study, i, cases[i], values));
    i = (i + 1) % cases.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_SingleWingPlacementCase);

}  // namespace
