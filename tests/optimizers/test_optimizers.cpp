// Optimizer layer: the Sellar MDO problem (Sellar, Batill, Renaud 1996, "Response surface based,
// concurrent subspace optimization for multidisciplinary system design", AIAA 96-0714; the
// OpenMDAO reference problem) solved with NLopt and Ipopt, rejected design points, maximisation,
// the evaluation log and bad specs. The "optimization" config section and the evaluation
// budget are in test_optimizers_config.cpp.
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

TEST_CASE("Sellar minimum with NLopt COBYLA", "[optimizers][nlopt][sellar]") {
  const Problem problem = make_sellar();
  const auto optimizer = make_optimizer("nlopt");
  CHECK(optimizer->name() == "nlopt");
  const OptimizationResult result = optimizer->optimize(problem, sellar_spec());
  check_sellar_optimum(problem, result);
  CHECK(result.algorithm == "cobyla");
  CHECK(result.backend_converged);
  CHECK(result.initial_objective == Approx(28.588308).epsilon(1e-6));  // f at z = (5, 2), x1 = 1
  CHECK(result.rejected_evaluations == 0);
  // NLopt's maxeval counts every convergence; the final one is the returned (cached) point.
  CHECK(result.evaluations.size() <= sellar_spec().options.max_evaluations);
}

TEST_CASE("Sellar minimum with Ipopt (finite differences, limited-memory Hessian)",
          "[optimizers][ipopt][sellar]") {
  const Problem problem = make_sellar();
  const auto optimizer = make_optimizer("ipopt");
  CHECK(optimizer->name() == "ipopt");
  SECTION("central differences") {
    const OptimizationResult result = optimizer->optimize(problem, sellar_spec());
    check_sellar_optimum(problem, result);
    CHECK_THAT(result.termination, Catch::Contains("optimal solution found"));
  }
  SECTION("forward differences") {
    OptimizationSpec spec = sellar_spec();
    spec.options.finite_difference = FiniteDifference::forward;
    const OptimizationResult result = optimizer->optimize(problem, spec);
    check_sellar_optimum(problem, result);
  }
}

TEST_CASE("Sellar minimum with the penalty algorithms BOBYQA and Nelder-Mead",
          "[optimizers][nlopt][sellar]") {
  // Sequential quadratic penalty: rounds of growing weight until g1 holds within 1e-6. The
  // rounds end on the objective tolerance while x1 may still sit up to ~1e-4 off its bound (its
  // cost x1^2 + x1 is flat there), so the bound-active variables get 1e-3 absolute here.
  const Problem problem = make_sellar();
  const auto optimizer = make_optimizer("nlopt");
  for (const char* algorithm : {"bobyqa", "nelder_mead"}) {
    INFO(algorithm);
    OptimizationSpec spec = sellar_spec(algorithm);
    spec.options.max_evaluations = 1000;  // Nelder-Mead needs about 780 here
    const OptimizationResult result = optimizer->optimize(problem, spec);
    INFO(result.termination);
    CHECK(result.success);
    CHECK_THAT(result.termination, Catch::Contains("penalty round"));
    CHECK(result.objective == Approx(kSellarMinimum).epsilon(1e-5));
    CHECK(result.design[0] == Approx(kSellarZ1).epsilon(1e-4));
    CHECK(result.design[1] == Approx(0.0).margin(1e-3));
    CHECK(result.design[2] == Approx(0.0).margin(1e-3));
    CHECK(value_of(problem, result.run, "y1") == Approx(3.16).epsilon(1e-6));
    CHECK(result.optimum_feasible());
  }
}

TEST_CASE("Maximising -f finds the same design as minimising f", "[optimizers][sellar]") {
  const Problem problem = make_sellar();
  for (const char* backend : {"nlopt", "ipopt"}) {
    INFO(backend);
    OptimizationSpec spec = sellar_spec();
    spec.objective = "neg_f";
    spec.sense = Sense::maximize;
    const OptimizationResult result = make_optimizer(backend)->optimize(problem, spec);
    REQUIRE(result.success);
    CHECK(result.objective == Approx(-kSellarMinimum).epsilon(1e-5));  // reported in its own sign
    CHECK(result.design[0] == Approx(kSellarZ1).epsilon(1e-4));
    // Minimising -f instead (maximising f) goes the other way: f grows from its initial value.
    spec.sense = Sense::minimize;
    spec.options.max_evaluations = 40;
    const OptimizationResult opposite = make_optimizer(backend)->optimize(problem, spec);
    CHECK(opposite.objective < opposite.initial_objective - 1.0);
  }
}

