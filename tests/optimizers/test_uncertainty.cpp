// Uncertainty studies (issue 24): input distributions, the statistics of a study against closed
// forms (a linear output of normal inputs, a normal-CDF probability, the Ishigami function's
// Sobol indices), the coverage of the stated intervals over many seeds, failed cases, thread
// independence and resume. The Wigeon study and bad input through the real command are in
// test_uncertainty_cli.cpp.
#include <sqlite3.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/errors.hpp"
#include "core/registry.hpp"
#include "disciplines/all.hpp"
#include "optimizers/sweep/distributions.hpp"
#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/statistics.hpp"
#include "optimizers/sweep/study.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/study_fixtures.hpp"
#include "tests/support/uncertainty_fixtures.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::sweep;
using nlohmann::json;
namespace fs = std::filesystem;
using namespace tandem::testing::uncertainty_fixtures;

TEST_CASE("normal quantile: full double precision against tabulated values", "[uncertainty]") {
  // Phi^-1(0.975) and Phi^-1(1e-10): Wichura (1988) AS 241 to 16 digits.
  CHECK(normal_quantile(0.975) == Approx(1.959963984540054).epsilon(1e-15));
  CHECK(normal_quantile(1e-10) == Approx(-6.361340902404056).epsilon(1e-14));
  CHECK(normal_quantile(0.5) == Approx(0.0).margin(1e-16));
  // Round trip through the CDF, both tails: relative 1e-13 (the CDF's erfc carries ~1e-16; the
  // quantile's condition number 1 / (p phi'(x)) is below 40 here).
  for (const double p : {1e-300, 1e-12, 1e-4, 0.02, 0.3, 0.7, 0.98, 1.0 - 1e-9}) {
    CHECK(normal_cdf(normal_quantile(p)) == Approx(p).epsilon(1e-13));
  }
}

TEST_CASE("distribution quantiles in closed form", "[uncertainty]") {
  Distribution triangular{
      .type = DistributionType::triangular, .lower = 1.0, .upper = 4.0, .mode = 2.0};
  // F(mode) = (mode - a) / (b - a) = 1/3; F^-1(1/2) = b - sqrt((b - a)(b - c) / 2) = 4 - sqrt(3).
  CHECK(quantile(triangular, 1.0 / 3.0) == Approx(2.0).epsilon(1e-15));
  CHECK(quantile(triangular, 0.5) == Approx(4.0 - std::sqrt(3.0)).epsilon(1e-15));
  Distribution lognormal{.type = DistributionType::lognormal, .median = 2.0, .log_sd = 0.5};
  CHECK(quantile(lognormal, 0.5) == Approx(2.0).epsilon(1e-15));
  CHECK(quantile(lognormal, normal_cdf(1.0)) == Approx(2.0 * std::exp(0.5)).epsilon(1e-14));
  // A normal truncated symmetrically keeps its median; one truncated at the mean is the half
  // normal, whose median is Phi^-1(0.75) sd above it.
  Distribution truncated{.type = DistributionType::truncated_normal,
                         .mean = 3.0,
                         .sd = 2.0,
                         .lower = 1.0,
                         .upper = 5.0};
  CHECK(quantile(truncated, 0.5) == Approx(3.0).epsilon(1e-15));
  CHECK(quantile(truncated, 1e-18) >= 1.0);
  CHECK(quantile(truncated, 1.0 - 1e-16) <= 5.0);
  truncated.lower = 3.0;
  truncated.upper = 1e300;
  CHECK(quantile(truncated, 0.5) == Approx(3.0 + 2.0 * normal_quantile(0.75)).epsilon(1e-14));
  // Far in the upper tail (both bounds 10-11 sd above the mean): computed on the upper tail.
  truncated = {.type = DistributionType::truncated_normal,
               .mean = 0.0,
               .sd = 1.0,
               .lower = 10.0,
               .upper = 11.0};
  CHECK(quantile(truncated, 0.5) > 10.0);
  CHECK(quantile(truncated, 0.5) < 10.1);
  Distribution discrete{
      .type = DistributionType::discrete, .values = {1.0, 2.0, 5.0}, .weights = {0.2, 0.5, 0.3}};
  CHECK(quantile(discrete, 0.1) == 1.0);
  CHECK(quantile(discrete, 0.2) == 2.0);
  CHECK(quantile(discrete, 0.69) == 2.0);
  CHECK(quantile(discrete, 0.71) == 5.0);
}

