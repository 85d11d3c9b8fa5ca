// The smooth stability conditions on the characteristic polynomials (issue 22;
// disciplines/dynamics/stability_conditions.hpp) at hand-checked polynomials, and the
// characteristic_polynomial constraint form of cruise_dynamics.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "disciplines/dynamics/dynamics_component.hpp"
#include "disciplines/dynamics/stability_conditions.hpp"
#include "tests/support/discipline_eval.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem::dynamics;

TEST_CASE("Lienard-Chipart margins of a symmetric quartic", "[dynamics][conditions]") {
  // (s+1)(s+2)(s+3)(s+4) = s^4 + 10 s^3 + 35 s^2 + 50 s + 24: Delta_3 = 10 35 50 - 50^2 -
  // 10^2 24 = 12600, over 17500 = 0.72; a0/a2^2 = 24/1225.
  const SymmetricConditions stable = symmetric_conditions({1, 10, 35, 50, 24}, 0.5);
  CHECK(stable.hurwitz == Approx(0.72).epsilon(1e-15));
  CHECK(stable.constant == Approx(24.0 / 1225.0).epsilon(1e-15));
  CHECK(stable.square == Approx(35.0 * 0.25).epsilon(1e-15));
  CHECK(stable.cubic == Approx(10.0 * 0.5).epsilon(1e-15));
  // The same roots in another time unit (s -> 2 s): the ratios are unchanged.
  const SymmetricConditions faster = symmetric_conditions({1, 20, 140, 400, 384}, 0.25);
  CHECK(faster.hurwitz == Approx(stable.hurwitz).epsilon(1e-15));
  CHECK(faster.constant == Approx(stable.constant).epsilon(1e-15));
  CHECK(faster.square == Approx(stable.square).epsilon(1e-15));
  // (s^2 - 0.1 s + 1)(s^2 + 2 s + 1) = s^4 + 1.9 s^3 + 1.8 s^2 + 1.9 s + 1: a growing
  // oscillation with every coefficient positive; Delta_3 = 6.498 - 3.61 - 3.61 = -0.722.
  const SymmetricConditions growing = symmetric_conditions({1, 1.9, 1.8, 1.9, 1}, 1.0);
  CHECK(growing.hurwitz == Approx(-0.722 / 6.498).epsilon(1e-12));
  CHECK(growing.constant > 0.0);
  // A real root at +0.5: (s - 0.5)(s+1)(s+2)(s+3) = s^4 + 5.5 s^3 + 8 s^2 + 0.5 s - 3.
  CHECK(symmetric_conditions({1, 5.5, 8, 0.5, -3}, 1.0).constant < 0.0);
}

TEST_CASE("Routh's discriminant allows the slow unstable spiral", "[dynamics][conditions]") {
  // (s - 0.01)(s + 5)(s^2 + 0.5 s + 4): spiral unstable, roll and Dutch roll stable.
  // Expanded: s^4 + 5.49 s^3 + 6.445 s^2 + 19.935 s - 0.2.
  const AsymmetricConditions spiral = asymmetric_conditions({1, 5.49, 6.445, 19.935, -0.2}, 0.1);
  // R = B C D - A D^2 - B^2 E = 705.3611 - 397.4042 + 6.0280 = 313.9849, over B C D: 0.445141.
  CHECK(spiral.routh == Approx(0.4451406).epsilon(1e-6));
  CHECK(spiral.roll == Approx(0.549).epsilon(1e-15));
  // The Dutch roll diverging instead, s^2 - 0.2 s + 4: s^4 + 4.79 s^3 + 2.952 s^2 + 19.97 s - 0.2.
  const AsymmetricConditions dutch = asymmetric_conditions({1, 4.79, 2.952, 19.97, -0.2}, 0.1);
  CHECK(dutch.routh < 0.0);
}

TEST_CASE("cruise_dynamics with the characteristic-polynomial constraints (Table 8 case)",
          "[dynamics][conditions]") {
  using tandem::testing::evaluate;
  const auto section = tandem::testing::wigeon::eval_example(
      "cruise_dynamics", {{"constraint_form", "characteristic_polynomial"}});
  const auto e = evaluate(tandem::dynamics::discipline(), section);
  std::vector<std::string> names;
  for (const auto& c : e.constraints()) {
    names.push_back(c.name);
    INFO(c.name << " margin " << c.margin);
    CHECK(c.holds);
  }
  // The maximum over modes gives way to one smooth margin per condition; with the minimum
  // damping 0 Routh's discriminant replaces the damping constraint.
  CHECK(names == std::vector<std::string>{
                     "dynamics.symmetric_oscillation_stable", "dynamics.symmetric_no_divergence",
                     "dynamics.symmetric_square_positive", "dynamics.symmetric_cubic_positive",
                     "dynamics.dutch_roll_routh", "dynamics.roll_stable", "dynamics.spiral_slow"});
  // They agree with the eigenvalues: the Dutch roll converges, the phugoid is damped.
  CHECK(e["dynamics.dutch_roll_damping"] > 0.0);
  CHECK(e["dynamics.asymmetric_routh_ratio"] > 0.0);
  CHECK(e["dynamics.max_real_part_excluding_spiral_per_s"] < 0.0);
  CHECK(e["dynamics.symmetric_hurwitz_ratio"] > 0.0);
  // A positive minimum damping keeps the eigenvalue constraint beside Routh's.
  const auto damped = evaluate(
      tandem::dynamics::discipline(),
      tandem::testing::wigeon::eval_example(
          "cruise_dynamics",
          {{"constraint_form", "characteristic_polynomial"}, {"min_dutch_roll_damping", 0.02}}));
  bool has_damping = false;
  for (const auto& c : damped.constraints())
    has_damping |= c.name == "dynamics.dutch_roll_damping_minimum";
  CHECK(has_damping);
}
