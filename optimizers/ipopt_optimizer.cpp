// Ipopt backend (Ipopt 3.11): interior-point NLP with finite-difference gradients of the objective
// and of every constraint row (the model has no derivatives) and the limited-memory (L-BFGS)
// Hessian approximation. A rejected design point (not converged) makes the callback return
// false: in the line search Ipopt then cuts the step back towards the last accepted iterate; a
// gradient that cannot be formed on either side of a step also returns false, which ends the run
// with Ipopt's evaluation-error status (reported, never accepted).
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "optimizers/backends.hpp"
#include "optimizers/evaluator.hpp"

namespace tandem {

namespace {

using Ipopt::Index;
using Ipopt::Number;

std::string describe(Ipopt::SolverReturn status) {
  switch (status) {
    case Ipopt::SUCCESS:
      return "optimal solution found (tolerance met)";
    case Ipopt::MAXITER_EXCEEDED:
      return "maximum number of Ipopt iterations exceeded";
    case Ipopt::CPUTIME_EXCEEDED:
      return "CPU time limit exceeded";
    case Ipopt::STOP_AT_TINY_STEP:
      return "search direction became too small";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return "solved to the acceptable level";
    case Ipopt::LOCAL_INFEASIBILITY:
      return "converged to a locally infeasible point";
    case Ipopt::USER_REQUESTED_STOP:
      return "stopped by the driver";
    case Ipopt::FEASIBLE_POINT_FOUND:
      return "feasible point found";
    case Ipopt::DIVERGING_ITERATES:
      return "iterates diverging";
    case Ipopt::RESTORATION_FAILURE:
      return "restoration phase failed";
    case Ipopt::ERROR_IN_STEP_COMPUTATION:
      return "error in step computation";
    case Ipopt::INVALID_NUMBER_DETECTED:
      return "a design point or its gradient could not be evaluated (invalid number)";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM:
      return "too few degrees of freedom";
    case Ipopt::INVALID_OPTION:
      return "invalid option";
    case Ipopt::OUT_OF_MEMORY:
      return "out of memory";
    case Ipopt::INTERNAL_ERROR:
      return "internal error";
    case Ipopt::UNASSIGNED:
      return "no status";
  }
  return "unknown Ipopt status";
}

// The design problem as Ipopt's TNLP: n design variables with bounds, one constraint row per
// finite constraint end (margin in [0, inf)), dense finite-difference Jacobian.
class DesignNlp final : public Ipopt::TNLP {
 public:
  DesignNlp(Evaluator& evaluator, const BackendOptions& options)
      : evaluator_(evaluator),
        options_(options),
        n_(evaluator.dimension()),
        m_(evaluator.row_count()),
        gradient_(n_),
        jacobian_(n_ * m_),
        design_(evaluator.initial().begin(), evaluator.initial().end()) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = static_cast<Index>(n_);
    m = static_cast<Index>(m_);
    nnz_jac_g = static_cast<Index>(n_ * m_);
    nnz_h_lag = 0;  // limited-memory Hessian
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index /*n*/, Number* x_l, Number* x_u, Index /*m*/, Number* g_l,
                       Number* g_u) override {
    std::copy(evaluator_.lower().begin(), evaluator_.lower().end(), x_l);
    std::copy(evaluator_.upper().begin(), evaluator_.upper().end(), x_u);
    std::fill(g_l, g_l + m_, 0.0);
    std::fill(g_u, g_u + m_, 2e19);  // above nlp_upper_bound_inf: no upper end
    return true;
  }

  bool get_starting_point(Index /*n*/, bool init_x, Number* x, bool init_z, Number* /*z_L*/,
                          Number* /*z_U*/, Index /*m*/, bool init_lambda,
                          Number* /*lambda*/) override {
    if (init_z || init_lambda) return false;  // no multipliers to give (no warm_start_init_point)
    if (init_x) std::copy(evaluator_.initial().begin(), evaluator_.initial().end(), x);
    return true;
  }

