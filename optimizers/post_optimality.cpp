#include "optimizers/post_optimality.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <span>

#include "optimizers/evaluator.hpp"

namespace tandem {

namespace {

// One column of the stationarity system grad f = A mu, mu >= 0: an active row (its gradient) or
// an active bound (+e_i for a lower bound, -e_i for an upper one).
struct Column {
  bool is_row = true;
  std::size_t index = 0;  // the row, or the design variable
  BoundEnd end = BoundEnd::lower;
};

// Non-negative least squares, min |A x - b| with x >= 0 (Lawson & Hanson, Solving Least Squares
// Problems, 1974, ch. 23, algorithm NNLS).
Eigen::VectorXd non_negative_least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const Eigen::Index k = a.cols();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(k);
  std::vector<bool> passive(static_cast<std::size_t>(k), false);
  const double tolerance = 1e-12 * std::max(1.0, a.norm() * b.norm());
  const auto solve_passive = [&] {
    std::vector<Eigen::Index> set;
    for (Eigen::Index j = 0; j < k; ++j)
      if (passive[static_cast<std::size_t>(j)]) set.push_back(j);
    Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(set.size()));
    for (std::size_t c = 0; c < set.size(); ++c)
      sub.col(static_cast<Eigen::Index>(c)) = a.col(set[c]);
    const Eigen::VectorXd z = sub.completeOrthogonalDecomposition().solve(b);
    Eigen::VectorXd s = Eigen::VectorXd::Zero(k);
    for (std::size_t c = 0; c < set.size(); ++c) s(set[c]) = z(static_cast<Eigen::Index>(c));
    return s;
  };
  for (Eigen::Index outer = 0; outer < 3 * k + 3; ++outer) {
    const Eigen::VectorXd w = a.transpose() * (b - a * x);
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < k; ++j) {
      if (!passive[static_cast<std::size_t>(j)] && w(j) > tolerance && (best < 0 || w(j) > w(best)))
        best = j;
    }
    if (best < 0) break;
    passive[static_cast<std::size_t>(best)] = true;
    for (Eigen::Index inner = 0; inner < 3 * k + 3; ++inner) {
      const Eigen::VectorXd s = solve_passive();
      double step = 1.0;
      bool feasible = true;
      for (Eigen::Index j = 0; j < k; ++j) {
        if (passive[static_cast<std::size_t>(j)] && s(j) <= 0.0) {
          feasible = false;
          step = std::min(step, x(j) / (x(j) - s(j)));
        }
      }
      if (feasible) {
        x = s;
        break;
      }
      x += step * (s - x);
      for (Eigen::Index j = 0; j < k; ++j) {
        if (passive[static_cast<std::size_t>(j)] && x(j) <= tolerance) {
          passive[static_cast<std::size_t>(j)] = false;
          x(j) = 0.0;
        }
      }
    }
  }
  return x;
}

double row_bound(const ConstraintResult& c, bool is_lower) { return is_lower ? c.lower : c.upper; }

double row_margin(const ConstraintResult& c, bool is_lower) {
  return is_lower ? c.value - c.lower : c.upper - c.value;
}

}  // namespace

const char* to_string(BoundEnd end) { return end == BoundEnd::lower ? "lower" : "upper"; }

std::string multiplier_unit(const std::string& objective_unit, const std::string& bound_unit) {
  const bool plain_objective = objective_unit.empty() || objective_unit == "-";
  const bool plain_bound = bound_unit.empty() || bound_unit == "-";
  if (plain_bound) return plain_objective ? "-" : objective_unit;
  return (plain_objective ? "1" : objective_unit) + " / " + bound_unit;
}

