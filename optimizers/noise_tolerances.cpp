#include "optimizers/noise_tolerances.hpp"

#include <algorithm>
#include <cmath>

namespace tandem {

NoiseTolerances noise_tolerances(double model_noise, FiniteDifference scheme) {
  const double eps = model_noise;
  const bool central = scheme == FiniteDifference::central;
  const double step = central ? std::cbrt(eps) : std::sqrt(eps);
  return {.model_noise = eps,
          .finite_difference_step = std::clamp(step, kFiniteDifferenceStepRange.lower, 0.1),
          .gradient_error_estimate = central ? std::cbrt(eps * eps) : std::sqrt(eps),
          .f_relative_tolerance = eps,
          .x_relative_tolerance = std::cbrt(eps * eps),
          .optimality_tolerance = 10.0 * eps};
}

}  // namespace tandem
