// The optimiser's tolerances from the model's noise (issue 22; optimizers/noise_tolerances.hpp):
// the textbook rules at hand-checked points, and the config reader deriving what a section
// leaves out (Sellar, whose solver converges to 1e-10).
#include <catch2/catch.hpp>
#include <cmath>

#include "optimizers/config_reader.hpp"
#include "optimizers/noise_tolerances.hpp"
#include "tests/support/sellar_optimization.hpp"

using namespace tandem;
using tandem::testing::sellar_optimization::read_section;

namespace {

nlohmann::json minimal_section() {
  return {{"objective", "f"},
          {"design_variables", {{{"name", "z1"}, {"lower", -10}, {"upper", 10}}}}};
}

}  // namespace

TEST_CASE("Tolerances from the model's noise: eps^(1/3) steps, eps^(2/3) gradients",
          "[optimizers][noise]") {
  // eps = 1e-9: central step 1e-3, derivative error 1e-6; forward step 3.16e-5, error 3.16e-5.
  const NoiseTolerances central = noise_tolerances(1e-9, FiniteDifference::central);
  CHECK(central.finite_difference_step == Approx(1e-3).epsilon(1e-12));
  CHECK(central.gradient_error_estimate == Approx(1e-6).epsilon(1e-12));
  CHECK(central.f_relative_tolerance == 1e-9);
  CHECK(central.x_relative_tolerance == Approx(1e-6).epsilon(1e-12));
  CHECK(central.optimality_tolerance == Approx(1e-8).epsilon(1e-15));
  const NoiseTolerances forward = noise_tolerances(1e-9, FiniteDifference::forward);
  CHECK(forward.finite_difference_step == Approx(std::sqrt(1e-9)).epsilon(1e-15));
  CHECK(forward.gradient_error_estimate == Approx(std::sqrt(1e-9)).epsilon(1e-15));
  // A very loose solver does not give a step beyond a tenth of the variable's scale.
  CHECK(noise_tolerances(0.1, FiniteDifference::forward).finite_difference_step == 0.1);
}

TEST_CASE("The optimization section derives what it leaves out from the solver's tolerance",
          "[optimizers][noise][config]") {
  const Problem problem = tandem::testing::sellar_optimization::make_sellar();
  const double eps =
      std::max(problem.options.relative_tolerance, problem.options.absolute_tolerance);
  REQUIRE(eps > 0.0);
  const BackendOptions derived = read_section(problem, minimal_section()).spec.options;
  CHECK(derived.model_noise == eps);
  CHECK(derived.finite_difference_step == Approx(std::cbrt(eps)).epsilon(1e-12));
  CHECK(derived.f_relative_tolerance == eps);
  CHECK(derived.x_relative_tolerance == Approx(std::cbrt(eps * eps)).epsilon(1e-12));
  CHECK(derived.optimality_tolerance == Approx(10.0 * eps).epsilon(1e-15));
  CHECK(derived.derived_from_noise ==
        std::vector<std::string>{"x_relative_tolerance", "f_relative_tolerance",
                                 "optimality_tolerance", "finite_difference_step"});
  // eps/h + h^2 at the central step.
  const double h = derived.finite_difference_step;
  CHECK(derived.gradient_error_estimate == Approx(eps / h + h * h).epsilon(1e-12));
  // A key the section gives is kept, and not listed as derived.
  nlohmann::json section = minimal_section();
  section["finite_difference_step"] = 1e-5;
  section["x_relative_tolerance"] = 1e-4;
  const BackendOptions given = read_section(problem, section).spec.options;
  CHECK(given.finite_difference_step == 1e-5);
  CHECK(given.x_relative_tolerance == 1e-4);
  CHECK(given.derived_from_noise ==
        std::vector<std::string>{"f_relative_tolerance", "optimality_tolerance"});
  CHECK(given.gradient_error_estimate == Approx(eps / 1e-5 + 1e-10).epsilon(1e-12));
}