PostOptimality analyse_optimum(const Problem& problem, const OptimizationSpec& spec,
                               Evaluator& evaluator, const std::vector<double>& design,
                               const std::vector<ConstraintResult>& constraints,
                               const std::optional<BackendMultipliers>& backend) {
  PostOptimality post;
  post.objective_unit = problem.model->variable(spec.objective).spec.unit;
  const std::size_t n = evaluator.dimension(), m = evaluator.row_count();
  if (constraints.size() != evaluator.constraint_names().size()) {
    post.reason = "the optimum did not converge";
    return post;
  }

  // Gradients at the optimum (cached when the backend's last gradient was taken there).
  const std::size_t before = evaluator.evaluation_count();
  std::vector<double> gradient(n), jacobian(m * n);
  if (!evaluator.gradient(design, spec.options.finite_difference,
                          spec.options.finite_difference_step, gradient, jacobian,
                          EvaluationKind::sensitivity)) {
    post.convergences = evaluator.evaluation_count() - before;
    post.reason = "the gradients at the optimum could not be formed (a perturbed point failed)";
    return post;
  }
  post.convergences = evaluator.evaluation_count() - before;

  // The active set: rows on their bound (sized requirements and flags aside), variables on
  // theirs.
  std::vector<Column> columns;
  for (std::size_t r = 0; r < m; ++r) {
    const Evaluator::Row& row = evaluator.rows()[r];
    const ConstraintResult& c = constraints[row.constraint];
    if (c.active_by_sizing) {
      if (std::find(post.active_by_sizing.begin(), post.active_by_sizing.end(), c.name) ==
          post.active_by_sizing.end())
        post.active_by_sizing.push_back(c.name);
      continue;
    }
    const double bound = row_bound(c, row.is_lower);
    const double tolerance = std::max(evaluator.constraint_tolerance(),
                                      kActiveRowTolerance * std::max(1.0, std::abs(bound)));
    if (row_margin(c, row.is_lower) > tolerance) continue;
    const auto slope = std::span<const double>(jacobian).subspan(r * n, n);
    if (std::all_of(slope.begin(), slope.end(), [](double d) { return d == 0.0; })) {
      post.on_bound_but_flat.push_back(c.name);
      continue;
    }
    columns.push_back(
        {.is_row = true, .index = r, .end = row.is_lower ? BoundEnd::lower : BoundEnd::upper});
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double range = evaluator.upper()[i] - evaluator.lower()[i];
    if (design[i] - evaluator.lower()[i] <= kActiveBoundTolerance * range)
      columns.push_back({.is_row = false, .index = i, .end = BoundEnd::lower});
    else if (evaluator.upper()[i] - design[i] <= kActiveBoundTolerance * range)
      columns.push_back({.is_row = false, .index = i, .end = BoundEnd::upper});
  }

  const auto k = static_cast<Eigen::Index>(columns.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), k);
  for (Eigen::Index c = 0; c < k; ++c) {
    const Column& column = columns[static_cast<std::size_t>(c)];
    if (column.is_row) {
      for (std::size_t i = 0; i < n; ++i)
        a(static_cast<Eigen::Index>(i), c) = jacobian[column.index * n + i];
    } else {
      a(static_cast<Eigen::Index>(column.index), c) = column.end == BoundEnd::lower ? 1.0 : -1.0;
    }
  }
  const Eigen::Map<const Eigen::VectorXd> g(gradient.data(), static_cast<Eigen::Index>(n));

  // mu >= 0 in grad f = A mu (for the minimised objective).
  Eigen::VectorXd mu(k);
  if (backend) {
    post.method = "ipopt";
    for (Eigen::Index c = 0; c < k; ++c) {
      const Column& column = columns[static_cast<std::size_t>(c)];
      // Ipopt: grad f + J lambda - z_L + z_U = 0, so mu_row = -lambda, mu_bound = z.
      mu(c) = column.is_row                   ? -backend->rows[column.index]
              : column.end == BoundEnd::lower ? backend->lower_bounds[column.index]
                                              : backend->upper_bounds[column.index];
    }
  } else {
    post.method = "active_set_least_squares";
    mu = non_negative_least_squares(a, g);
  }
  const double g_norm = g.norm();
  post.stationarity_residual = g_norm > 0.0 ? (g - a * mu).norm() / g_norm : 0.0;

  // d objective / d bound: tightening a lower bound by d costs mu d, an upper bound -mu d; for a
  // maximised objective the sign turns.
  const double sense = spec.sense == Sense::maximize ? -1.0 : 1.0;
  for (Eigen::Index c = 0; c < k; ++c) {
    const Column& column = columns[static_cast<std::size_t>(c)];
    const double per_bound = sense * (column.end == BoundEnd::lower ? mu(c) : -mu(c));
    if (column.is_row) {
      const Evaluator::Row& row = evaluator.rows()[column.index];
      const ConstraintResult& r = constraints[row.constraint];
      post.constraints.push_back({.name = r.name,
                                  .end = column.end,
                                  .bound = row_bound(r, row.is_lower),
                                  .margin = row_margin(r, row.is_lower),
                                  .unit = r.unit,
                                  .multiplier = per_bound});
    } else {
      const DesignVariable& dv = spec.design_variables[column.index];
      post.bounds.push_back({.variable = dv.name,
                             .end = column.end,
                             .bound = column.end == BoundEnd::lower ? dv.lower : dv.upper,
                             .unit = problem.model->variable(dv.name).spec.unit,
                             .multiplier = per_bound});
    }
  }
  post.computed = true;
  return post;
}

}  // namespace tandem