TEST_CASE("Wilson interval: Newcombe's (1998) published examples", "[uncertainty]") {
  // Newcombe, Statistics in Medicine 17:857-872, Table I, method 3 (score), 95 %.
  const auto check = [](std::size_t k, std::size_t n, double lower, double upper) {
    const Proportion p = wilson(k, n, 0.95);
    CHECK(p.probability.lower == Approx(lower).margin(5e-5));
    CHECK(p.probability.upper == Approx(upper).margin(5e-5));
  };
  check(81, 263, 0.2553, 0.3662);
  check(15, 148, 0.0624, 0.1605);
  check(0, 20, 0.0, 0.1611);
  check(1, 29, 0.0061, 0.1718);
}

TEST_CASE(
    "linear output of normal inputs: exact mean, sd, quantiles and probability inside the "
    "intervals",
    "[uncertainty]") {
  for (const std::string type : {"monte_carlo", "latin_hypercube"}) {
    INFO(type);
    const Study study = analytic_study(kNormals, {{"type", type}, {"samples", 4000}, {"seed", 7}},
                                       {{"threshold", kThreshold}});
    const UncertaintyReport report = analyse(study, run_serially(study));
    const auto& linear = quantity(report, "analytic.linear");
    INFO("mean " << linear.mean.value << " [" << linear.mean.lower << ", " << linear.mean.upper
                 << "], sd " << linear.sd.value << " [" << linear.sd.lower << ", "
                 << linear.sd.upper << "]");
    CHECK(linear.count == 4000);
    CHECK(inside(linear.mean, kLinearMean));
    CHECK(inside(linear.sd, kLinearSd));
    REQUIRE(linear.quantiles.size() == 2);
    CHECK(inside(linear.quantiles[0], kLinearMean + normal_quantile(0.05) * kLinearSd));
    CHECK(inside(linear.quantiles[1], kLinearMean + normal_quantile(0.95) * kLinearSd));
    // The interval widths are what the sample size gives: the mean's 2 z sd / sqrt(n) within the
    // sampling error of s (a few per cent at n = 4000).
    CHECK(linear.mean.upper - linear.mean.lower ==
          Approx(2.0 * 1.959964 * kLinearSd / std::sqrt(4000.0)).epsilon(0.05));
    REQUIRE(report.probabilities.size() == 3);
    CHECK(report.probabilities[0].constraint == "analytic.linear_below");
    CHECK(inside(report.probabilities[0].holds.probability, 0.8));
    CHECK(report.probabilities[1].holds.successes == 4000);  // Ishigami below 1e4
    CHECK(report.probabilities[2].constraint == "all");
    CHECK(report.probabilities[2].holds.successes == report.probabilities[0].holds.successes);
    // The margin threshold - linear falls with x1 and x3 and rises with x2: by rank correlation
    // x3 (weight 0.5 x 2 = 1) ranks with x1 (2 x 0.5 = 1), then x2 (3 x 0.3 = 0.9).
    REQUIRE(report.correlations.size() == 6);  // 3 inputs x 2 constraints
    for (const auto& r : report.correlations) {
      if (r.constraint != "analytic.linear_below") continue;
      const double expected = (r.input == "analytic.x2" ? 0.9 : -1.0) / std::sqrt(2.81);
      // Spearman's rho of jointly normal variables: (6 / pi) asin(r / 2) (Pearson 1907).
      INFO(r.input << " rho " << r.rho.value << " [" << r.rho.lower << ", " << r.rho.upper << "]");
      CHECK(inside(r.rho, 6.0 / kPi * std::asin(expected / 2.0)));
    }
  }
}

TEST_CASE("coverage: 95 % intervals cover the exact values in 90-99 % of 200 seeds",
          "[uncertainty]") {
  // Seeds 1-200, 200 Monte Carlo samples each: deterministic, so it cannot flake. The binomial
  // sd of a coverage count at 95 % is sqrt(200 0.95 0.05) = 3.1 seeds; 90-99 % is -3.2 to +2.6 sd.
  int mean = 0, sd = 0, q05 = 0, probability = 0;
  const int seeds = 200;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Study study = analytic_study(kNormals, mc(200, seed), {{"threshold", kThreshold}});
    const UncertaintyReport report = analyse(study, run_serially(study));
    const auto& linear = quantity(report, "analytic.linear");
    mean += inside(linear.mean, kLinearMean) ? 1 : 0;
    sd += inside(linear.sd, kLinearSd) ? 1 : 0;
    q05 += inside(linear.quantiles[0], kLinearMean + normal_quantile(0.05) * kLinearSd) ? 1 : 0;
    probability += inside(report.probabilities[0].holds.probability, 0.8) ? 1 : 0;
  }
  INFO("covered in " << seeds << " seeds: mean " << mean << ", sd " << sd << ", q05 " << q05
                     << ", P " << probability);
  for (const int covered : {mean, sd, q05, probability}) {
    CHECK(covered >= 180);
    CHECK(covered <= 198);
  }
}

