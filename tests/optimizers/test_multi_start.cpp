// Multi-start (optimizers/multi_start.hpp) on a function with two known local minima: the
// Forrester function f(x) = (6x - 2)^2 sin(12x - 4) on [0, 1] (Forrester, Sobester & Keane,
// Engineering Design via Surrogate Modelling, Wiley 2008, p. 83), whose local minimum is at
// x = 0.142589 (f = -0.986325) and global one at x = 0.757249 (f = -6.020740) (both located
// here by a bounded scalar minimisation to 1e-12 in x; docs/verification.md).
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "core/problem.hpp"
#include "optimizers/config_reader.hpp"
#include "optimizers/multi_start.hpp"
#include "optimizers/report.hpp"

using namespace tandem;

namespace {

constexpr double kLocalX = 0.142589, kLocalF = -0.986325;
constexpr double kGlobalX = 0.757249, kGlobalF = -6.020740;

class Forrester final : public Component {
 public:
  Forrester() : Component("forrester", "Forrester's one-dimensional test function", "forrester") {
    x_ = add_input({.name = "x", .unit = "-"});
    f_ = add_output({.name = "f", .unit = "-"});
  }

 private:
  void do_compute(const Inputs& in, Outputs& out) const override {
    const double x = in[x_];
    out[f_] = std::pow(6.0 * x - 2.0, 2) * std::sin(12.0 * x - 4.0);
  }
  InputId x_;
  OutputId f_;
};

Problem make_forrester() {
  std::vector<std::unique_ptr<Component>> components;
  components.push_back(std::make_unique<Forrester>());
  Problem problem;
  problem.name = "forrester";
  problem.model = std::make_unique<Model>(std::move(components));
  problem.start = problem.model->make_values();
  return problem;
}

OptimizationSpec forrester_spec() {
  OptimizationSpec spec;
  spec.design_variables = {{.name = "x", .lower = 0.0, .upper = 1.0, .initial = 0.1}};
  spec.objective = "f";
  // Stop on the step in x alone: an objective test stops COBYLA on the flat bottom of the global
  // basin (f'' ~ 800) up to 1.5e-3 away from the minimum.
  spec.options.x_relative_tolerance = 1e-10;
  spec.options.f_relative_tolerance = 0.0;
  return spec;
}

}  // namespace

TEST_CASE("Multi-start finds both local minima of the Forrester function",
          "[optimizers][multi_start]") {
  const Problem problem = make_forrester();
  const auto optimizer = make_optimizer("nlopt");
  SECTION("one start in the local basin ends at the local minimum") {
    const OptimizationResult single = optimizer->optimize(problem, forrester_spec());
    REQUIRE(single.success);
    CHECK(single.design[0] == Approx(kLocalX).epsilon(1e-5));
  }
  SECTION("eight Latin-hypercube starts find both, the global one first") {
    const MultiStartResult multi =
        optimize_from_starts(*optimizer, problem, forrester_spec(), {.starts = 8, .seed = 1});
    REQUIRE(multi.runs.size() == 8);
    REQUIRE(multi.starts.size() == 8);
    // One start per eighth of [0, 1].
    std::vector<int> strata(8, 0);
    for (const auto& start : multi.starts) ++strata[static_cast<std::size_t>(start[0] * 8.0)];
    CHECK(strata == std::vector<int>(8, 1));
    REQUIRE(multi.optima.size() == 2);
    // 1e-5 relative: the published digits (6 significant) and the stopping tolerance 1e-10 in x.
    CHECK(multi.optima[0].design[0] == Approx(kGlobalX).epsilon(1e-5));
    CHECK(multi.optima[0].objective == Approx(kGlobalF).epsilon(1e-6));
    CHECK(multi.optima[1].design[0] == Approx(kLocalX).epsilon(1e-5));
    CHECK(multi.optima[1].objective == Approx(kLocalF).epsilon(1e-6));
    CHECK(multi.optima[0].runs.size() + multi.optima[1].runs.size() == 8);
    CHECK(multi.best == multi.optima[0].runs.front());
    CHECK(multi.runs[multi.best].objective == Approx(kGlobalF).epsilon(1e-6));

    const nlohmann::json json = multi_start_json({.starts = 8, .seed = 1}, multi);
    CHECK(json.at("runs").size() == 8);
    CHECK(json.at("optima").size() == 2);
    CHECK(json.at("reported_run") == multi.best);
    const std::string text = multi_start_text({.starts = 8, .seed = 1}, multi);
    CHECK_THAT(text, Catch::Contains("8 Latin-hypercube starts (seed 1)"));
    CHECK_THAT(text, Catch::Contains("2 distinct optima"));
  }
}

TEST_CASE("Optima within the distinct tolerance are one", "[optimizers][multi_start]") {
  const OptimizationSpec spec = forrester_spec();
  std::vector<OptimizationResult> runs(3);
  const auto set = [](OptimizationResult& r, double x, double f) {
    r.design = {x};
    r.objective = f;
    r.success = true;
    r.run.solve.status = SolveStatus::converged;
  };
  set(runs[0], 0.5, -1.0);
  set(runs[1], 0.5 + 0.5 * kDistinctOptimumTolerance, -1.5);  // the same optimum, better
  set(runs[2], 0.5 + 2.0 * kDistinctOptimumTolerance, -1.2);  // another
  const std::vector<DistinctOptimum> optima = distinct_optima(spec, runs);
  REQUIRE(optima.size() == 2);
  CHECK(optima[0].runs == std::vector<std::size_t>{1, 0});
  CHECK(optima[1].runs == std::vector<std::size_t>{2});
}

TEST_CASE("The starts key is read and checked", "[optimizers][multi_start][config]") {
  const Problem problem = make_forrester();
  const auto read = [&](const nlohmann::json& section) {
    const auto document = ConfigDocument::from_json({{"optimization", section}}, "test");
    return read_optimization_config(ConfigNode::root(document).object("optimization"), problem);
  };
  nlohmann::json section = {
      {"objective", "f"},
      {"design_variables", {{{"name", "x"}, {"lower", 0.0}, {"upper", 1.0}, {"initial", 0.5}}}}};
  CHECK(read(section).multi_start.starts == 1);
  section["starts"] = 5;
  section["start_seed"] = 7;
  CHECK(read(section).multi_start.starts == 5);
  CHECK(read(section).multi_start.seed == 7);
  section["starts"] = 0;
  CHECK_THROWS_WITH(read(section), Catch::Contains("/optimization/starts") &&
                                       Catch::Contains("0") && Catch::Contains("10000"));
}
