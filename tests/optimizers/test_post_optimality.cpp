// Post-optimality (optimizers/post_optimality.hpp): the active set of the Sellar optimum and its
// multipliers as d f* / d bound, against the implicit-function derivatives of the optimum by hand
// and against finite differences of re-run optimisations with the bound moved.
#include <catch2/catch.hpp>
#include <cmath>

#include "optimizers/optimizer.hpp"
#include "optimizers/post_optimality.hpp"
#include "optimizers/report.hpp"
#include "tests/support/sellar_optimization.hpp"

using namespace tandem;
using namespace tandem::testing::sellar_optimization;

namespace {

// At the Sellar optimum g1 (y1 >= L = 3.16) binds and x1 = z2 = 0 sit on their lower bounds.
// With y1 = L, MDA's first equation fixes z1: z1^2 - 0.2 z1 = L + 0.2 sqrt(L) - 0.8 z2 - x1, and
// f = x1^2 + z2 + L + exp(-(sqrt(L) + z1 + z2)). Differentiating (implicit function theorem):
struct HandMultipliers {
  double g1_lower, x1_lower, z2_lower;
};
HandMultipliers sellar_multipliers_by_hand() {
  const double l = 3.16;
  const double z1 = 0.1 + std::sqrt(0.01 + l + 0.2 * std::sqrt(l));  // the root with z1 > 0
  const double y2 = std::sqrt(l) + z1;
  const double e = std::exp(-y2);
  const double slope = 2.0 * z1 - 0.2;  // d(z1^2 - 0.2 z1)/dz1
  return {.g1_lower = 1.0 - e * (0.5 / std::sqrt(l) + (1.0 + 0.1 / std::sqrt(l)) / slope),
          .x1_lower = e / slope,
          .z2_lower = 1.0 - e * (1.0 - 0.8 / slope)};
}

const ActiveBound* bound_of(const PostOptimality& post, const std::string& variable) {
  for (const ActiveBound& b : post.bounds)
    if (b.variable == variable) return &b;
  return nullptr;
}

// The Sellar spec with g1 imposed by the optimisation at `g1_lower` (the discipline's own g1 is
// at the fixed 3.16) and x1, z2 bounded below at the given values.
OptimizationSpec moved_spec(double g1_lower, double x1_lower, double z2_lower) {
  OptimizationSpec spec = sellar_spec();  // COBYLA for NLopt; Ipopt ignores the algorithm
  spec.discipline_constraints = false;
  spec.constraints = {{.name = "g1", .variable = "y1", .lower = g1_lower}};
  spec.design_variables[1].lower = z2_lower;
  spec.design_variables[1].initial = std::max(2.0, z2_lower);
  spec.design_variables[2].lower = x1_lower;
  spec.design_variables[2].initial = std::max(1.0, x1_lower);
  spec.options.x_relative_tolerance = 1e-10;
  spec.options.f_relative_tolerance = 1e-14;
  spec.options.optimality_tolerance = 1e-10;
  spec.options.max_evaluations = 2000;
  return spec;
}

double optimum_objective(const std::string& backend, const OptimizationSpec& spec) {
  const Problem problem = make_sellar();
  const OptimizationResult result = make_optimizer(backend)->optimize(problem, spec);
  INFO(result.termination);
  REQUIRE(result.success);
  return result.objective;
}

}  // namespace

TEST_CASE("The Sellar optimum's active set and multipliers match the implicit derivatives",
          "[optimizers][post_optimality][sellar]") {
  const HandMultipliers hand = sellar_multipliers_by_hand();
  // By hand: 0.98684, 0.0062285, 0.98159 (docs/verification.md, post-optimality).
  CHECK(hand.g1_lower == Approx(0.98684).epsilon(1e-4));
  CHECK(hand.x1_lower == Approx(0.0062285).epsilon(1e-3));
  CHECK(hand.z2_lower == Approx(0.98159).epsilon(1e-4));

  const Problem problem = make_sellar();
  for (const char* backend : {"nlopt", "ipopt"}) {
    INFO("backend " << backend);
    const OptimizationResult result = make_optimizer(backend)->optimize(problem, sellar_spec());
    REQUIRE(result.success);
    const PostOptimality& post = result.post_optimality;
    REQUIRE(post.computed);
    CHECK(post.method == (std::string(backend) == "ipopt" ? "ipopt" : "active_set_least_squares"));
    // g1 binds; g2 (y2 = 3.76 against 24) does not.
    REQUIRE(post.constraints.size() == 1);
    CHECK(post.constraints[0].name == "g1");
    CHECK(post.constraints[0].end == BoundEnd::lower);
    CHECK(post.constraints[0].bound == 3.16);
    REQUIRE(post.bounds.size() == 2);
    REQUIRE(bound_of(post, "x1") != nullptr);
    REQUIRE(bound_of(post, "z2") != nullptr);
    CHECK(bound_of(post, "z1") == nullptr);
    // 1e-3 relative: the central-difference gradient at the optimum (step 1e-6 relative) is good
    // to ~1e-9, Ipopt's multipliers to its tolerance 1e-8 scaled; x1's multiplier is 150 times
    // smaller than the others and gets 2e-5 absolute.
    CHECK(post.constraints[0].multiplier == Approx(hand.g1_lower).epsilon(1e-3));
    CHECK(bound_of(post, "z2")->multiplier == Approx(hand.z2_lower).epsilon(1e-3));
    CHECK(bound_of(post, "x1")->multiplier == Approx(hand.x1_lower).margin(2e-5));
    CHECK(post.stationarity_residual < 1e-3);
    // The gradients at the optimum take at most 2n = 6 convergences (one side for a variable on
    // its bound): for COBYLA inside the run (its stall check, logged as sensitivity points, which
    // the analysis then reuses), for Ipopt after it (none when its last gradient was there).
    std::size_t logged = 0;
    for (const Evaluation& e : result.evaluations)
      if (e.kind == EvaluationKind::sensitivity) ++logged;
    CHECK(result.restarts == 0);
    CHECK(logged + post.convergences <= 6);
    CHECK((std::string(backend) == "nlopt" ? post.convergences : logged) == 0);
  }
}

