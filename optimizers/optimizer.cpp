#include "optimizers/optimizer.hpp"

#include <algorithm>
#include <cmath>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"
#include "optimizers/backends.hpp"
#include "optimizers/evaluator.hpp"

namespace tandem {

namespace {
// Relative objective difference above which an evaluated feasible point counts as better than
// the reported optimum (well above the fixed-point noise at the default tolerances).
constexpr double kBetterPointTolerance = 1e-4;
}  // namespace

const char* to_string(Sense sense) { return sense == Sense::minimize ? "minimize" : "maximize"; }

const char* to_string(FiniteDifference scheme) {
  return scheme == FiniteDifference::forward ? "forward" : "central";
}

const char* to_string(EvaluationKind kind) {
  return kind == EvaluationKind::point ? "point" : "gradient";
}

bool OptimizationResult::optimum_feasible() const {
  if (!optimum_converged() || constraints.size() != constraint_names.size()) return false;
  for (const auto& c : constraints) {
    if (!c.holds) return false;
  }
  return true;
}

OptimizationResult Optimizer::optimize(const Problem& problem, const OptimizationSpec& spec) const {
  if (const std::string problem_text = check_options(spec.options); !problem_text.empty()) {
    throw InputError("", problem_text);
  }
  Evaluator evaluator(problem, spec);
  OptimizationResult result;
  result.backend = name();
  result.algorithm = algorithm(spec.options);
  result.constraint_names = evaluator.constraint_names();

  const Evaluator::Point& start = evaluator.evaluate(evaluator.initial());
  BackendOutcome outcome;
  if (!start.accepted) {
    outcome.design.assign(evaluator.initial().begin(), evaluator.initial().end());
    outcome.termination = "the initial design was rejected, the backend did not run: " +
                          evaluator.log().back().message;
  } else if (evaluator.budget_spent()) {
    result.initial_objective = evaluator.log().back().objective;
    outcome.design.assign(evaluator.initial().begin(), evaluator.initial().end());
    outcome.termination = "max_evaluations (" + std::to_string(spec.options.max_evaluations) +
                          ") reached at the initial design; the backend did not run";
  } else {
    result.initial_objective = evaluator.log().back().objective;
    outcome = run(evaluator, spec.options);
  }
  // A backend that met the budget inside a step (Ipopt inside a gradient) reports a failed
  // evaluation; the reason is the budget.
  const std::string budget_text =
      "max_evaluations (" + std::to_string(spec.options.max_evaluations) + ") reached";
  if (evaluator.budget_spent() && outcome.termination.find(budget_text) == std::string::npos) {
    outcome.termination = budget_text + "; the backend said: " + outcome.termination;
    outcome.converged = false;
  }
  // The budget holds for the final convergence too: with none left, the result is the last
  // design converged rather than one more run.
  if (evaluator.budget_spent() && !evaluator.is_last(outcome.design)) {
    outcome.design = evaluator.last_design();
    outcome.converged = false;
    outcome.termination +=
        "; the evaluation budget is spent, so the result is the last design "
        "converged, not the backend's";
  }

  // The design the backend returns, converged once more (no new run when it was the last point).
  const Evaluator::Point& optimum = evaluator.evaluate(outcome.design);
  result.design.assign(outcome.design.begin(), outcome.design.end());
  for (std::size_t i = 0; i < result.design.size(); ++i) {
    result.design[i] = std::clamp(result.design[i], evaluator.lower()[i], evaluator.upper()[i]);
  }
  result.run = evaluator.last_run();
  result.constraints = evaluator.last_constraints();
  // A margin within the constraint tolerance counts as holding, as it did for the backend (a
  // constraint that is active at the optimum ends a rounding error either side of its bound).
  const auto tolerate = [&](ConstraintResult& c) {
    if (std::isfinite(c.value) && c.margin >= -evaluator.constraint_tolerance()) c.holds = true;
  };
  for (auto& c : result.constraints) tolerate(c);
  for (auto& c : result.run.constraints) tolerate(c);
  if (optimum.accepted) {
    result.objective = result.run.values[problem.model->variable(spec.objective).start];
  }
  result.backend_converged = outcome.converged;
  result.termination = outcome.termination;
  result.evaluations = evaluator.take_log();
  for (const auto& e : result.evaluations) {
    if (!e.accepted()) ++result.rejected_evaluations;
  }
  result.success = outcome.converged && optimum.accepted && result.optimum_feasible();
  // A backend can stop where it started (a step too small to see a slope, a penalty too steep to
  // move): success is only claimed for a design no worse than every feasible point evaluated.
  if (result.success) {
    const double scale = std::max(1.0, std::abs(result.objective));
    for (std::size_t k = 0; k < result.evaluations.size(); ++k) {
      const Evaluation& e = result.evaluations[k];
      if (!e.accepted() || !e.feasible) continue;
      const double gain = spec.sense == Sense::minimize ? result.objective - e.objective
                                                        : e.objective - result.objective;
      if (gain > kBetterPointTolerance * scale) {
        result.success = false;
        result.termination += "; no success claimed: evaluation " + std::to_string(k + 1) +
                              " was feasible with a better objective (" +
                              format_number(e.objective) + " against " +
                              format_number(result.objective) + ")";
        break;
      }
    }
  }
  return result;
}

const std::vector<std::string>& optimizer_names() {
  static const std::vector<std::string> names = {"nlopt", "ipopt"};
  return names;
}

std::unique_ptr<Optimizer> make_optimizer(const std::string& backend) {
  if (backend == "nlopt") return make_nlopt_optimizer();
  if (backend == "ipopt") return make_ipopt_optimizer();
  throw InputError("", "unknown optimisation backend \"" + backend + "\"" +
                           did_you_mean(backend, optimizer_names()) + " (expected nlopt or ipopt)");
}

}  // namespace tandem
