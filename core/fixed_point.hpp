#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/bounds.hpp"
#include "core/model.hpp"

namespace tandem {

// Options of the Gauss-Seidel fixed-point iteration on a model's coupling variables. The defaults
// are here; kSolverOptions below gives each option's config key, range and meaning.
struct FixedPointOptions {
  std::size_t max_iterations = 100;
  // Converged when every coupling variable changes by at most
  // absolute_tolerance + relative_tolerance * |value| in one iteration.
  double absolute_tolerance = 1e-10;
  double relative_tolerance = 1e-10;
  // Fixed relaxation factor (1 = plain Gauss-Seidel), the first factor with Aitken, or Anderson's
  // mixing factor.
  double relaxation = 1.0;
  bool aitken = false;
  // Aitken's factor is clamped to [aitken_min, aitken_max], as OpenMDAO's NonlinearBlockGS.
  double aitken_min = 0.1;
  double aitken_max = 2.0;
  // Anderson acceleration (core/anderson.hpp) over the differences of the last anderson_depth
  // passes, with `relaxation` as its mixing factor; an alternative to Aitken, not a companion.
  bool anderson = false;
  std::size_t anderson_depth = 5;
  // Stalled: the (relative) residual norm has not fallen below (1 - stall_tolerance) x its best
  // value for stall_limit consecutive iterations. 0 disables the test.
  std::size_t stall_limit = 20;
  double stall_tolerance = 1e-3;
  // Diverged: the residual norm exceeds divergence_factor x the first one.
  double divergence_factor = 1e8;

  // Empty when valid; otherwise what is wrong, naming the option: an option outside its range in
  // kSolverOptions, both tolerances 0, aitken_min above aitken_max, or aitken and anderson both
  // on.
  [[nodiscard]] std::string validate() const;
};

// One option of the "solver" config section, declared once: the reader (assemble_problem), the
// validation and the solver table of docs/config.md (a test compares it) follow from it. Its
// default is the member's value in FixedPointOptions{}; a whole-number option's range is in
// whole numbers, a boolean's is unused.
struct SolverOption {
  using Member = std::variant<std::size_t FixedPointOptions::*, double FixedPointOptions::*,
                              bool FixedPointOptions::*>;
  std::string_view name;  // the config key, also the member's name
  std::string_view unit;
  Bounds bounds;
  std::string_view description;  // the docs/config.md text (Markdown)
  Member member;

  // The option's value in `options` (a boolean as 0 or 1).
  [[nodiscard]] double value(const FixedPointOptions& options) const;
  [[nodiscard]] double default_value() const { return value(FixedPointOptions{}); }
  [[nodiscard]] bool is_boolean() const {
    return std::holds_alternative<bool FixedPointOptions::*>(member);
  }
};

// In the order they are read (the first bad key of a config is the one reported).
inline constexpr std::array kSolverOptions = {
    SolverOption{"max_iterations",
                 "-",
                 {.lower = 1.0, .upper = 100000.0},
                 "Gauss-Seidel passes at most",
                 &FixedPointOptions::max_iterations},
    SolverOption{"absolute_tolerance",
                 "-",
                 {.lower = 0.0},
                 "converged when every coupling variable changes by at most "
                 "`absolute_tolerance + relative_tolerance * abs(value)` in one pass (in the unit "
                 "of each variable)",
                 &FixedPointOptions::absolute_tolerance},
    SolverOption{"relative_tolerance",
                 "-",
                 {.lower = 0.0},
                 "see above; not both 0",
                 &FixedPointOptions::relative_tolerance},
    SolverOption{"relaxation",
                 "-",
                 {.lower = 0.0, .upper = 2.0, .lower_open = true},
                 "fixed relaxation factor (first factor with Aitken)",
                 &FixedPointOptions::relaxation},
    SolverOption{
        "aitken", "-", {}, "Aitken dynamic relaxation (Irons-Tuck)", &FixedPointOptions::aitken},
    SolverOption{"aitken_min",
                 "-",
                 {.lower = 0.0, .lower_open = true},
                 "lower clamp of the Aitken factor; at most `aitken_max`",
                 &FixedPointOptions::aitken_min},
    SolverOption{"aitken_max",
                 "-",
                 {.lower = 0.0, .lower_open = true},
                 "upper clamp of the Aitken factor",
                 &FixedPointOptions::aitken_max},
    SolverOption{"anderson",
                 "-",
                 {},
                 "Anderson acceleration (Walker and Ni 2011) with `relaxation` as its mixing "
                 "factor; not with `aitken`",
                 &FixedPointOptions::anderson},
    SolverOption{"anderson_depth",
                 "-",
                 {.lower = 1.0, .upper = 20.0},
                 "passes whose differences Anderson combines",
                 &FixedPointOptions::anderson_depth},
    SolverOption{"stall_limit",
                 "-",
                 {.lower = 0.0, .upper = 100000.0},
                 "passes without a (1 - `stall_tolerance`) fall of the residual before the run is "
                 "called stalled; 0 disables",
                 &FixedPointOptions::stall_limit},
    SolverOption{"stall_tolerance",
                 "-",
                 {.lower = 0.0, .upper = 0.999},
                 "see above",
                 &FixedPointOptions::stall_tolerance},
    SolverOption{"divergence_factor",
                 "-",
                 {.lower = 1.0, .lower_open = true},
                 "diverged when the residual exceeds this times the first one",
                 &FixedPointOptions::divergence_factor},
};

enum class SolveStatus {
  converged,
  max_iterations,
  stalled,
  diverged,
  non_finite,
  analysis_failed
};

[[nodiscard]] const char* to_string(SolveStatus status);

struct FixedPointResult {
  SolveStatus status = SolveStatus::max_iterations;
  std::size_t iterations = 0;
  // 2-norm of the relative change of the coupling variables in each iteration: each variable's
  // change over its starting magnitude (at least absolute_tolerance / relative_tolerance, or 1
  // when relative_tolerance is 0), so the figure is the same whatever units the variables have.
  std::vector<double> residual_history;
  // The coupling variable with the largest scaled change in the last iteration, its change, and
  // its producer; empty when the model has no coupling.
  std::string worst_variable;
  double worst_change = 0.0;
  std::string worst_component;
  // For analysis_failed: the component that threw and its message.
  std::string failed_component;
  std::string message;

  [[nodiscard]] bool converged() const { return status == SolveStatus::converged; }
};

// Iterates the model to a fixed point. `values` holds the parameters and the starting values of
// the coupling variables; on return it holds the last iterate (all outputs consistent with the
// coupling values of the last pass). Non-convergence is a status, never an exception; an
// AnalysisError inside a component becomes status analysis_failed.
[[nodiscard]] FixedPointResult solve_fixed_point(const Model& model, std::span<double> values,
                                                 const FixedPointOptions& options);

}  // namespace tandem
