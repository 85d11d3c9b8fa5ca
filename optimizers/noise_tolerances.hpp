#pragma once

#include "optimizers/optimizer.hpp"

// The optimiser's tolerances from the model's noise (issue 22): a converged design is known to
// the fixed-point tolerance eps (relative), so an objective or a margin is too, and no
// tolerance below that, nor a finite-difference step that divides it by a tiny h, measures the
// model rather than its convergence. The rules are textbook (Gill, Murray and Wright, Practical
// Optimization, 8.6): for noise eps the step that balances noise and truncation is eps^(1/2)
// forward and eps^(1/3) central, and the derivative is then known to about eps^(1/2) and
// eps^(2/3) relative.
namespace tandem {

struct NoiseTolerances {
  double model_noise;              // eps: the solver's relative (or absolute) tolerance
  double finite_difference_step;   // eps^(1/3) central, eps^(1/2) forward
  double gradient_error_estimate;  // eps^(2/3) central, eps^(1/2) forward, relative
  double f_relative_tolerance;     // eps: a smaller change of the objective is noise
  double x_relative_tolerance;     // eps^(2/3): the design is located no better than the slope
  double optimality_tolerance;     // 10 eps: Ipopt's scaled KKT error
};

// Requires eps > 0. The step is kept inside kFiniteDifferenceStepRange.
[[nodiscard]] NoiseTolerances noise_tolerances(double model_noise, FiniteDifference scheme);

}  // namespace tandem
