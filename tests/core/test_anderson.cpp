// Anderson acceleration (core/anderson.hpp) on affine maps whose fixed point is known.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/anderson.hpp"

using namespace tandem;

namespace {

// G(u) = M u + c with the fixed point u* = (1, -2, 0.5): c = u* - M u*. M's eigenvalues lie in
// (-1, 1) (Gershgorin: |diagonal| + row sum of the rest <= 0.8), so the plain iteration
// contracts, slowly.
constexpr std::array<std::array<double, 3>, 3> kM = {
    {{0.6, 0.1, 0.1}, {-0.2, -0.5, 0.1}, {0.05, 0.15, 0.4}}};
constexpr std::array<double, 3> kFixedPoint = {1.0, -2.0, 0.5};

std::vector<double> residual(const std::vector<double>& u) {
  std::vector<double> f(3);
  for (std::size_t i = 0; i < 3; ++i) {
    double image = kFixedPoint[i];
    for (std::size_t j = 0; j < 3; ++j) image += kM[i][j] * (u[j] - kFixedPoint[j]);
    f[i] = image - u[i];
  }
  return f;
}

double distance_to_fixed_point(const std::vector<double>& u) {
  double sum = 0.0;
  for (std::size_t i = 0; i < 3; ++i) sum += (u[i] - kFixedPoint[i]) * (u[i] - kFixedPoint[i]);
  return std::sqrt(sum);
}

// `steps` Anderson steps from u = 0; the distance of the last iterate to u*.
double after_steps(std::size_t depth, std::size_t steps, double mixing = 1.0) {
  AndersonMixing anderson(3, depth);
  std::vector<double> u(3, 0.0), next(3);
  for (std::size_t k = 0; k < steps; ++k) {
    anderson.step(u, residual(u), mixing, next);
    u = next;
  }
  return distance_to_fixed_point(u);
}

}  // namespace

TEST_CASE("Anderson finds an affine map's fixed point after dimension + 1 residuals",
          "[core][anderson]") {
  // With three differences kept it is GMRES on (I - M) u = c: the 4th step's iterate is u* but
  // for rounding (|u*| = 2.3, so 1e-13 is a few hundred ulps of slack for the Gram-Schmidt).
  CHECK(after_steps(3, 4) <= 1e-13);
  CHECK(after_steps(5, 4) <= 1e-13);
  CHECK(after_steps(3, 4, 0.5) <= 1e-13);  // the mixing factor does not change the subspace
  // The plain iteration (no differences) is still 0.6^4 x 2.3 away, at least 0.01.
  CHECK(after_steps(0, 4) > 1e-2);
  // Fewer differences than the dimension: faster than plain, not exact.
  CHECK(after_steps(1, 4) < after_steps(0, 4));
}

TEST_CASE("Anderson with no differences is the relaxed iteration", "[core][anderson]") {
  AndersonMixing anderson(3, 0);
  const std::vector<double> u = {0.3, 0.2, -0.1};
  const std::vector<double> f = residual(u);
  std::vector<double> next(3);
  anderson.step(u, f, 0.7, next);
  for (std::size_t i = 0; i < 3; ++i) CHECK(next[i] == u[i] + 0.7 * f[i]);
  CHECK(anderson.columns() == 0);
}

TEST_CASE("Anderson drops a difference that the newer ones already span", "[core][anderson]") {
  // One unknown, u = 0.5 u + 1: the first difference gives the secant step, exact at u = 2;
  // every later difference is dependent (or zero) and is dropped, so no step divides by zero.
  AndersonMixing anderson(1, 5);
  std::vector<double> u = {0.0}, next(1);
  for (int k = 0; k < 10; ++k) {
    const std::vector<double> f = {0.5 * u[0] + 1.0 - u[0]};
    anderson.step(u, f, 1.0, next);
    REQUIRE(std::isfinite(next[0]));
    CHECK(anderson.columns() <= 1);
    u = next;
  }
  CHECK(u[0] == Approx(2.0).epsilon(1e-15));
}