  bool eval_f(Index /*n*/, const Number* x, bool /*new_x*/, Number& obj_value) override {
    return guarded([&] {
      const Evaluator::Point& point = evaluator_.evaluate({x, n_});
      if (point.accepted) obj_value = point.minimized;
      return point.accepted;
    });
  }

  bool eval_grad_f(Index /*n*/, const Number* x, bool /*new_x*/, Number* grad_f) override {
    return guarded([&] {
      if (!fill_gradient(x)) return false;
      std::copy(gradient_.begin(), gradient_.end(), grad_f);
      return true;
    });
  }

  bool eval_g(Index /*n*/, const Number* x, bool /*new_x*/, Index /*m*/, Number* g) override {
    return guarded([&] {
      const Evaluator::Point& point = evaluator_.evaluate({x, n_});
      if (point.accepted) std::copy(point.rows.begin(), point.rows.end(), g);
      return point.accepted;
    });
  }

  bool eval_jac_g(Index /*n*/, const Number* x, bool /*new_x*/, Index /*m*/, Index /*nele_jac*/,
                  Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {  // structure: dense, row-major
      for (std::size_t r = 0; r < m_; ++r) {
        for (std::size_t i = 0; i < n_; ++i) {
          iRow[r * n_ + i] = static_cast<Index>(r);
          jCol[r * n_ + i] = static_cast<Index>(i);
        }
      }
      return true;
    }
    return guarded([&] {
      if (!fill_gradient(x)) return false;
      std::copy(jacobian_.begin(), jacobian_.end(), values);
      return true;
    });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode /*mode*/, Index iter, Number /*obj_value*/,
                             Number /*inf_pr*/, Number /*inf_du*/, Number /*mu*/, Number /*d_norm*/,
                             Number /*regularization_size*/, Number /*alpha_du*/,
                             Number /*alpha_pr*/, Index /*ls_trials*/,
                             const Ipopt::IpoptData* /*ip_data*/,
                             Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    iterations_ = static_cast<std::size_t>(iter);
    if (error_) return false;
    if (evaluator_.evaluation_count() >= options_.max_evaluations) {
      budget_exhausted_ = true;
      return false;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index /*n*/, const Number* x,
                         const Number* z_L, const Number* z_U, Index /*m*/, const Number* /*g*/,
                         const Number* lambda, Number /*obj_value*/,
                         const Ipopt::IpoptData* /*ip_data*/,
                         Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    status_ = status;
    finalized_ = true;
    design_.assign(x, x + n_);
    if (lambda != nullptr && z_L != nullptr && z_U != nullptr) {
      multipliers_ = BackendMultipliers{.rows = {lambda, lambda + m_},
                                        .lower_bounds = {z_L, z_L + n_},
                                        .upper_bounds = {z_U, z_U + n_}};
    }
  }

  [[nodiscard]] BackendOutcome outcome(Ipopt::ApplicationReturnStatus application_status) const {
    BackendOutcome outcome;
    outcome.design = design_;
    outcome.converged =
        finalized_ && (status_ == Ipopt::SUCCESS || status_ == Ipopt::STOP_AT_ACCEPTABLE_POINT);
    // Ipopt's multipliers describe its optimum only when it found one.
    if (outcome.converged) outcome.multipliers = multipliers_;
    if (budget_exhausted_) {
      outcome.termination = "max_evaluations (" + std::to_string(options_.max_evaluations) +
                            ") reached after " + std::to_string(iterations_) + " Ipopt iterations";
    } else {
      outcome.termination = finalized_
                                ? describe(status_)
                                : "Ipopt stopped without a solution (application status " +
                                      std::to_string(static_cast<int>(application_status)) + ")";
      outcome.termination += " after " + std::to_string(iterations_) + " Ipopt iterations";
    }
    return outcome;
  }
  [[nodiscard]] const std::exception_ptr& error() const { return error_; }

 private:
  // Ipopt swallows exceptions thrown in callbacks: keep the first one, stop the run (false here,
  // false from intermediate_callback), rethrow it after OptimizeTNLP.
  template <class F>
  bool guarded(F&& body) {
    if (error_) return false;
    try {
      return body();
    } catch (...) {
      error_ = std::current_exception();
      return false;
    }
  }

  bool fill_gradient(const Number* x) {
    return evaluator_.gradient({x, n_}, options_.finite_difference, options_.finite_difference_step,
                               gradient_, jacobian_);
  }

  Evaluator& evaluator_;
  const BackendOptions& options_;
  std::size_t n_, m_;
  std::vector<double> gradient_, jacobian_;
  std::vector<double> design_;
  std::optional<BackendMultipliers> multipliers_;
  std::exception_ptr error_ = nullptr;
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  bool finalized_ = false;
  bool budget_exhausted_ = false;
  std::size_t iterations_ = 0;
};

void set(Ipopt::IpoptApplication& app, const std::string& tag, const std::string& value) {
  if (!app.Options()->SetStringValue(tag, value)) {
    throw std::logic_error("Ipopt rejected the option " + tag + " = " + value);
  }
}
void set(Ipopt::IpoptApplication& app, const std::string& tag, double value) {
  if (!app.Options()->SetNumericValue(tag, value)) {
    throw std::logic_error("Ipopt rejected the option " + tag + " = " + std::to_string(value));
  }
}
void set(Ipopt::IpoptApplication& app, const std::string& tag, Index value) {
  if (!app.Options()->SetIntegerValue(tag, value)) {
    throw std::logic_error("Ipopt rejected the option " + tag + " = " + std::to_string(value));
  }
}

std::mutex& solve_mutex() {
  static std::mutex mutex;
  return mutex;
}

class IpoptOptimizer final : public Optimizer {
 public:
  [[nodiscard]] std::string name() const override { return "ipopt"; }
  [[nodiscard]] std::string algorithm(const BackendOptions& /*options*/) const override {
    return "ipopt";
  }

