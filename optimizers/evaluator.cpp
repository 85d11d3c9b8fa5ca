#include "optimizers/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/errors.hpp"
#include "optimizers/spec_checks.hpp"

namespace tandem {

namespace {

void require(const std::string& problem) {
  if (!problem.empty()) throw InputError("", problem);
}

// Equal to rounding: NLopt's COBYLA rescales the variables internally, so its first call at the
// initial design differs from it in the last bits.
bool same(std::span<const double> a, const std::vector<double>& b) {
  constexpr double kRounding = 8.0 * std::numeric_limits<double>::epsilon();
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [&](double x, double y) {
           return std::abs(x - y) <= kRounding * std::max(std::abs(x), std::abs(y));
         });
}

std::string rejection_message(const RunResult& run) {
  const FixedPointResult& solve = run.solve;
  if (solve.status == SolveStatus::analysis_failed) return solve.message;
  std::string text = std::string("the design convergence ended ") + to_string(solve.status) +
                     " after " + std::to_string(solve.iterations) + " iteration" +
                     (solve.iterations == 1 ? "" : "s");
  if (!solve.worst_variable.empty()) text += " (slowest variable " + solve.worst_variable + ")";
  return text;
}

}  // namespace

Evaluator::Evaluator(const Problem& problem, const OptimizationSpec& spec,
                     std::span<const double> start)
    : problem_(problem),
      sense_(spec.sense),
      discipline_constraints_(spec.discipline_constraints),
      constraint_tolerance_(spec.options.constraint_tolerance),
      max_evaluations_(spec.options.max_evaluations) {
  const Model& model = *problem.model;
  require(check_backend_options(spec.options));
  if (spec.design_variables.empty()) {
    throw InputError("", "the optimisation has no design variable");
  }
  for (std::size_t i = 0; i < spec.design_variables.size(); ++i) {
    const DesignVariable& dv = spec.design_variables[i];
    require(check_design_variable_name(model, dv.name));
    require(check_design_variable_unique(spec.design_variables, i));
    require(check_design_variable_bounds(model, dv));
    design_slots_.push_back(model.variable(dv.name).start);
    lower_.push_back(dv.lower);
    upper_.push_back(dv.upper);
    initial_.push_back(dv.initial);
  }
  require(check_objective_name(model, spec.objective));
  objective_slot_ = model.variable(spec.objective).start;

  if (discipline_constraints_) {
    // The structure (which ends exist) from the start vector: a constant end is fixed, an end
    // that names a variable always exists (NaN there until the model has run).
    const auto structure = model.evaluate_constraints(problem.start);
    for (std::size_t c = 0; c < structure.size(); ++c) {
      names_.push_back(structure[c].name);
      if (structure[c].lower != -std::numeric_limits<double>::infinity())
        rows_.push_back({c, true});
      if (structure[c].upper != std::numeric_limits<double>::infinity())
        rows_.push_back({c, false});
    }
  }
  for (const OutputConstraint& oc : spec.constraints) {
    require(check_constraint_variable(model, oc.variable));
    require(check_constraint_bounds(oc));
    const VariableInfo& info = model.variable(oc.variable);
    const std::string name = oc.name.empty() ? oc.variable : oc.name;
    ConstraintSpec cs{
        .name = name, .variable = oc.variable, .description = "imposed by the optimisation"};
    if (std::isfinite(oc.lower)) cs.lower = limit(oc.lower);
    if (std::isfinite(oc.upper)) cs.upper = limit(oc.upper);
    const std::size_t c = names_.size();
    names_.push_back(name);
    if (std::isfinite(oc.lower)) rows_.push_back({c, true});
    if (std::isfinite(oc.upper)) rows_.push_back({c, false});
    extras_.push_back({std::move(cs), info.start, info.spec.unit, oc.lower, oc.upper});
  }
  if (!start.empty() && start.size() != problem.start.size()) {
    throw std::logic_error("Evaluator: the start vector does not fit the problem");
  }
  const std::span<const double> first = start.empty() ? std::span(problem.start) : start;
  warm_.assign(first.begin(), first.end());
}

std::vector<std::string> Evaluator::row_names() const {
  std::vector<std::string> names;
  for (const Row& row : rows_)
    names.push_back(names_[row.constraint] + (row.is_lower ? ".lower" : ".upper"));
  return names;
}

std::vector<double> Evaluator::clamped(std::span<const double> x) const {
  std::vector<double> design(x.begin(), x.end());
  for (std::size_t i = 0; i < design.size(); ++i)
    design[i] = std::clamp(design[i], lower_[i], upper_[i]);
  return design;
}

std::vector<ConstraintResult> Evaluator::constraints_at(const RunResult& run) const {
  std::vector<ConstraintResult> results;
  if (discipline_constraints_) results = run.constraints;
  for (const Extra& extra : extras_) {
    results.push_back(evaluate_constraint(extra.spec, extra.unit, run.values[extra.slot],
                                          extra.lower, extra.upper));
  }
  return results;
}

