// Optimizer layer: the "optimization" config section and its error messages, and the evaluation
// budget and success claims (class 7), on the Sellar MDO problem.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "optimizers/config_reader.hpp"
#include "optimizers/evaluator.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/report.hpp"
#include "tests/support/sellar.hpp"
#include "tests/support/sellar_optimization.hpp"

using namespace tandem;
using namespace tandem::testing::sellar_optimization;

namespace {

nlohmann::json sellar_section() {
  return {{"backend", "ipopt"},
          {"objective", "f"},
          {"note", "free text"},
          {"design_variables",
           {{{"name", "z1"}, {"lower", -10}, {"upper", 10}},
            {{"name", "/d1/coupled/z2"}, {"lower", 0}, {"upper", 10}, {"initial", 1.5}},
            {{"name", "x1"}, {"lower", 0}, {"upper", 10}, {"note_x1", "origin"}}}},
          {"constraints", {{{"variable", "y2"}, {"upper", 20}}}},
          {"max_evaluations", 300},
          {"finite_difference", "forward"},
          {"finite_difference_step", 1e-7}};
}

}  // namespace

TEST_CASE("The optimization config section", "[optimizers][config]") {
  const Problem problem = make_sellar();
  SECTION("a full section is read, initial values default to the config's values") {
    const OptimizationConfig config = read_section(problem, sellar_section());
    CHECK(config.backend == "ipopt");
    const OptimizationSpec& spec = config.spec;
    CHECK(spec.objective == "f");
    CHECK(spec.sense == Sense::minimize);
    REQUIRE(spec.design_variables.size() == 3);
    CHECK(spec.design_variables[0].initial == 5.0);  // problem.start
    CHECK(spec.design_variables[1].name == "z2");    // named by its JSON pointer
    CHECK(spec.design_variables[1].initial == 1.5);
    REQUIRE(spec.constraints.size() == 1);
    CHECK(spec.constraints[0].name == "y2");
    CHECK(spec.constraints[0].upper == 20.0);
    CHECK(std::isinf(spec.constraints[0].lower));
    CHECK(spec.discipline_constraints);
    CHECK(spec.options.max_evaluations == 300);
    CHECK(spec.options.finite_difference == FiniteDifference::forward);
    CHECK(spec.options.finite_difference_step == 1e-7);
    CHECK(spec.options.algorithm == "cobyla");  // defaults
    CHECK(spec.options.constraint_tolerance == 1e-6);
    // The section drives a run end to end, and the result document names everything.
    const OptimizationResult result = make_optimizer(config.backend)->optimize(problem, spec);
    REQUIRE(result.success);
    CHECK(result.objective == Approx(kSellarMinimum).epsilon(1e-5));
    const nlohmann::json json = optimization_json(problem, spec, result);
    CHECK(json["success"] == true);
    CHECK(json["objective"]["name"] == "f");
    CHECK(json["design_variables"][1]["name"] == "z2");
    CHECK(json["evaluations"].size() == result.evaluations.size());
    CHECK(json["evaluations"][0]["status"] == "converged");
    CHECK(json["constraint_names"].size() == 3);  // g1, g2, y2
    CHECK(json["result"]["status"] == "converged");
    const std::string summary = optimization_summary(problem, spec, result);
    CHECK_THAT(summary, Catch::Contains("optimisation with ipopt: success") &&
                            Catch::Contains("minimize f = 3.1833") &&
                            Catch::Contains("constraints imposed by the optimisation"));
  }
  SECTION("an unknown key names its pointer and the closest key") {
    nlohmann::json section = sellar_section();
    section["max_evaluation"] = 10;
    section.erase("max_evaluations");
    REQUIRE_THROWS_WITH(read_section(problem, section),
                        Catch::Contains("unknown key \"max_evaluation\"") &&
                            Catch::Contains("did you mean \"max_evaluations\"?"));
    try {
      (void)read_section(problem, section);
    } catch (const InputError& error) {
      CHECK(error.path() == "/optimization/max_evaluation");
    }
  }
  SECTION("an unknown key inside a design variable") {
    nlohmann::json section = sellar_section();
    section["design_variables"][2]["upper_bound"] = 3;
    REQUIRE_THROWS_WITH(read_section(problem, section), Catch::Contains("\"upper_bound\""));
    try {
      (void)read_section(problem, section);
    } catch (const InputError& error) {
      CHECK(error.path() == "/optimization/design_variables/2/upper_bound");
    }
  }
  SECTION("an unknown objective names the pointer and the closest output") {
    nlohmann::json section = sellar_section();
    section["objective"] = "g";
    try {
      (void)read_section(problem, section);
      FAIL("no error");
    } catch (const InputError& error) {
      CHECK(error.path() == "/optimization/objective");
      CHECK_THAT(error.what(), Catch::Contains("did you mean \"f\"?"));
    }
  }
  SECTION("bad values name their pointer, value and range") {
    nlohmann::json section = sellar_section();
    section["design_variables"][2]["lower"] = -1;
    try {
      (void)read_section(problem, section);
      FAIL("no error");
    } catch (const InputError& error) {
      CHECK(error.path() == "/optimization/design_variables/2/lower");
      CHECK_THAT(error.what(), Catch::Contains("value -1 is outside the allowed range [0, inf)"));
    }
    section = sellar_section();
    section["design_variables"][0]["initial"] = 20;
    REQUIRE_THROWS_WITH(read_section(problem, section), Catch::Contains("[-10, 10]"));
    section = sellar_section();
    section["backend"] = "ipop";
    REQUIRE_THROWS_WITH(read_section(problem, section), Catch::Contains("did you mean \"ipopt\"?"));
    section = sellar_section();
    section["design_variables"] = nlohmann::json::array();
    REQUIRE_THROWS_WITH(read_section(problem, section), Catch::Contains("at least 1 element"));
    section = sellar_section();
    section["design_variables"][1]["name"] = "/d1/coupled/nothing";
    REQUIRE_THROWS_WITH(read_section(problem, section),
                        Catch::Contains("no parameter of the model is read from"));
    section = sellar_section();
    section["finite_difference_step"] = 0;
    REQUIRE_THROWS_WITH(read_section(problem, section), Catch::Contains("[1e-10, 1)"));
    // Issue 21 class 7: a step of 1e-16 measures round-off, not the slope, and Ipopt stopped at
    // the start point claiming success; it is refused with its pointer and the range.
    section = sellar_section();
    section["finite_difference_step"] = 1e-16;
    REQUIRE_THROWS_WITH(
        read_section(problem, section),
        Catch::Contains("/optimization/finite_difference_step") && Catch::Contains("[1e-10, 1)"));
  }
}