 private:
  [[nodiscard]] std::string check_options(const BackendOptions& /*options*/) const override {
    return {};
  }
  [[nodiscard]] bool restarts_when_stalled(const BackendOptions& /*options*/) const override {
    return false;
  }

  [[nodiscard]] BackendOutcome run(Evaluator& evaluator,
                                   const BackendOptions& options) const override {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    set(*app, "sb", "yes");  // no banner
    set(*app, "print_level", Index{0});
    set(*app, "hessian_approximation", "limited-memory");
    set(*app, "limited_memory_max_history",
        static_cast<Index>(std::min<std::size_t>(options.limited_memory_history, 1000)));
    set(*app, "tol", options.optimality_tolerance);
    set(*app, "constr_viol_tol", options.constraint_tolerance);
    set(*app, "max_iter",
        static_cast<Index>(std::min<std::size_t>(options.max_evaluations, 1000000)));
    if (const auto status = app->Initialize(""); status != Ipopt::Solve_Succeeded) {
      throw std::runtime_error("Ipopt failed to initialise (status " +
                               std::to_string(static_cast<int>(status)) + ")");
    }
    Ipopt::SmartPtr<DesignNlp> nlp = new DesignNlp(evaluator, options);
    // Debian's Ipopt solves with the sequential MUMPS, whose stand-in MPI layer keeps global
    // state: one solve at a time per process (threads of a study of optimisations queue here).
    const std::lock_guard lock(solve_mutex());
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
    if (nlp->error()) std::rethrow_exception(nlp->error());
    return nlp->outcome(status);
  }
};

}  // namespace

std::unique_ptr<Optimizer> make_ipopt_optimizer() { return std::make_unique<IpoptOptimizer>(); }

}  // namespace tandem