TEST_CASE("The evaluation log records every design convergence", "[optimizers][log]") {
  const Problem problem = make_sellar();
  SECTION("NLopt: point evaluations only, first at the initial design") {
    OptimizationSpec spec = sellar_spec();
    spec.options.max_evaluations = 25;
    const OptimizationResult result = make_optimizer("nlopt")->optimize(problem, spec);
    CHECK_FALSE(result.success);  // stopped by the budget
    CHECK_FALSE(result.backend_converged);
    CHECK_THAT(result.termination, Catch::Contains("max_evaluations (25) reached"));
    // The budget is a hard limit, the final convergence of the returned design included; from
    // this start COBYLA spends all of it (pinned: the returned design's convergence is one of
    // the 25, not a 26th).
    CHECK(result.evaluations.size() == 25);
    const Evaluation& first = result.evaluations.front();
    CHECK(first.design == std::vector<double>{5.0, 2.0, 1.0});
    CHECK(first.objective == Approx(28.588308).epsilon(1e-6));
    CHECK(first.feasible);
    CHECK(result.constraint_names == std::vector<std::string>{"g1", "g2"});
    std::size_t rejected = 0;
    for (const Evaluation& e : result.evaluations) {
      CHECK(e.kind == EvaluationKind::point);
      CHECK(e.iterations > 0);
      if (!e.accepted()) {
        // Sellar's own domain: y1 < 0 where sqrt(y1) is taken (the small-z1 corner).
        ++rejected;
        CHECK(e.status == SolveStatus::analysis_failed);
        CHECK_THAT(e.message, Catch::Contains("input y1 = "));
        CHECK(e.constraint_margins.empty());
        CHECK_FALSE(e.feasible);
        continue;
      }
      REQUIRE(e.constraint_margins.size() == 2);
      CHECK(std::isfinite(e.objective));
      CHECK(e.feasible == (e.constraint_margins[0] >= -1e-6 && e.constraint_margins[1] >= -1e-6));
    }
    CHECK(rejected == result.rejected_evaluations);
    // The last logged point is the returned design, with the reported objective.
    CHECK(result.evaluations.back().design == result.design);
    CHECK(result.evaluations.back().objective == result.objective);
  }
  SECTION("Ipopt: finite-difference points are logged as gradient evaluations") {
    const OptimizationResult result = make_optimizer("ipopt")->optimize(problem, sellar_spec());
    std::size_t points = 0, gradients = 0;
    for (const Evaluation& e : result.evaluations) {
      (e.kind == EvaluationKind::point ? points : gradients)++;
    }
    CHECK(points > 1);
    CHECK(gradients >= 2 * 3);  // at least one central-difference gradient in 3 variables
  }
}

