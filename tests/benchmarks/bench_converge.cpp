// One full coupled convergence of the Wigeon (configs/wigeon.json): the config is assembled once,
// each iteration copies the start vector and converges it, as a sweep or an optimiser does.
#include <benchmark/benchmark.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/problem.hpp"
#include "disciplines/all.hpp"

namespace {

// configs/wigeon.json as it is, or without the sections named in `without`.
tandem::Problem wigeon(const std::vector<std::string>& without = {}) {
  std::ifstream file(std::string(TANDEM_SOURCE_DIR) + "/configs/wigeon.json");
  std::stringstream text;
  text << file.rdbuf();
  auto config = nlohmann::json::parse(text.str());
  for (const auto& section : without) config.erase(section);
  return tandem::assemble_problem(tandem::make_registry(),
                                  tandem::ConfigDocument::from_json(config, "wigeon.json"));
}

// The design loop and the derivatives and dynamics, without the controller tuning.
void BM_WigeonConvergence(benchmark::State& state) {
  const tandem::Problem problem = wigeon({"cruise_control"});
  for (auto _ : state) {
    auto run = tandem::converge(problem, problem.start);
    if (!run.solve.converged()) state.SkipWithError("the Wigeon did not converge");
    benchmark::DoNotOptimize(run.values.data());
  }
}
BENCHMARK(BM_WigeonConvergence)->Unit(benchmark::kMicrosecond);

// The same with Anderson acceleration in place of the config's Aitken (solver.anderson).
void BM_WigeonConvergenceAnderson(benchmark::State& state) {
  tandem::Problem problem = wigeon({"cruise_control"});
  problem.options.aitken = false;
  problem.options.anderson = true;
  for (auto _ : state) {
    auto run = tandem::converge(problem, problem.start);
    if (!run.solve.converged()) state.SkipWithError("the Wigeon did not converge");
    benchmark::DoNotOptimize(run.values.data());
  }
}
BENCHMARK(BM_WigeonConvergenceAnderson)->Unit(benchmark::kMicrosecond);

// The whole configs/wigeon.json, including the NLopt tuning of both controllers.
void BM_WigeonConvergenceWithControlTuning(benchmark::State& state) {
  const tandem::Problem problem = wigeon();
  for (auto _ : state) {
    auto run = tandem::converge(problem, problem.start);
    if (!run.solve.converged()) state.SkipWithError("the Wigeon did not converge");
    benchmark::DoNotOptimize(run.values.data());
  }
}
BENCHMARK(BM_WigeonConvergenceWithControlTuning)->Unit(benchmark::kMillisecond);

// The design loop's cost against the number of fixed-point passes: the Wigeon's loop (without
// the post-convergence analyses) run for exactly N passes, tolerances too tight to stop earlier.
void BM_WigeonPasses(benchmark::State& state) {
  const tandem::Problem problem = wigeon({"cruise_control"});
  tandem::FixedPointOptions options = problem.options;
  options.max_iterations = static_cast<std::size_t>(state.range(0));
  options.absolute_tolerance = 1e-300;
  options.relative_tolerance = 0.0;
  options.stall_limit = 0;
  std::vector<double> values;
  for (auto _ : state) {
    values = problem.start;
    auto result = tandem::solve_fixed_point(*problem.model, values, options);
    if (result.iterations != options.max_iterations) state.SkipWithError("stopped early");
    benchmark::DoNotOptimize(values.data());
  }
}
BENCHMARK(BM_WigeonPasses)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

void BM_WigeonAssembly(benchmark::State& state) {
  for (auto _ : state) {
    auto problem = wigeon();
    benchmark::DoNotOptimize(problem.start.data());
  }
}
BENCHMARK(BM_WigeonAssembly)->Unit(benchmark::kMicrosecond);

}  // namespace
