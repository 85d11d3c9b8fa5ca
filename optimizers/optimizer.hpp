#pragma once

// Drivers that move design variables of a converged model: one Optimizer interface, one backend
// per .cpp (NLopt, Ipopt). The model is seen through core only (Problem, converge, RunResult);
// no backend header appears here.
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/bounds.hpp"
#include "core/constraint.hpp"
#include "core/problem.hpp"

namespace tandem {

// A parameter of the model (an input nobody produces, usually a numeric config value) moved by
// the optimiser within [lower, upper], in the variable's own unit.
struct DesignVariable {
  std::string name = {};
  double lower = 0.0;
  double upper = 0.0;
  double initial = 0.0;
};

// A requirement added by the optimisation on any scalar variable of the model:
// lower <= value <= upper (an infinite end is no limit).
struct OutputConstraint {
  std::string name = {};  // label in results and messages
  std::string variable = {};
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

inline constexpr Bounds kFiniteDifferenceStepRange{
    .lower = 1e-10, .upper = 1.0, .upper_open = true};

enum class Sense { minimize, maximize };
[[nodiscard]] const char* to_string(Sense sense);

enum class FiniteDifference { forward, central };
[[nodiscard]] const char* to_string(FiniteDifference scheme);

// Options of the backends; each says which backend reads it.
struct BackendOptions {
  // NLopt: "cobyla" (inequality constraints handled by the algorithm), "bobyqa" or "nelder_mead"
  // (constraints through a quadratic penalty). Ipopt has one algorithm; the field is ignored.
  std::string algorithm = "cobyla";
  // Both: the number of design-point convergences (finite-difference points included) after which
  // the backend is stopped. NLopt's maxeval; for Ipopt checked after every iteration.
  std::size_t max_evaluations = 500;
  // NLopt: relative change of the design variables / of the objective that ends the run.
  double x_relative_tolerance = 1e-6;
  double f_relative_tolerance = 1e-10;
  // Ipopt: convergence tolerance of the scaled KKT error ("tol").
  double optimality_tolerance = 1e-8;
  // Both: a constraint with margin >= -constraint_tolerance counts as holding (NLopt's constraint
  // tolerance, Ipopt's constr_viol_tol, and the feasibility test of every recorded point).
  double constraint_tolerance = 1e-6;
  // Ipopt: finite-difference step relative to max(1, |x_i|), and the scheme. At least
  // kFiniteDifferenceStepRange.lower: a smaller step measures round-off and solver noise (the
  // fixed-point tolerances are 1e-10 by default), not the slope, and stops Ipopt where it started.
  double finite_difference_step = 1e-6;
  FiniteDifference finite_difference = FiniteDifference::central;
  // Ipopt: pairs kept by the limited-memory (L-BFGS) Hessian approximation.
  std::size_t limited_memory_history = 6;
  // NLopt: the first step of each design variable, as a fraction of its range (upper - lower).
  double initial_step = 0.1;
  // NLopt bobyqa / nelder_mead: objective + weight * sum(min(0, margin)^2), the weight starting
  // here and growing tenfold per round (each round restarts from the last) until every margin
  // holds within constraint_tolerance, for at most 12 rounds; the initial step shrinks tenfold
  // per round.
  double penalty_weight = 10.0;
  // The model's noise eps (relative) the tolerances were derived from, 0 when none was
  // (optimizers/noise_tolerances.hpp); the options it set, in kBackendOptions order; and the
  // relative error of a finite-difference derivative at finite_difference_step.
  double model_noise = 0.0;
  std::vector<std::string> derived_from_noise = {};
  double gradient_error_estimate = 0.0;
};

struct OptimizationSpec {
  std::vector<DesignVariable> design_variables;
  std::string objective;
  Sense sense = Sense::minimize;
  std::vector<OutputConstraint> constraints;
  // Every constraint the disciplines declare is imposed too (value, lower, upper, margin).
  bool discipline_constraints = true;
  BackendOptions options;
};

// A point the backend asked for, a finite-difference point of a gradient, or a point of the
// post-optimality gradients at the optimum (after the backend, outside the budget).
enum class EvaluationKind { point, gradient, sensitivity };
[[nodiscard]] const char* to_string(EvaluationKind kind);

// One design-point convergence as the optimiser asked for it.
struct Evaluation {
  std::vector<double> design;
  EvaluationKind kind = EvaluationKind::point;
  SolveStatus status = SolveStatus::converged;
  std::size_t iterations = 0;
  // Why the point was rejected (failed component and message, or the solver status); empty when
  // it converged.
  std::string message;
  // The objective in its own sign (not negated for maximisation); NaN when rejected.
  double objective = std::numeric_limits<double>::quiet_NaN();
  // One margin per constraint (OptimizationResult::constraint_names); empty when rejected.
  std::vector<double> constraint_margins;
  bool feasible = false;