TEST_CASE("class 7: max_evaluations is never overshot, by either backend", "[optimizers][budget]") {
  // Issue 21: a budget of 1 ran 5 convergences (Ipopt's first finite-difference gradient).
  const Problem problem = make_sellar();
  for (const char* backend : {"nlopt", "ipopt"}) {
    for (const std::size_t budget : {std::size_t{1}, std::size_t{2}, std::size_t{7}}) {
      INFO(backend << " max_evaluations " << budget);
      OptimizationSpec spec = sellar_spec();
      spec.options.max_evaluations = budget;
      const OptimizationResult result = make_optimizer(backend)->optimize(problem, spec);
      CHECK(result.evaluations.size() <= budget);
      CHECK_FALSE(result.success);
      CHECK_THAT(result.termination,
                 Catch::Contains("max_evaluations (" + std::to_string(budget) + ") reached"));
      if (budget == 1) {
        CHECK(result.evaluations.size() == 1);
        CHECK(result.design == std::vector<double>{5.0, 2.0, 1.0});
      }
    }
  }
}

TEST_CASE("class 7: no success is claimed for a design worse than a feasible point evaluated",
          "[optimizers][honest]") {
  // Extreme penalty weights: BOBYQA's penalised objective is so steep that it may stop early. If
  // it reports success, the design is at least as good as every feasible point it evaluated.
  const Problem problem = make_sellar();
  for (const double weight : {1e-8, 1e12}) {
    INFO("penalty_weight " << weight);
    OptimizationSpec spec = sellar_spec();
    spec.options.algorithm = "bobyqa";
    spec.options.penalty_weight = weight;
    const OptimizationResult result = make_optimizer("nlopt")->optimize(problem, spec);
    if (!result.success) continue;
    for (const Evaluation& e : result.evaluations) {
      if (e.accepted() && e.feasible) {
        CHECK(e.objective >= result.objective - 1e-4 * std::max(1.0, std::abs(result.objective)));
      }
    }
  }
}

TEST_CASE("Options set in code are checked against the ranges the config reader uses",
          "[optimizers][options]") {
  // kBackendOptions is the one table of the ranges: a spec built in code gets the same refusal,
  // naming the option, its value and its range, as the config would.
  const Problem problem = make_sellar();
  OptimizationSpec spec = sellar_spec();
  spec.options.initial_step = 2.0;
  try {
    (void)make_optimizer("nlopt")->optimize(problem, spec);
    FAIL("an initial step of 2 was accepted");
  } catch (const InputError& error) {
    CHECK_THAT(std::string(error.what()), Catch::Contains("initial_step = 2 is outside (0, 1]"));
  }
  spec = sellar_spec();
  spec.options.max_evaluations = 0;
  CHECK_THROWS_WITH(make_optimizer("nlopt")->optimize(problem, spec),
                    Catch::Contains("max_evaluations = 0 is outside"));
}