TEST_CASE(
    "Ishigami function: Saltelli's design gives the exact Sobol indices inside the "
    "bootstrap intervals",
    "[uncertainty]") {
  // Exact indices (Ishigami and Homma 1990; Sobol' and Levitan 1999): V = a^2/8 + b pi^4/5 +
  // b^2 pi^8/18 + 1/2, V1 = (1 + b pi^4/5)^2 / 2, V2 = a^2/8, V13 = b^2 pi^8 (1/18 - 1/50).
  const double a = kIshigamiA, b = kIshigamiB;
  const double v = a * a / 8 + b * std::pow(kPi, 4) / 5 + b * b * std::pow(kPi, 8) / 18 + 0.5;
  const double v1 = 0.5 * std::pow(1 + b * std::pow(kPi, 4) / 5, 2);
  const double v2 = a * a / 8;
  const double v13 = b * b * std::pow(kPi, 8) * (1.0 / 18 - 1.0 / 50);
  const std::array<double, 3> first = {v1 / v, v2 / v, 0.0};
  const std::array<double, 3> total = {(v1 + v13) / v, v2 / v, v13 / v};
  json uniform = json::array();
  for (int i = 1; i <= 3; ++i) {
    uniform.push_back({{"name", "analytic.x" + std::to_string(i)},
                       {"distribution", "uniform"},
                       {"lower", -kPi},
                       {"upper", kPi}});
  }
  // Twenty seeds of N = 1000 rows: the Ishigami margin's six indices, and the linear margin's,
  // whose indices are its variance shares (uniforms on [-pi, pi] with weights 2, -3, 0.5: shares
  // 4, 9 and 0.25 of 13.25; first-order = total, the function being additive).
  int covered = 0, intervals = 0;
  for (int seed = 1; seed <= 20; ++seed) {
    json design = mc(1000, seed);
    design["sobol_indices"] = true;
    const Study study =
        analytic_study(uniform, design, json::object(), {{"bootstrap_samples", 300}});
    REQUIRE(study.case_count == 1000 * 5);
    const UncertaintyReport report = analyse(study, run_serially(study));
    REQUIRE(report.sobol.size() == 6);
    for (const auto& s : report.sobol) {
      const std::size_t i = static_cast<std::size_t>(s.input.back() - '1');
      const bool ishigami = s.constraint == "analytic.ishigami_below";
      const double share = std::array<double, 3>{4.0, 9.0, 0.25}[i] / 13.25;
      covered += inside(s.first_order, ishigami ? first[i] : share) ? 1 : 0;
      covered += inside(s.total, ishigami ? total[i] : share) ? 1 : 0;
      intervals += 2;
      CHECK(s.rows == 1000);
      CHECK(s.dropped_rows == 0);
    }
  }
  // 240 intervals at 95 %: the percentile bootstrap undercovers slightly at n = 1000; at least
  // 85 % (the binomial sd of the share is 1.4 %).
  INFO(covered << " of " << intervals);
  CHECK(covered >= 0.85 * intervals);
  // One seed with a large sample: every exact index inside its interval, and the estimates
  // within 0.03 of it (the estimators' sd at N = 20000 is about 0.01).
  json design = mc(20000, 3);
  design["sobol_indices"] = true;
  const Study big = analytic_study(uniform, design);
  const UncertaintyReport report = analyse(big, run_serially(big));
  for (const auto& s : report.sobol) {
    if (s.constraint != "analytic.ishigami_below") continue;
    const std::size_t i = static_cast<std::size_t>(s.input.back() - '1');
    INFO(s.input);
    CHECK(inside(s.first_order, first[i]));
    CHECK(inside(s.total, total[i]));
    CHECK(s.first_order.value == Approx(first[i]).margin(0.03));
    CHECK(s.total.value == Approx(total[i]).margin(0.03));
  }
}