  [[nodiscard]] bool accepted() const {
    return status == SolveStatus::converged && message.empty();
  }
};

enum class BoundEnd { lower, upper };
[[nodiscard]] const char* to_string(BoundEnd end);

// An imposed constraint end that binds at the optimum.
struct ActiveConstraint {
  std::string name;
  BoundEnd end = BoundEnd::lower;
  double bound = 0.0;
  double margin = 0.0;
  std::string unit;         // the constraint's (and its bound's) unit
  double multiplier = 0.0;  // d objective / d bound
};

// A design variable on one of its bounds.
struct ActiveBound {
  std::string variable;
  BoundEnd end = BoundEnd::lower;
  double bound = 0.0;
  std::string unit;
  double multiplier = 0.0;  // d objective / d bound
};

// Post-optimality: what binds at the optimum and what relaxing it would buy. A multiplier is the
// sensitivity of the optimum's objective to the bound, in the objective's unit per the bound's
// unit: d objective* / d bound (the first-order KKT sensitivity, Nocedal & Wright, Numerical
// Optimization, 2nd ed., section 12.8). Tightening a bound that binds moves the objective the
// wrong way: a positive multiplier on a lower bound of a minimisation, for example.
struct PostOptimality {
  bool computed = false;
  std::string reason;  // why not, when not computed
  // "ipopt": the backend's own multipliers; "active_set_least_squares": the non-negative least-
  // squares solution of the stationarity condition over the active set, from finite-difference
  // gradients at the optimum.
  std::string method;
  std::string objective_unit;
  std::vector<ActiveConstraint> constraints;
  std::vector<ActiveBound> bounds;
  // Requirements that hold with a margin of 0 because a discipline sizes the part to them: an
  // equality by construction, not an optimisation constraint, so no multiplier.
  std::vector<std::string> active_by_sizing;
  // Requirements on their bound whose value does not change with the design variables (a
  // pass/fail flag such as gear.placement_feasible): they cannot bind locally, so no multiplier.
  std::vector<std::string> on_bound_but_flat;
  // |grad f - sum multiplier x grad active| / |grad f|: 0 at an exact KKT point; about the
  // finite-difference error at a converged optimum; large when the point is not stationary.
  double stationarity_residual = 0.0;
  std::size_t convergences = 0;  // spent on the gradients at the optimum (0 when cached)
};

// The backend's multipliers, when it has them (Ipopt), in Ipopt's convention for the minimised
// objective: grad f + sum_r lambda_r grad row_r - z_lower + z_upper = 0 at a KKT point, rows >= 0.
struct BackendMultipliers {
  std::vector<double> rows;
  std::vector<double> lower_bounds;
  std::vector<double> upper_bounds;
};

struct OptimizationResult {
  std::string backend;
  std::string algorithm;
  // The backend met its convergence criterion, and the optimum converged and holds every
  // constraint within constraint_tolerance.
  bool success = false;
  bool backend_converged = false;
  std::string termination;  // the backend's reason to stop, in words
  std::vector<double> design;
  double objective = std::numeric_limits<double>::quiet_NaN();
  double initial_objective = std::numeric_limits<double>::quiet_NaN();
  RunResult run;                              // the full converged result at the optimum
  std::vector<ConstraintResult> constraints;  // every imposed constraint at the optimum
  std::vector<std::string> constraint_names;  // the order of Evaluation::constraint_margins
  std::vector<Evaluation> evaluations;        // in the order they ran
  std::size_t rejected_evaluations = 0;
  // Restarts from a stalled stop (Optimizer::optimize), each recorded in `termination`.
  std::size_t restarts = 0;
  PostOptimality post_optimality;