TEST_CASE("Finite-difference gradients match the implicit derivatives of the Sellar MDA",
          "[optimizers][gradient]") {
  // Implicit differentiation of y1 = z1^2 + z2 + x1 - 0.2 y2, y2 = sqrt(y1) + z1 + z2, with
  // s = 1 / (2 sqrt(y1)): dy1/dx1 = 1 / (1 + 0.2 s), dy1/dz1 = (2 z1 - 0.2) / (1 + 0.2 s),
  // dy2/d. = s dy1/d. (+ 1 for z1); df = 2 x1 dx1 + dy1 - exp(-y2) dy2.
  const Problem problem = make_sellar();
  Evaluator evaluator(problem, sellar_spec());
  REQUIRE(evaluator.row_count() == 2);  // g1.lower, g2.upper
  CHECK(evaluator.row_names() == std::vector<std::string>{"g1.lower", "g2.upper"});
  std::vector<double> gradient(3), jacobian(6);
  const auto expected = [&](const std::vector<double>& x) {
    REQUIRE(evaluator.evaluate(x).accepted);
    const double y1 = value_of(problem, evaluator.last_run(), "y1");
    const double y2 = value_of(problem, evaluator.last_run(), "y2");
    const double s = 1.0 / (2.0 * std::sqrt(y1));
    const double dy1_dx1 = 1.0 / (1.0 + 0.2 * s);
    const double dy1_dz1 = (2.0 * x[0] - 0.2) / (1.0 + 0.2 * s);
    const double dy2_dx1 = s * dy1_dx1, dy2_dz1 = s * dy1_dz1 + 1.0;
    return std::array<double, 4>{dy1_dz1 - std::exp(-y2) * dy2_dz1,
                                 2.0 * x[2] + dy1_dx1 - std::exp(-y2) * dy2_dx1, dy1_dz1,
                                 -dy2_dz1};  // df/dz1, df/dx1, d(g1 row)/dz1, d(g2 row)/dz1
  };
  SECTION("central differences inside the bounds: 1e-6 relative (truncation h^2 ~ 1e-12)") {
    const std::vector<double> x = {3.0, 1.0, 2.0};
    const auto d = expected(x);
    REQUIRE(evaluator.gradient(x, FiniteDifference::central, 1e-5, gradient, jacobian));
    CHECK(gradient[0] == Approx(d[0]).epsilon(1e-6));
    CHECK(gradient[2] == Approx(d[1]).epsilon(1e-6));
    CHECK(jacobian[0] == Approx(d[2]).epsilon(1e-6));
    CHECK(jacobian[3] == Approx(d[3]).epsilon(1e-6));
  }
  SECTION("at the upper bound the step is taken inwards: 1e-4 relative (one sided, O(h))") {
    const std::vector<double> x = {10.0, 1.0, 2.0};
    const auto d = expected(x);
    const std::size_t before = evaluator.evaluation_count();
    REQUIRE(evaluator.gradient(x, FiniteDifference::forward, 1e-6, gradient, jacobian));
    CHECK(evaluator.evaluation_count() == before + 3);  // one perturbed point per variable
    for (std::size_t k = before; k < evaluator.evaluation_count(); ++k) {
      CHECK(evaluator.log()[k].kind == EvaluationKind::gradient);
      CHECK(evaluator.log()[k].design[0] <= 10.0);
    }
    CHECK(gradient[0] == Approx(d[0]).epsilon(1e-4));
    CHECK(jacobian[0] == Approx(d[2]).epsilon(1e-4));
    // Asking again at the same point reuses the gradient.
    REQUIRE(evaluator.gradient(x, FiniteDifference::forward, 1e-6, gradient, jacobian));
    CHECK(evaluator.evaluation_count() == before + 3);
  }
}