TEST_CASE("failed cases: counted, reported, and never shown to hold", "[uncertainty]") {
  // x3 ~ N(4, 2) fails above 5: P(fail) = 1 - Phi(0.5) = 0.30854.
  json design = mc(2000, 5);
  design["sobol_indices"] = true;
  const Study study =
      analytic_study(kNormals, design, {{"threshold", kThreshold}, {"fail_above", 5.0}});
  const auto cases = run_serially(study);
  const UncertaintyReport report = analyse(study, cases);
  CHECK(report.cases == 4000);  // A and B of 2000 rows
  CHECK(report.failed > 0);
  CHECK(inside(report.failed_share.probability, 1.0 - normal_cdf(0.5)));
  const auto& linear = quantity(report, "analytic.linear");
  CHECK(linear.count == report.cases - report.failed);
  CHECK(linear.missing == report.failed);
  for (const auto& p : report.probabilities) {
    CHECK(p.holds.trials == report.cases);
    CHECK(p.failed == report.failed);
    CHECK(p.holds.successes <= report.cases - report.failed);
  }
  // The Ishigami margin holds in every converged case, so its probability is the converged share.
  CHECK(report.probabilities[1].holds.successes == report.cases - report.failed);
  // Every Saltelli row with a failed case among its five is left out of the indices, and said so.
  std::size_t failed_rows = 0;
  for (std::size_t row = 0; row < 2000; ++row) {
    bool failed = false;
    for (std::size_t b = 0; b < 5; ++b) failed |= cases[row * 5 + b].status != "evaluated";
    failed_rows += failed ? 1 : 0;
  }
  REQUIRE_FALSE(report.sobol.empty());
  for (const auto& s : report.sobol) {
    CHECK(s.dropped_rows == failed_rows);
    CHECK(s.rows == 2000 - failed_rows);
  }
  CHECK_THAT(summary_text(report), Catch::Contains(std::to_string(report.failed) + " failed"));
}

TEST_CASE("relative and tied inputs: a factor on each name's base value", "[uncertainty]") {
  const json uncertain = {{{"name", {"analytic.x1", "analytic.x2"}},
                           {"relative", true},
                           {"distribution", "uniform"},
                           {"lower", 0.75},
                           {"upper", 1.25}}};
  const Study study = analytic_study(uncertain, mc(50, 1), {{"x1", 2.0}, {"x2", -4.0}});
  for (const auto& c : run_serially(study)) {
    REQUIRE(c.inputs.size() == 2);
    const double factor = c.inputs[0] / 2.0;
    CHECK(factor >= 0.75);
    CHECK(factor <= 1.25);
    CHECK(c.inputs[1] == Approx(-4.0 * factor).epsilon(1e-15));
    CHECK(c.outputs[0] == Approx(1.0 + 2.0 * c.inputs[0] - 3.0 * c.inputs[1]).epsilon(1e-14));
  }
}

TEST_CASE(
    "uncertainty studies: the statistics do not depend on the thread count, and a resumed "
    "study gives the same statistics",
    "[uncertainty]") {
  json design = mc(300, 9);
  design["sobol_indices"] = true;
  const Study study =
      analytic_study(kNormals, design, {{"threshold", kThreshold}, {"fail_above", 7.0}});
  auto run = [&](std::size_t threads, const std::unordered_set<std::string>& recorded,
                 std::vector<CaseResult>& into) {
    RunOptions options;
    options.threads = threads;
    options.sink = [&](std::span<const CaseResult> batch) {
      into.insert(into.end(), batch.begin(), batch.end());
    };
    return run_study(study, recorded, options);
  };
  std::vector<CaseResult> one, three;
  (void)run(1, {}, one);
  (void)run(3, {}, three);
  const UncertaintyReport reference = analyse(study, one);
  CHECK(reference.failed > 0);  // the failed cases take part too
  check_identical(analyse(study, three), reference);

  // Resume: a database that holds the first half of the cases (as an interrupted run leaves it);
  // the second run records the rest and the statistics read back are the uninterrupted ones.
  const auto db = temp_dir() / "resume.sqlite";
  std::vector<CaseResult> first_half(one.begin(), one.begin() + one.size() / 2);
  {
    Recorder recorder(db, study, false, "--db");
    recorder.write(first_half);
  }
  Recorder recorder(db, study, false, "--db");
  std::vector<CaseResult> rest;
  const RunSummary summary = run(2, recorder.recorded_hashes(), rest);
  CHECK(summary.skipped == first_half.size());
  CHECK(summary.run == one.size() - first_half.size());
  recorder.write(rest);
  const UncertaintyReport resumed = analyse(study, recorder.read_cases());
  check_identical(resumed, reference);
  write_report(recorder, resumed);
}