Evaluator::Point Evaluator::converge_at(std::span<const double> design,
                                        const std::vector<double>& warm, EvaluationKind kind,
                                        RunResult* run_out,
                                        std::vector<ConstraintResult>* constraints_out) {
  if (budget_spent() && kind != EvaluationKind::sensitivity) {
    if (run_out != nullptr) *run_out = RunResult{};
    if (constraints_out != nullptr) constraints_out->clear();
    return Point{};
  }
  std::vector<double> values = warm;
  for (std::size_t i = 0; i < design_slots_.size(); ++i) values[design_slots_[i]] = design[i];
  RunResult run = converge(problem_, std::move(values));

  Evaluation record;
  record.design.assign(design.begin(), design.end());
  record.kind = kind;
  record.status = run.solve.status;
  record.iterations = run.solve.iterations;
  Point point;
  std::vector<ConstraintResult> constraints;
  if (!run.solve.converged()) {
    record.message = rejection_message(run);
  } else {
    constraints = constraints_at(run);
    const double objective = run.values[objective_slot_];
    point.rows.reserve(rows_.size());
    for (const Row& row : rows_) {
      const ConstraintResult& c = constraints[row.constraint];
      point.rows.push_back(row.is_lower ? c.value - c.lower : c.upper - c.value);
    }
    const auto bad_row = std::find_if(point.rows.begin(), point.rows.end(),
                                      [](double r) { return !std::isfinite(r); });
    if (!std::isfinite(objective)) {
      record.message = "the objective is not finite at this point";
    } else if (bad_row != point.rows.end()) {
      const Row& row = rows_[static_cast<std::size_t>(bad_row - point.rows.begin())];
      record.message = "the constraint " + names_[row.constraint] + " is not finite at this point";
    } else {
      point.accepted = true;
      point.minimized = sense_ == Sense::maximize ? -objective : objective;
      record.objective = objective;
      record.feasible = true;
      for (const ConstraintResult& c : constraints) {
        record.constraint_margins.push_back(c.margin);
        if (!(c.margin >= -constraint_tolerance_)) record.feasible = false;
      }
    }
    if (!point.accepted) point.rows.clear();
  }
  log_.push_back(std::move(record));
  if (run_out != nullptr) *run_out = std::move(run);
  if (constraints_out != nullptr) *constraints_out = std::move(constraints);
  return point;
}

bool Evaluator::is_last(std::span<const double> x) const {
  return has_last_ && same(clamped(x), last_x_);
}

const Evaluator::Point& Evaluator::evaluate(std::span<const double> x) {
  const std::vector<double> design = clamped(x);
  if (has_last_ && same(design, last_x_)) return last_point_;
  last_point_ = converge_at(design, warm_, EvaluationKind::point, &last_run_, &last_constraints_);
  last_x_ = design;
  has_last_ = true;
  if (last_point_.accepted) warm_ = last_run_.values;
  return last_point_;
}

bool Evaluator::gradient(std::span<const double> x, FiniteDifference scheme, double relative_step,
                         std::span<double> objective_gradient, std::span<double> jacobian,
                         EvaluationKind kind) {
  const std::size_t n = dimension(), m = row_count();
  const std::vector<double> design = clamped(x);
  if (!(has_gradient_ && same(design, gradient_x_))) {
    const Point base = evaluate(design);
    gradient_x_ = design;
    has_gradient_ = true;
    objective_gradient_.assign(n, 0.0);
    jacobian_.assign(m * n, 0.0);
    gradient_ok_ = base.accepted;
    const std::vector<double> base_values = last_run_.values;
    for (std::size_t i = 0; i < n && gradient_ok_; ++i) {
      const double h = std::min(relative_step * std::max(1.0, std::abs(design[i])),
                                0.5 * (upper_[i] - lower_[i]));
      const auto side = [&](double sign) -> std::optional<Point> {
        const double xi = design[i] + sign * h;
        if (xi < lower_[i] || xi > upper_[i]) return std::nullopt;
        std::vector<double> perturbed = design;
        perturbed[i] = xi;
        Point p = converge_at(perturbed, base_values, kind, nullptr, nullptr);
        if (!p.accepted) return std::nullopt;
        return p;
      };
      std::optional<Point> plus = side(+1.0);
      std::optional<Point> minus;
      if (scheme == FiniteDifference::central || !plus) minus = side(-1.0);
      if (!plus && !minus) {
        gradient_ok_ = false;
        break;
      }
      // Central when both sides exist, else one sided against the base point.
      const Point& hi = plus ? *plus : base;
      const Point& lo = minus ? *minus : base;
      const double width = (plus ? h : 0.0) + (minus ? h : 0.0);
      objective_gradient_[i] = (hi.minimized - lo.minimized) / width;
      for (std::size_t r = 0; r < m; ++r) jacobian_[r * n + i] = (hi.rows[r] - lo.rows[r]) / width;
    }
  }
  std::copy(objective_gradient_.begin(), objective_gradient_.end(), objective_gradient.begin());
  std::copy(jacobian_.begin(), jacobian_.end(), jacobian.begin());
  return gradient_ok_;
}

}  // namespace tandem
