#include "core/fixed_point.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "core/anderson.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem {

double SolverOption::value(const FixedPointOptions& options) const {
  return std::visit([&](auto field) { return static_cast<double>(options.*field); }, member);
}

std::string FixedPointOptions::validate() const {
  for (const SolverOption& option : kSolverOptions) {
    const double value = option.value(*this);
    if (!option.bounds.contains(value)) {
      return std::string(option.name) + " = " + format_number(value) + " must be in " +
             option.bounds.describe();
    }
  }
  if (absolute_tolerance + relative_tolerance <= 0.0) {
    return "absolute_tolerance and relative_tolerance must be >= 0 and not both 0";
  }
  if (aitken_min > aitken_max) return "aitken_min must be > 0 and <= aitken_max";
  if (aitken && anderson) return "aitken and anderson are alternatives: set one of them to false";
  return {};
}

const char* to_string(SolveStatus status) {
  // In SolveStatus order.
  static constexpr std::array<const char*, 6> kNames = {
      "converged", "max_iterations", "stalled", "diverged", "non_finite", "analysis_failed"};
  return kNames.at(static_cast<std::size_t>(status));
}

namespace {

// The coupling variables as one flat list of scalar slots in the value vector.
std::vector<std::size_t> coupling_slots(const Model& model) {
  std::vector<std::size_t> slots;
  for (const std::size_t v : model.coupling()) {
    const VariableInfo& info = model.variables()[v];
    for (std::size_t k = 0; k < info.spec.size; ++k) slots.push_back(info.start + k);
  }
  return slots;
}

std::size_t owner_of(const Model& model, std::size_t slot) {
  for (const std::size_t v : model.coupling()) {
    const VariableInfo& info = model.variables()[v];
    if (slot >= info.start && slot < info.start + info.spec.size) return v;
  }
  return model.coupling().front();
}

}  // namespace

FixedPointResult solve_fixed_point(const Model& model, std::span<double> values,
                                   const FixedPointOptions& options) {
  FixedPointResult result;
  const std::vector<std::size_t> slots = coupling_slots(model);
  const std::size_t n = slots.size();
  std::vector<double> x(n), change(n), residual(n), previous_residual(n);
  // The scale of each slot's residual: its starting magnitude, floored.
  const double floor = options.relative_tolerance > 0.0
                           ? options.absolute_tolerance / options.relative_tolerance
                           : 1.0;
  std::vector<double> reference(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double start = std::abs(values[slots[i]]);
    reference[i] = std::isfinite(start) ? std::max(start, floor) : floor;
  }
  double omega = options.relaxation;
  double best_norm = std::numeric_limits<double>::infinity();
  std::size_t iterations_without_progress = 0;
  PassMemo memo(model);
  std::optional<AndersonMixing> anderson;
  std::vector<double> scaled_x, next;
  if (options.anderson) {
    anderson.emplace(n, options.anderson_depth);
    scaled_x.resize(n);
    next.resize(n);
  }

  for (std::size_t iteration = 1; iteration <= options.max_iterations; ++iteration) {
    for (std::size_t i = 0; i < n; ++i) x[i] = values[slots[i]];
    try {
      model.run(values, memo);
    } catch (const AnalysisError& error) {
      result.status = SolveStatus::analysis_failed;
      result.iterations = iteration;
      result.failed_component = error.component();
      result.message = error.what();
      return result;
    }
    result.iterations = iteration;

    // The residual of each slot is its change relative to the slot's starting magnitude (floored
    // at absolute_tolerance / relative_tolerance, so that a variable starting at zero is measured
    // absolutely): the norm, the stall and divergence tests and Aitken's factor then do not depend
    // on units, and a run-away variable still grows its residual. A slot converges when its
    // |change| <= absolute_tolerance + relative_tolerance |value|.
    double norm_squared = 0.0;
    double worst_scaled = -1.0;
    std::size_t worst_slot = 0;
    bool finite = true;
    for (std::size_t i = 0; i < n; ++i) {
      change[i] = values[slots[i]] - x[i];
      finite = finite && std::isfinite(change[i]);
      const double tolerance =
          options.absolute_tolerance + options.relative_tolerance * std::abs(values[slots[i]]);
      const double scaled = std::abs(change[i]) / tolerance;
      residual[i] = change[i] / reference[i];
      norm_squared += residual[i] * residual[i];
      if (scaled > worst_scaled) {
        worst_scaled = scaled;
        worst_slot = i;
      }
    }
    const double norm = std::sqrt(norm_squared);
    result.residual_history.push_back(norm);
    if (n > 0) {
      const VariableInfo& worst = model.variables()[owner_of(model, slots[worst_slot])];
      result.worst_variable = worst.spec.name;
      result.worst_change = change[worst_slot];
      result.worst_component = model.components()[*worst.producer]->name();
    }
    if (!finite) {
      result.status = SolveStatus::non_finite;
      return result;
    }
    // No coupling: one pass is the exact solution. Otherwise converged when every change is
    // within tolerance; the last pass then left all outputs consistent with x + residual.
    if (n == 0 || worst_scaled <= 1.0) {
      result.status = SolveStatus::converged;
      return result;
    }
    if (norm > options.divergence_factor * result.residual_history.front()) {
      result.status = SolveStatus::diverged;
      return result;
    }
    if (norm < (1.0 - options.stall_tolerance) * best_norm) {
      best_norm = norm;
      iterations_without_progress = 0;
    } else if (options.stall_limit > 0 && ++iterations_without_progress >= options.stall_limit) {
      result.status = SolveStatus::stalled;
      return result;
    }

    if (anderson) {
      // Anderson on the slots scaled as their residual is.
      for (std::size_t i = 0; i < n; ++i) scaled_x[i] = x[i] / reference[i];
      anderson->step(scaled_x, residual, omega, next);
      for (std::size_t i = 0; i < n; ++i) values[slots[i]] = next[i] * reference[i];
      continue;
    }
    // Aitken's dynamic relaxation (Irons-Tuck form):
    // omega_k = -omega_{k-1} r_{k-1}.(r_k - r_{k-1}) / |r_k - r_{k-1}|^2.
    if (options.aitken && iteration > 1) {
      double dot = 0.0, diff_squared = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double diff = residual[i] - previous_residual[i];
        dot += previous_residual[i] * diff;
        diff_squared += diff * diff;
      }
      if (diff_squared > 0.0) {
        omega = std::clamp(-omega * dot / diff_squared, options.aitken_min, options.aitken_max);
      }
    }
    for (std::size_t i = 0; i < n; ++i) values[slots[i]] = x[i] + omega * change[i];
    previous_residual = residual;
  }
  result.status = SolveStatus::max_iterations;
  return result;
}

}  // namespace tandem