  [[nodiscard]] bool optimum_converged() const { return run.solve.converged(); }
  [[nodiscard]] bool optimum_feasible() const;
};

class Evaluator;

// A converged stop whose stationarity residual (PostOptimality) exceeds this, or 100 times the
// finite-difference error when that is larger, is a stall: the backend is restarted from it, at
// most kMaxRestarts times. At a KKT point the residual is the gradient error (1e-6 or less).
inline constexpr double kStallResidual = 1e-3;
inline constexpr std::size_t kMaxRestarts = 3;

// What a backend hands back: where it stopped and why.
struct BackendOutcome {
  std::vector<double> design;
  bool converged = false;
  std::string termination;
  std::optional<BackendMultipliers> multipliers = std::nullopt;  // at `design`, when it has them
};

// An optimisation driver. optimize() checks the spec against the model, converges the initial
// design (a design that does not converge ends the run before the backend starts), runs the
// backend, and converges the design it returns once more for the full result. Each design point
// is a full convergence warm-started from the last converged point; a point that does not
// converge is recorded and steered away from, never accepted (each backend says how).
class Optimizer {
 public:
  virtual ~Optimizer() = default;
  Optimizer(const Optimizer&) = delete;
  Optimizer& operator=(const Optimizer&) = delete;

  [[nodiscard]] virtual std::string name() const = 0;
  // The algorithm the options select ("cobyla"; "ipopt" for Ipopt).
  [[nodiscard]] virtual std::string algorithm(const BackendOptions& options) const = 0;
  // Throws InputError for a spec that does not fit the model (unknown name, bad bounds, unknown
  // algorithm) and rethrows anything else a callback threw.
  // `start_values`: the value vector the first point starts from (problem.start when empty),
  // for a study case that changes inputs the optimisation does not move.
  [[nodiscard]] OptimizationResult optimize(const Problem& problem, const OptimizationSpec& spec,
                                            std::span<const double> start_values = {}) const;

 protected:
  Optimizer() = default;

 private:
  // Empty when the options suit this backend, otherwise what is wrong.
  [[nodiscard]] virtual std::string check_options(const BackendOptions& options) const = 0;
  [[nodiscard]] virtual BackendOutcome run(Evaluator& evaluator,
                                           const BackendOptions& options) const = 0;
  // Whether a stop that is not stationary is restarted (restart_stalled): for a backend that
  // handles the constraints itself; a penalty method's optimum is not a KKT point of the
  // constrained problem, and Ipopt checks its own KKT conditions.
  [[nodiscard]] virtual bool restarts_when_stalled(const BackendOptions& options) const = 0;
  // Restarts a backend that stalled (stopped where the point is not stationary) from where it
  // stopped; returns the number of restarts.
  std::size_t restart_stalled(const Problem& problem, const OptimizationSpec& spec,
                              Evaluator& evaluator, BackendOutcome& outcome) const;
};

// "nlopt" or "ipopt"; InputError naming the known backends otherwise.
[[nodiscard]] std::unique_ptr<Optimizer> make_optimizer(const std::string& backend);
[[nodiscard]] const std::vector<std::string>& optimizer_names();

}  // namespace tandem