TEST_CASE("A design point where the MDA fails is recorded and never accepted",
          "[optimizers][failure]") {
  SECTION("the evaluator rejects it and keeps its warm start") {
    const Problem problem = make_sellar({.fail_above = 3.0, .fail_below = 4.0});
    Evaluator evaluator(problem, sellar_spec());
    const std::vector<double> good = {5.0, 2.0, 1.0}, bad = {3.5, 2.0, 1.0};
    const double f_good = evaluator.evaluate(good).minimized;
    const Evaluator::Point failed = evaluator.evaluate(bad);
    CHECK_FALSE(failed.accepted);
    CHECK(std::isnan(failed.minimized));
    CHECK(failed.rows.empty());
    REQUIRE(evaluator.log().size() == 2);
    const Evaluation& record = evaluator.log().back();
    CHECK(record.status == SolveStatus::analysis_failed);
    CHECK_FALSE(record.accepted());
    CHECK_FALSE(record.feasible);
    CHECK(std::isnan(record.objective));
    CHECK_THAT(record.message, Catch::Contains("inside the failing band"));
    CHECK(evaluator.last_constraints().empty());
    // Asking for the same rejected point again does not converge again.
    CHECK_FALSE(evaluator.evaluate(bad).accepted);
    CHECK(evaluator.log().size() == 2);
    CHECK(evaluator.evaluate(good).minimized == Approx(f_good).epsilon(1e-12));
  }
  SECTION("a solver that runs out of iterations is rejected with its status") {
    Problem problem = make_sellar();
    problem.options.max_iterations = 2;
    const OptimizationResult result = make_optimizer("nlopt")->optimize(problem, sellar_spec());
    CHECK_FALSE(result.success);
    CHECK_THAT(result.termination, Catch::Contains("initial design was rejected") &&
                                       Catch::Contains("max_iterations after 2 iterations"));
    REQUIRE(result.evaluations.size() == 1);
    CHECK(result.evaluations[0].status == SolveStatus::max_iterations);
    CHECK(result.rejected_evaluations == 1);
    CHECK_FALSE(result.optimum_converged());
    CHECK(std::isnan(result.objective));
    const nlohmann::json json = optimization_json(problem, sellar_spec(), result);
    CHECK(json["objective"]["value"].is_null());  // JSON has no NaN
    CHECK(json["evaluations"][0]["status"] == "max_iterations");
    CHECK(json["evaluations"][0]["accepted"] == false);
  }
  SECTION("a failing band beside the optimum is probed, rejected, and the optimum still found") {
    // z1 in (1.0, 1.9) cannot be evaluated; the optimum z1 = 1.9776 is 0.08 away. Ipopt's
    // iterates happen to stay out of the band; COBYLA steps into it.
    const Problem problem = make_sellar({.fail_above = 1.0, .fail_below = 1.9});
    for (const char* backend : {"nlopt", "ipopt"}) {
      INFO(backend);
      const OptimizationResult result = make_optimizer(backend)->optimize(problem, sellar_spec());
      if (std::string(backend) == "nlopt") CHECK(result.rejected_evaluations > 0);
      for (const Evaluation& e : result.evaluations) {
        if (e.design[0] > 1.0 && e.design[0] < 1.9) {
          CHECK_FALSE(e.accepted());
          CHECK(e.status == SolveStatus::analysis_failed);
          CHECK(std::isnan(e.objective));
        }
      }
      REQUIRE(result.success);
      CHECK(result.objective == Approx(kSellarMinimum).epsilon(1e-5));
      CHECK(result.design[0] == Approx(kSellarZ1).epsilon(1e-4));
    }
  }
  SECTION("a failing band across the path: Ipopt cuts its step back, COBYLA restarts at the wall") {
    // z1 in (3, 4) cannot be evaluated; the start is z1 = 5, the optimum 1.9776.
    const Problem problem = make_sellar({.fail_above = 3.0, .fail_below = 4.0});
    const OptimizationResult ipopt = make_optimizer("ipopt")->optimize(problem, sellar_spec());
    CHECK(ipopt.rejected_evaluations > 0);  // a trial step landed in the band
    REQUIRE(ipopt.success);
    CHECK(ipopt.objective == Approx(kSellarMinimum).epsilon(1e-5));
    // A local derivative-free method sees the band as a wall: COBYLA first stops on its edge,
    // z1 = 4, never inside it. That stop is not stationary (the wall is no constraint), so it is
    // restarted there with a fresh first step, which crosses the band to the optimum.
    const OptimizationResult cobyla = make_optimizer("nlopt")->optimize(problem, sellar_spec());
    CHECK(cobyla.rejected_evaluations > 0);
    CHECK(cobyla.restarts >= 1);
    CHECK_THAT(cobyla.termination, Catch::Contains("showed a stall"));
    REQUIRE(cobyla.success);
    CHECK(cobyla.objective == Approx(kSellarMinimum).epsilon(1e-5));
    bool stopped_at_wall = false;
    for (const Evaluation& e : cobyla.evaluations) {
      if (e.design[0] > 3.0 && e.design[0] < 4.0) CHECK_FALSE(e.accepted());
      if (e.kind == EvaluationKind::sensitivity && std::abs(e.design[0] - 4.0) < 1e-3)
        stopped_at_wall = true;
    }
    CHECK(stopped_at_wall);  // the stall check's gradient points sit at the wall
  }
}

TEST_CASE("An exception that is not an analysis failure is rethrown after the backend stops",
          "[optimizers][failure]") {
  const Problem problem = make_sellar({.fail_above = -10.0, .fail_below = 4.99, .crash = true});
  for (const char* backend : {"nlopt", "ipopt"}) {
    INFO(backend);
    REQUIRE_THROWS_WITH(make_optimizer(backend)->optimize(problem, sellar_spec()),
                        Catch::Contains("cliff crashed"));
  }
}

