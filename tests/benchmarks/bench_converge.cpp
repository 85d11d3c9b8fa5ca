// One full coupled convergence of the Wigeon (configs/wigeon.json): the config is assembled once,
// each iteration copies the start vector and converges it, as a sweep or an optimiser does.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "core/problem.hpp"
#include "disciplines/all.hpp"

namespace {

tandem::Problem wigeon() {
  std::ifstream file(std::string(TANDEM_SOURCE_DIR) + "/configs/wigeon.json");
  std::stringstream text;
  text << file.rdbuf();
  return tandem::assemble_problem(tandem::make_registry(),
                                  tandem::ConfigDocument::parse(text.str(), "wigeon.json"));
}

void BM_WigeonConvergence(benchmark::State& state) {
  const tandem::Problem problem = wigeon();
  for (auto _ : state) {
    auto run = tandem::converge(problem, problem.start);
    if (!run.solve.converged()) state.SkipWithError("the Wigeon did not converge");
    benchmark::DoNotOptimize(run.values.data());
  }
}
BENCHMARK(BM_WigeonConvergence)->Unit(benchmark::kMicrosecond);

void BM_WigeonAssembly(benchmark::State& state) {
  for (auto _ : state) {
    auto problem = wigeon();
    benchmark::DoNotOptimize(problem.start.data());
  }
}
BENCHMARK(BM_WigeonAssembly)->Unit(benchmark::kMicrosecond);

}  // namespace
