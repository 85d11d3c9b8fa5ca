#include "optimizers/optimizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"
#include "optimizers/backends.hpp"
#include "optimizers/evaluator.hpp"
#include "optimizers/post_optimality.hpp"

namespace tandem {

namespace {
// Relative objective difference above which an evaluated feasible point counts as better than
// the reported optimum (well above the fixed-point noise at the default tolerances).
constexpr double kBetterPointTolerance = 1e-4;
}  // namespace

// A backend that stops on a small step where the point is not stationary has stalled (COBYLA
// creeping along a curved constraint boundary with a shrunken trust region): restart it from
// there with a fresh first step, while each restart gains and the budget allows.
std::size_t Optimizer::restart_stalled(const Problem& problem, const OptimizationSpec& spec,
                                       Evaluator& evaluator, BackendOutcome& outcome) const {
  const std::size_t n = evaluator.dimension();
  const double threshold = std::max(kStallResidual, 100.0 * spec.options.gradient_error_estimate);
  std::size_t restarts = 0;
  if (!restarts_when_stalled(spec.options)) return 0;
  for (; restarts < kMaxRestarts && outcome.converged; ++restarts) {
    // The check's 2n gradient points and at least as many for the restart must fit the budget.
    if (evaluator.evaluation_count() + 4 * n + 2 > spec.options.max_evaluations) break;
    const Evaluator::Point point = evaluator.evaluate(outcome.design);
    if (!point.accepted) break;
    const PostOptimality check = analyse_optimum(problem, spec, evaluator, outcome.design,
                                                 evaluator.last_constraints(), outcome.multipliers);
    if (!check.computed || check.stationarity_residual <= threshold) break;
    evaluator.restart_from(outcome.design);
    // One convergence is kept back, to return to this design when the restart does not gain.
    BackendOptions options = spec.options;
    options.max_evaluations -= 1;
    BackendOutcome again = run(evaluator, options);
    const Evaluator::Point end = evaluator.evaluate(again.design);
    const std::string why = "; restarted from the returned design, whose stationarity residual " +
                            format_number(check.stationarity_residual) + " showed a stall";
    if (!again.converged || !end.accepted || end.minimized > point.minimized) {
      outcome.termination +=
          why + ", without gain (" + again.termination + "): the design before the restart is kept";
      (void)evaluator.evaluate(outcome.design);
      ++restarts;
      break;
    }
    again.termination = outcome.termination + why + "; then: " + again.termination;
    outcome = std::move(again);
  }
  return restarts;
}

const char* to_string(Sense sense) { return sense == Sense::minimize ? "minimize" : "maximize"; }

const char* to_string(FiniteDifference scheme) {
  return scheme == FiniteDifference::forward ? "forward" : "central";
}

const char* to_string(EvaluationKind kind) {
  // In the order of the enumerators.
  static constexpr std::array<const char*, 3> kNames = {"point", "gradient", "sensitivity"};
  return kNames.at(static_cast<std::size_t>(kind));
}

bool OptimizationResult::optimum_feasible() const {
  if (!optimum_converged() || constraints.size() != constraint_names.size()) return false;
  for (const auto& c : constraints) {
    if (!c.holds) return false;
  }
  return true;
}

OptimizationResult Optimizer::optimize(const Problem& problem, const OptimizationSpec& spec,
                                       std::span<const double> start_values) const {
  if (const std::string problem_text = check_options(spec.options); !problem_text.empty()) {
    throw InputError("", problem_text);
  }
  Evaluator evaluator(problem, spec, start_values);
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
    result.restarts = restart_stalled(problem, spec, evaluator, outcome);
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
  // What binds at the optimum: only at an optimum the backend converged to (its multipliers mean
  // nothing elsewhere). Its gradients are not the backend's evaluations: the log above ends
  // before them.
  if (!outcome.converged) {
    result.post_optimality.reason = "the backend did not converge: no optimum to analyse";
  } else if (!optimum.accepted) {
    result.post_optimality.reason = "the returned design did not converge";
  } else {
    result.post_optimality = analyse_optimum(problem, spec, evaluator, result.design,
                                             result.constraints, outcome.multipliers);
  }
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
