#pragma once

// The design-point evaluator every backend drives: it sets the design variables in a value
// vector, converges the model warm-started from the last accepted point, turns the result into
// the quantity to minimise and the constraint rows, and records every evaluation.
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "core/problem.hpp"
#include "optimizers/optimizer.hpp"

namespace tandem {

class Evaluator {
 public:
  // A converged design point as the backends see it.
  struct Point {
    bool accepted = false;
    // The objective to minimise: the objective, negated for maximisation. NaN when rejected.
    double minimized = std::numeric_limits<double>::quiet_NaN();
    // One row per finite end of every imposed constraint: the margin of that end
    // (value - lower, upper - value); >= 0 holds. Empty when rejected.
    std::vector<double> rows;
  };

  // Checks the spec against the model (InputError naming the item and the closest name) and
  // resolves every name to its index once. The first point starts from `start` (a value vector
  // of the problem with some inputs changed, as a study case has), or problem.start when empty.
  Evaluator(const Problem& problem, const OptimizationSpec& spec,
            std::span<const double> start = {});

  [[nodiscard]] std::size_t dimension() const { return design_slots_.size(); }
  [[nodiscard]] std::size_t row_count() const { return rows_.size(); }
  [[nodiscard]] std::span<const double> lower() const { return lower_; }
  [[nodiscard]] std::span<const double> upper() const { return upper_; }
  [[nodiscard]] std::span<const double> initial() const { return initial_; }
  // The backend's next run starts from `design` (a restart).
  void restart_from(std::span<const double> design) { initial_ = clamped(design); }
  [[nodiscard]] const std::vector<std::string>& constraint_names() const { return names_; }
  // "<constraint>.lower" / "<constraint>.upper" per row.
  [[nodiscard]] std::vector<std::string> row_names() const;
  [[nodiscard]] double constraint_tolerance() const { return constraint_tolerance_; }

  // Converges the design x, clamped into the bounds (Ipopt may step a little outside them),
  // warm-started from the last accepted point. The last point is kept: asking again for the same
  // x returns it without a new convergence.
  const Point& evaluate(std::span<const double> x);

  // Finite differences at x of the minimised objective and of every row (row-major,
  // row_count() x dimension()), every perturbed point warm-started from the converged x. A step
  // that would leave the bounds, or whose point is rejected, is taken on the other side (one
  // sided); false when x itself or both sides of a step are rejected. The last gradient is kept.
  // Perturbed points are logged as `kind`; sensitivity points (post-optimality, after the
  // backend) are outside the evaluation budget.
  bool gradient(std::span<const double> x, FiniteDifference scheme, double relative_step,
                std::span<double> objective_gradient, std::span<double> jacobian,
                EvaluationKind kind = EvaluationKind::gradient);

  // A row of the constraint set: one finite end of constraint `constraint` (an index into
  // constraint_names()).
  struct Row {
    std::size_t constraint;
    bool is_lower;
  };
  [[nodiscard]] const std::vector<Row>& rows() const { return rows_; }

  [[nodiscard]] std::size_t evaluation_count() const { return log_.size(); }
  // max_evaluations is a hard limit: once that many convergences have run, a new point is
  // rejected without running (and without a log entry), so no backend can overshoot it.
  [[nodiscard]] bool budget_spent() const { return log_.size() >= max_evaluations_; }
  // The design of the last point given to evaluate() (its result is kept: no new convergence).
  [[nodiscard]] const std::vector<double>& last_design() const { return last_x_; }
  [[nodiscard]] bool is_last(std::span<const double> x) const;
  [[nodiscard]] const std::vector<Evaluation>& log() const { return log_; }
  [[nodiscard]] std::vector<Evaluation> take_log() { return std::move(log_); }
  // The full result of the last point given to evaluate(), and every imposed constraint there
  // (empty when it did not converge).
  [[nodiscard]] const RunResult& last_run() const { return last_run_; }
  [[nodiscard]] const std::vector<ConstraintResult>& last_constraints() const {
    return last_constraints_;
  }

 private:
  // Converges at `design` (already clamped) from `warm`; records the evaluation.
  Point converge_at(std::span<const double> design, const std::vector<double>& warm,
                    EvaluationKind kind, RunResult* run_out,
                    std::vector<ConstraintResult>* constraints_out);
  [[nodiscard]] std::vector<ConstraintResult> constraints_at(const RunResult& run) const;
  [[nodiscard]] std::vector<double> clamped(std::span<const double> x) const;

  const Problem& problem_;
  Sense sense_;
  bool discipline_constraints_;
  double constraint_tolerance_;
  std::size_t max_evaluations_;
  std::vector<std::size_t> design_slots_;
  std::vector<double> lower_, upper_, initial_;
  std::size_t objective_slot_ = 0;
  struct Extra {
    ConstraintSpec spec;
    std::size_t slot;
    std::string unit;
    double lower;
    double upper;
  };
  std::vector<Extra> extras_;
  std::vector<std::string> names_;
  std::vector<Row> rows_;

  std::vector<double> warm_;  // values of the last accepted point (problem.start at first)
  std::vector<Evaluation> log_;
  bool has_last_ = false;
  std::vector<double> last_x_;
  Point last_point_;
  RunResult last_run_;
  std::vector<ConstraintResult> last_constraints_;
  bool has_gradient_ = false;
  std::vector<double> gradient_x_, objective_gradient_, jacobian_;
  bool gradient_ok_ = false;
};

}  // namespace tandem