TEST_CASE("Multipliers match finite differences of the optimum in each active bound",
          "[optimizers][post_optimality][sellar]") {
  // Re-run optimisations with one bound moved by d: central in the g1 bound (d = 1e-3, error
  // O(d^2 f''') ~ 1e-6), one-sided in the variable bounds (x1 >= 0 is the input's own range;
  // error O(d f''), with f'' ~ 2 in x1: 2e-3 absolute at d = 1e-3).
  const Problem problem = make_sellar();
  const HandMultipliers hand = sellar_multipliers_by_hand();
  const double d = 1e-3;
  for (const char* backend : {"nlopt", "ipopt"}) {
    INFO("backend " << backend);
    const auto f_star = [&](double g1_lower, double x1_lower, double z2_lower) {
      return optimum_objective(backend, moved_spec(g1_lower, x1_lower, z2_lower));
    };
    const double f0 = f_star(3.16, 0.0, 0.0);
    const double g1_slope = (f_star(3.16 + d, 0.0, 0.0) - f_star(3.16 - d, 0.0, 0.0)) / (2.0 * d);
    const double x1_slope = (f_star(3.16, d, 0.0) - f0) / d;
    const double z2_slope = (f_star(3.16, 0.0, d) - f0) / d;
    const OptimizationResult result =
        make_optimizer(backend)->optimize(problem, moved_spec(3.16, 0.0, 0.0));
    const PostOptimality& post = result.post_optimality;
    REQUIRE(post.computed);
    REQUIRE(post.constraints.size() == 1);
    CHECK(post.constraints[0].multiplier == Approx(g1_slope).epsilon(1e-4));
    CHECK(g1_slope == Approx(hand.g1_lower).epsilon(1e-4));
    CHECK(bound_of(post, "x1")->multiplier == Approx(x1_slope).margin(2e-3));
    CHECK(bound_of(post, "z2")->multiplier == Approx(z2_slope).margin(2e-3));
  }
}

TEST_CASE("A maximisation turns the multipliers' sign; the report lists what binds",
          "[optimizers][post_optimality][sellar]") {
  const Problem problem = make_sellar();
  OptimizationSpec spec = sellar_spec();
  spec.objective = "neg_f";
  spec.sense = Sense::maximize;
  const OptimizationResult result = make_optimizer("nlopt")->optimize(problem, spec);
  REQUIRE(result.success);
  const PostOptimality& post = result.post_optimality;
  REQUIRE(post.constraints.size() == 1);
  // Tightening g1 lowers the maximised -f: d(-f*)/dL = -0.98684.
  CHECK(post.constraints[0].multiplier ==
        Approx(-sellar_multipliers_by_hand().g1_lower).epsilon(1e-3));

  const std::string text = optimization_summary(problem, spec, result);
  CHECK_THAT(text, Catch::Contains("what binds at the optimum"));
  CHECK_THAT(text, Catch::Contains("constraint g1 lower bound 3.16: multiplier -0.98"));
  CHECK_THAT(text, Catch::Contains("bound x1 lower 0: multiplier"));
  const nlohmann::json json = optimization_json(problem, spec, result);
  const nlohmann::json& active = json.at("post_optimality").at("active_constraints");
  REQUIRE(active.size() == 1);
  CHECK(active[0].at("name") == "g1");
  CHECK(active[0].at("end") == "lower");
  CHECK(active[0].at("multiplier_unit") == "-");
  CHECK(json.at("post_optimality").at("active_bounds").size() == 2);
}

TEST_CASE("Multiplier units: objective unit per bound unit", "[optimizers][post_optimality]") {
  CHECK(multiplier_unit("kg", "m") == "kg / m");
  CHECK(multiplier_unit("kg", "-") == "kg");
  CHECK(multiplier_unit("-", "m") == "1 / m");
  CHECK(multiplier_unit("-", "-") == "-");
}
