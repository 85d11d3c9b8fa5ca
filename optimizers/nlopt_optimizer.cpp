// NLopt backend (NLopt 2.7 C++ API): derivative-free local algorithms. COBYLA takes the
// constraint rows as inequality constraints; BOBYQA and Nelder-Mead, which take bounds only, see
// them through a quadratic penalty whose weight grows per round until the constraints hold.
// A rejected design point (not converged) gets an objective worse than every accepted one so far
// and, for COBYLA, violated constraint rows: the algorithm steps away from it and never returns
// it as its best point.
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>

#include "core/config.hpp"
#include "core/text.hpp"
#include "optimizers/backends.hpp"
#include "optimizers/evaluator.hpp"

namespace tandem {

namespace {

struct AlgorithmEntry {
  const char* name;
  nlopt::algorithm id;
  bool takes_constraints;
};

constexpr AlgorithmEntry kAlgorithms[] = {
    {"cobyla", nlopt::LN_COBYLA, true},
    {"bobyqa", nlopt::LN_BOBYQA, false},
    {"nelder_mead", nlopt::LN_NELDERMEAD, false},
};

const AlgorithmEntry* find_algorithm(const std::string& name) {
  for (const auto& entry : kAlgorithms) {
    if (name == entry.name) return &entry;
  }
  return nullptr;
}

// What the callbacks share (NLopt passes a function pointer and a void*). An exception is stored
// here and NLopt is stopped with forced_stop; run() rethrows it after optimize() returns.
struct CallbackState {
  Evaluator& evaluator;
  bool penalty;
  double penalty_weight;
  std::exception_ptr error = nullptr;
  // The largest objective returned for an accepted point, and the largest |row| seen.
  double worst_objective = -std::numeric_limits<double>::infinity();
  double largest_row = 1.0;
  int round = 0;  // penalty round, from 0
};

// Objective seen by NLopt for an accepted point: the minimised objective, plus the penalty when
// the algorithm takes no constraints.
double objective_of(CallbackState& state, const Evaluator::Point& point) {
  double value = point.minimized;
  if (state.penalty) {
    for (const double row : point.rows)
      value += state.penalty_weight * std::pow(std::min(0.0, row), 2);
  }
  return value;
}

// A rejected point: worse than every accepted point so far by max(1, |worst|).
double rejected_objective(const CallbackState& state) {
  if (!std::isfinite(state.worst_objective)) return HUGE_VAL;
  return state.worst_objective + std::max(1.0, std::abs(state.worst_objective));
}

double objective_callback(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto& state = *static_cast<CallbackState*>(data);
  try {
    const Evaluator::Point& point = state.evaluator.evaluate({x, n});
    if (!point.accepted) return rejected_objective(state);
    const double value = objective_of(state, point);
    state.worst_objective = std::max(state.worst_objective, value);
    for (const double row : point.rows)
      state.largest_row = std::max(state.largest_row, std::abs(row));
    return value;
  } catch (...) {
    state.error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

// NLopt's inequality constraints are c(x) <= 0: c = -margin of each row. A rejected point
// violates every row by the largest |row| seen.
void constraint_callback(unsigned m, double* result, unsigned n, const double* x,
                         double* /*gradient*/, void* data) {
  auto& state = *static_cast<CallbackState*>(data);
  try {
    const Evaluator::Point& point = state.evaluator.evaluate({x, n});
    for (unsigned r = 0; r < m; ++r)
      result[r] = point.accepted ? -point.rows[r] : state.largest_row;
  } catch (...) {
    state.error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

std::string describe(nlopt::result result, std::size_t max_evaluations) {
  switch (result) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "the objective reached its stop value";
    case nlopt::FTOL_REACHED:
      return "the objective changed by less than f_relative_tolerance";
    case nlopt::XTOL_REACHED:
      return "the design variables changed by less than x_relative_tolerance";
    case nlopt::MAXEVAL_REACHED:
      return "max_evaluations (" + std::to_string(max_evaluations) + ") reached";
    case nlopt::MAXTIME_REACHED:
      return "the time limit was reached";
    default:
      return "NLopt result " + std::to_string(static_cast<int>(result));
  }
}

class NloptOptimizer final : public Optimizer {
 public:
  [[nodiscard]] std::string name() const override { return "nlopt"; }
  [[nodiscard]] std::string algorithm(const BackendOptions& options) const override {
    return options.algorithm;
  }

 private:
  [[nodiscard]] std::string check_options(const BackendOptions& options) const override {
    if (find_algorithm(options.algorithm) != nullptr) return {};
    std::vector<std::string> names;
    for (const auto& entry : kAlgorithms) names.emplace_back(entry.name);
    return "unknown NLopt algorithm \"" + options.algorithm + "\"" +
           did_you_mean(options.algorithm, names) + " (expected cobyla, bobyqa or nelder_mead)";
  }

  [[nodiscard]] bool restarts_when_stalled(const BackendOptions& options) const override {
    return find_algorithm(options.algorithm)->takes_constraints;
  }

  [[nodiscard]] BackendOutcome run(Evaluator& evaluator,
                                   const BackendOptions& options) const override {
    const AlgorithmEntry& entry = *find_algorithm(options.algorithm);
    CallbackState state{.evaluator = evaluator,
                        .penalty = !entry.takes_constraints && evaluator.row_count() > 0,
                        .penalty_weight = options.penalty_weight};
    BackendOutcome outcome;
    outcome.design.assign(evaluator.initial().begin(), evaluator.initial().end());
    if (!state.penalty) return run_once(entry, options, state, outcome.design);
    // Sequential quadratic penalty: an exterior penalty leaves the optimum of each round
    // infeasible by about (objective slope) / (2 weight), and one very large weight makes the
    // problem too stiff for BOBYQA / Nelder-Mead. So the weight grows tenfold per round, each
    // round starting from the last, until every row holds within constraint_tolerance.
    for (std::size_t round = 1;; ++round) {
      const BackendOutcome attempt = run_once(entry, options, state, outcome.design);
      outcome = attempt;
      const double violation = max_violation(evaluator.evaluate(outcome.design));
      outcome.termination = "penalty round " + std::to_string(round) + " (weight " +
                            format_number(state.penalty_weight) + "): " + attempt.termination;
      if (!attempt.converged || violation <= options.constraint_tolerance) break;
      if (round == kMaxPenaltyRounds) {
        outcome.termination += "; constraints still violated by " + format_number(violation) +
                               " after " + std::to_string(round) + " rounds";
        break;
      }
      state.penalty_weight *= kPenaltyGrowth;
      ++state.round;
    }
    return outcome;
  }

  static constexpr std::size_t kMaxPenaltyRounds = 12;
  static constexpr double kPenaltyGrowth = 10.0;
  static constexpr double kSmallestStep = 1e-8;  // fraction of the range

  // The largest violation of a row at a point (infinite when the point was rejected).
  static double max_violation(const Evaluator::Point& point) {
    if (!point.accepted) return std::numeric_limits<double>::infinity();
    double violation = 0.0;
    for (const double row : point.rows) violation = std::max(violation, -row);
    return violation;
  }

  // One NLopt run from `design` (updated in place) with what is left of the evaluation budget.
  static BackendOutcome run_once(const AlgorithmEntry& entry, const BackendOptions& options,
                                 CallbackState& state, std::vector<double>& design) {
    Evaluator& evaluator = state.evaluator;
    const std::size_t n = evaluator.dimension(), m = evaluator.row_count();
    BackendOutcome outcome;
    const std::size_t used = evaluator.evaluation_count();
    if (used >= options.max_evaluations) {
      outcome.design = design;
      outcome.termination = describe(nlopt::MAXEVAL_REACHED, options.max_evaluations);
      return outcome;
    }
    nlopt::opt opt(entry.id, static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(evaluator.lower().begin(), evaluator.lower().end()));
    opt.set_upper_bounds(std::vector<double>(evaluator.upper().begin(), evaluator.upper().end()));
    opt.set_min_objective(objective_callback, &state);
    if (entry.takes_constraints && m > 0) {
      opt.add_inequality_mconstraint(constraint_callback, &state,
                                     std::vector<double>(m, options.constraint_tolerance));
    }
    opt.set_xtol_rel(options.x_relative_tolerance);
    opt.set_ftol_rel(options.f_relative_tolerance);
    // NLopt's first call is the starting point, already converged (cached): not a new one. One
    // convergence is left for the final run of the design NLopt returns (its best, which need
    // not be its last).
    opt.set_maxeval(static_cast<int>(options.max_evaluations - used));
    // The first simplex / trust region: initial_step x the range of each variable, shrunk by
    // kPenaltyGrowth per penalty round (the penalised optimum moves by O(1 / weight) per round).
    std::vector<double> step(n);
    const double fraction =
        std::max(options.initial_step / std::pow(kPenaltyGrowth, state.round), kSmallestStep);
    for (std::size_t i = 0; i < n; ++i) {
      step[i] = fraction * (evaluator.upper()[i] - evaluator.lower()[i]);
    }
    opt.set_initial_step(step);
    const Evaluator::Point& start = evaluator.evaluate(design);
    state.worst_objective =
        start.accepted ? objective_of(state, start) : -std::numeric_limits<double>::infinity();

    double minimum = 0.0;
    try {
      const nlopt::result result = opt.optimize(design, minimum);
      outcome.converged = result != nlopt::MAXEVAL_REACHED && result != nlopt::MAXTIME_REACHED;
      outcome.termination = describe(result, options.max_evaluations);
    } catch (const nlopt::roundoff_limited&) {
      // NLopt's documentation: the point is still usable (often the optimum to rounding).
      outcome.converged = true;
      outcome.termination = "stopped by rounding errors (roundoff limited); the point is usable";
    } catch (const nlopt::forced_stop&) {
      if (state.error) std::rethrow_exception(state.error);
      outcome.termination = "forced stop";
    } catch (const std::runtime_error& error) {
      if (state.error) std::rethrow_exception(state.error);
      outcome.termination = std::string("NLopt failed: ") + error.what();
    }
    outcome.design = design;
    return outcome;
  }
};

}  // namespace

std::unique_ptr<Optimizer> make_nlopt_optimizer() { return std::make_unique<NloptOptimizer>(); }

}  // namespace tandem
