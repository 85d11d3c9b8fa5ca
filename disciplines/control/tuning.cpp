#include "disciplines/control/tuning.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tandem::control {

namespace {

constexpr double kViolationWeight = 1e3;
constexpr double kUnstableCost = 1e6;
// What an evaluation that failed (an exception, or a cost that is not finite) costs the tuner: a
// cost penalty above that of any unstable loop, not a margin.
constexpr double kFailedEvaluationCost = 1e12;

std::string format(double value) {
  std::ostringstream text;
  text.precision(4);
  text << value;
  return text.str();
}

double violation(double shortfall, double scale) {
  return std::max(0.0, shortfall) / std::max(std::abs(scale), 1.0);
}

using Analyse = std::function<LoopReport(const std::vector<double>&, bool)>;

struct Objective {
  const Analyse* analyse;
  const Requirements* requirements;
  nlopt_opt opt;
  std::vector<double> gains;
  int evaluations = 0;
  std::exception_ptr error;
};

// NLopt's C interface cannot carry an exception: it is stored, the run stopped, and rethrown.
double objective(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto* o = static_cast<Objective*>(data);
  ++o->evaluations;
  try {
    for (unsigned i = 0; i < n; ++i) o->gains[i] = std::pow(10.0, x[i]);
    const double cost = tuning_cost((*o->analyse)(o->gains, true), *o->requirements);
    return std::isfinite(cost) ? cost : kFailedEvaluationCost;
  } catch (...) {
    o->error = std::current_exception();
    nlopt_force_stop(o->opt);
    return kFailedEvaluationCost;
  }
}

// A setter that refuses its argument is a programming error here (the bounds and the budget are
// validated when the config is read): it throws with NLopt's status.
void check(nlopt_result status, const char* setter) {
  if (status < 0) {
    throw std::logic_error(std::string("controller tuning: NLopt ") + setter + " failed (" +
                           nlopt_result_to_string(status) + ")");
  }
}

}  // namespace

std::vector<std::string> unmet_requirements(const LoopReport& report,
                                            const Requirements& requirements) {
  if (!report.stable) {
    return {"closed-loop stability: the largest pole real part is " +
            format(report.max_real_part_per_s) + " 1/s (must be < 0)"};
  }
  std::vector<std::string> unmet;
  if (std::abs(report.worst_gain_margin_db) < requirements.min_gain_margin_db) {
    unmet.push_back("gain margin |" + format(report.worst_gain_margin_db) +
                    "| dB is below the minimum " + format(requirements.min_gain_margin_db) + " dB");
  }
  if (std::abs(report.worst_phase_margin_deg) < requirements.min_phase_margin_deg) {
    unmet.push_back("phase margin |" + format(report.worst_phase_margin_deg) +
                    "| deg is below the minimum " + format(requirements.min_phase_margin_deg) +
                    " deg");
  }
  if (report.step.overshoot_percent > requirements.max_overshoot_percent) {
    unmet.push_back("overshoot " + format(report.step.overshoot_percent) +
                    " % is above the maximum " + format(requirements.max_overshoot_percent) + " %");
  }
  if (report.disturbance_residual > requirements.max_disturbance_residual) {
    unmet.push_back("disturbance residual " + format(report.disturbance_residual) +
                    " is above the maximum " + format(requirements.max_disturbance_residual) +
                    " (too little integral action)");
  }
  if (report.min_damping < requirements.min_damping) {
    unmet.push_back("closed-loop damping ratio " + format(report.min_damping) +
                    " is below the minimum " + format(requirements.min_damping));
  }
  return unmet;
}

double tuning_cost(const LoopReport& report, const Requirements& requirements) {
  if (!report.stable) return kUnstableCost * (1.0 + report.max_real_part_per_s);
  const double penalty =
      violation(requirements.min_gain_margin_db - std::abs(report.worst_gain_margin_db),
                requirements.min_gain_margin_db) +
      violation(requirements.min_phase_margin_deg - std::abs(report.worst_phase_margin_deg),
                requirements.min_phase_margin_deg) +
      violation(report.step.overshoot_percent - requirements.max_overshoot_percent,
                requirements.max_overshoot_percent) +
      violation(requirements.min_damping - report.min_damping, 1.0) +
      violation(report.disturbance_residual - requirements.max_disturbance_residual, 1.0);
  return report.step.itae_s2 + kViolationWeight * penalty;
}

TuningResult tune_gains(const Analyse& analyse, std::vector<double> start,
                        const Requirements& requirements, const TuningSettings& settings) {
  const auto n = static_cast<unsigned>(start.size());
  const std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> opt(nlopt_create(NLOPT_LN_SBPLX, n),
                                                                   &nlopt_destroy);
  const double lower = std::log10(settings.min_gain), upper = std::log10(settings.max_gain);
  std::vector<double> x(n);
  for (unsigned i = 0; i < n; ++i) {
    x[i] = std::clamp(std::log10(std::max(start[i], settings.min_gain)), lower, upper);
  }
  Objective data{&analyse, &requirements, opt.get(), start, 0, nullptr};
  if (!opt) throw std::runtime_error("controller tuning: nlopt_create(NLOPT_LN_SBPLX) failed");
  check(nlopt_set_lower_bounds1(opt.get(), lower), "set_lower_bounds");
  check(nlopt_set_upper_bounds1(opt.get(), upper), "set_upper_bounds");
  check(nlopt_set_min_objective(opt.get(), objective, &data), "set_min_objective");
  check(nlopt_set_maxeval(opt.get(), settings.max_evaluations), "set_maxeval");
  check(nlopt_set_xtol_abs1(opt.get(), 1e-3), "set_xtol_abs");  // a thousandth of a decade
  check(nlopt_set_ftol_rel(opt.get(), 1e-6), "set_ftol_rel");
  check(nlopt_set_initial_step1(opt.get(), 0.25), "set_initial_step");
  double cost = 0.0;
  // Every other outcome (roundoff_limited, maxeval, forced_stop after a stored exception) leaves
  // the best point in x; invalid arguments or no memory leave none.
  const nlopt_result status = nlopt_optimize(opt.get(), x.data(), &cost);
  if (data.error) std::rethrow_exception(data.error);
  if (status == NLOPT_INVALID_ARGS || status == NLOPT_OUT_OF_MEMORY) {
    throw std::runtime_error(std::string("controller tuning: nlopt_optimize failed (") +
                             nlopt_result_to_string(status) + ")");
  }
  TuningResult result;
  result.evaluations = data.evaluations;
  for (unsigned i = 0; i < n; ++i) result.gains.push_back(std::pow(10.0, x[i]));
  return result;
}

}  // namespace tandem::control