TEST_CASE("Constraints on named outputs, with or without the discipline constraints",
          "[optimizers][constraints]") {
  // y1 >= 3.5 instead of g1 (and y2 <= 24 given by the optimisation): the optimum moves onto
  // y1 = 3.5, and both backends agree on it to the NLopt tolerance.
  const Problem problem = make_sellar({.discipline_constraints = false});
  OptimizationSpec spec = sellar_spec();
  spec.constraints = {{.name = "y1_min", .variable = "y1", .lower = 3.5},
                      {.variable = "y2", .upper = 24.0}};
  const auto nlopt_result = make_optimizer("nlopt")->optimize(problem, spec);
  const auto ipopt_result = make_optimizer("ipopt")->optimize(problem, spec);
  for (const auto* result : {&nlopt_result, &ipopt_result}) {
    INFO(result->backend << ": " << result->termination);
    REQUIRE(result->success);
    REQUIRE(result->constraint_names == std::vector<std::string>{"y1_min", "y2"});
    CHECK(value_of(problem, result->run, "y1") == Approx(3.5).epsilon(1e-6));
    CHECK(result->constraints[0].holds);
  }
  CHECK(ipopt_result.objective == Approx(nlopt_result.objective).epsilon(1e-6));
  CHECK(ipopt_result.design[0] == Approx(nlopt_result.design[0]).epsilon(1e-5));
  CHECK(nlopt_result.objective > kSellarMinimum);  // a tighter constraint costs objective
}

TEST_CASE("Specs that do not fit the model are rejected with the closest name",
          "[optimizers][errors]") {
  const Problem problem = make_sellar();
  const auto optimizer = make_optimizer("nlopt");
  OptimizationSpec spec = sellar_spec();
  SECTION("unknown objective") {
    spec.objective = "neg_ff";
    REQUIRE_THROWS_AS(optimizer->optimize(problem, spec), InputError);
    REQUIRE_THROWS_WITH(optimizer->optimize(problem, spec),
                        Catch::Contains("objective \"neg_ff\" is not a variable of the model") &&
                            Catch::Contains("did you mean \"neg_f\"?"));
  }
  SECTION("objective that is a parameter") {
    spec.objective = "z1";
    REQUIRE_THROWS_WITH(optimizer->optimize(problem, spec), Catch::Contains("must be an output"));
  }
  SECTION("unknown design variable") {
    spec.design_variables[0].name = "z11";
    REQUIRE_THROWS_WITH(
        optimizer->optimize(problem, spec),
        Catch::Contains("design variable \"z11\"") && Catch::Contains("did you mean \"z1\"?"));
  }
  SECTION("design variable that is an output") {
    spec.design_variables[0].name = "y1";
    REQUIRE_THROWS_WITH(optimizer->optimize(problem, spec),
                        Catch::Contains("y1 is an output of d1, not an input"));
  }
  SECTION("design variable twice") {
    spec.design_variables[1].name = "z1";
    REQUIRE_THROWS_WITH(optimizer->optimize(problem, spec), Catch::Contains("z1 is given twice"));
  }
  SECTION("bound outside the variable's range") {
    spec.design_variables[2].lower = -1.0;  // x1 >= 0
    REQUIRE_THROWS_WITH(optimizer->optimize(problem, spec),
                        Catch::Contains("the bound -1 is outside its allowed range [0, inf)"));
  }
  SECTION("initial value outside the bounds") {
    spec.design_variables[0].initial = 11.0;
    REQUIRE_THROWS_WITH(optimizer->optimize(problem, spec),
                        Catch::Contains("initial value 11 is outside its bounds [-10, 10]"));
  }
  SECTION("constraint without a finite end") {
    spec.constraints = {{.name = "free", .variable = "y2"}};
    REQUIRE_THROWS_WITH(optimizer->optimize(problem, spec),
                        Catch::Contains("needs a finite lower or upper bound"));
  }
  SECTION("unknown algorithm and backend") {
    spec.options.algorithm = "cobila";
    REQUIRE_THROWS_WITH(optimizer->optimize(problem, spec),
                        Catch::Contains("did you mean \"cobyla\"?"));
    REQUIRE_THROWS_WITH(make_optimizer("nlop"), Catch::Contains("did you mean \"nlopt\"?"));
  }
}
