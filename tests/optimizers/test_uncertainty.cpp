// Uncertainty studies (issue 24): input distributions, the statistics of a study against closed
// forms (a linear output of normal inputs, a normal-CDF probability, the Ishigami function's
// Sobol indices), the coverage of the stated intervals over many seeds, failed cases, thread
// independence and resume, the Wigeon study, and bad input through the real command.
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
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::sweep;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;

// Ishigami and Homma (1990) with a = 7, b = 0.1, the usual Sobol-index test function.
constexpr double kIshigamiA = 7.0;
constexpr double kIshigamiB = 0.1;

// An analytic discipline for closed-form checks: linear = 1 + 2 x1 - 3 x2 + 0.5 x3, the Ishigami
// function of (x1, x2, x3), and the constraints linear <= threshold and ishigami <= 1e4 (whose
// margin 1e4 - ishigami has the Ishigami function's Sobol indices). With "fail_above" it cannot
// be evaluated where x3 exceeds it (an AnalysisError, as a discipline out of its range).
class Analytic final : public Component {
 public:
  explicit Analytic(const ConfigNode& section)
      : Component("analytic", "test functions", "analytic") {
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string key = "x" + std::to_string(i + 1);
      x_[i] = add_input(
          {.name = "analytic." + key, .unit = "-", .config_key = key, .default_value = 0.0});
    }
    if (section.has("fail_above")) fail_above_ = section.number("fail_above", "", any_value());
    const double threshold = section.number("threshold", "", any_value(), 0.0);
    linear_ = output("analytic.linear", "-", "1 + 2 x1 - 3 x2 + 0.5 x3");
    ishigami_ = output("analytic.ishigami", "-", "sin x1 + a sin^2 x2 + b x3^4 sin x1");
    add_constraint({.name = "analytic.linear_below",
                    .variable = "analytic.linear",
                    .description = "linear at most the threshold",
                    .upper = limit(threshold)});
    add_constraint({.name = "analytic.ishigami_below",
                    .variable = "analytic.ishigami",
                    .description = "Ishigami at most 1e4 (always, for the inputs used here)",
                    .upper = limit(1e4)});
  }

 private:
  void do_compute(const Inputs& in, Outputs& out) const override {
    const double x1 = in[x_[0]], x2 = in[x_[1]], x3 = in[x_[2]];
    if (x3 > fail_above_) fail("x3 above the failure threshold");
    out[linear_] = 1.0 + 2.0 * x1 - 3.0 * x2 + 0.5 * x3;
    out[ishigami_] = std::sin(x1) + kIshigamiA * std::sin(x2) * std::sin(x2) +
                     kIshigamiB * std::pow(x3, 4) * std::sin(x1);
  }
  std::array<InputId, 3> x_;
  double fail_above_ = std::numeric_limits<double>::infinity();
  OutputId linear_, ishigami_;
};

const Registry& analytic_registry() {
  static const Registry registry = [] {
    Registry r;
    r.add({.name = "analytic",
           .description = "analytic test functions",
           .make = [](const ConfigNode& section) -> std::unique_ptr<Component> {
             return std::make_unique<Analytic>(section);
           }});
    return r;
  }();
  return registry;
}

fs::path temp_dir() { return tandem::testing::fresh_temp_dir("tandem_uncertainty"); }

// A study of the analytic discipline, written beside its base section.
Study analytic_study(const json& uncertain, const json& design, json section = json::object(),
                     json statistics = nullptr) {
  static const fs::path dir = temp_dir();
  static int counter = 0;
  const auto base = dir / ("base_" + std::to_string(counter) + ".json");
  std::ofstream(base) << section.dump();
  json study = {{"base_config", base.filename().string()},
                {"run", {{"discipline", "analytic"}}},
                {"design", design},
                {"uncertain", uncertain},
                {"outputs", {"analytic.linear", "analytic.ishigami"}}};
  if (!statistics.is_null()) study["statistics"] = statistics;
  const auto path = dir / ("study_" + std::to_string(counter++) + ".json");
  std::ofstream(path) << study.dump();
  return read_study(analytic_registry(), path);
}

// Every case of a study on one thread, in order (no database).
std::vector<CaseResult> run_serially(const Study& study) {
  std::vector<CaseResult> results;
  CaseCursor cursor(study);
  std::uint64_t index = 0;
  std::vector<double> inputs, scratch;
  while (cursor.next(index, inputs)) results.push_back(run_case(study, index, inputs, scratch));
  return results;
}

// x1 ~ N(1, 0.5), x2 ~ N(-2, 0.3), x3 ~ N(4, 2): linear has mean 1 + 2 + 6 + 2 = 11 and
// sd sqrt(4 0.25 + 9 0.09 + 0.25 4) = sqrt(2.81).
const json kNormals = {
    {{"name", "analytic.x1"}, {"distribution", "normal"}, {"mean", 1.0}, {"sd", 0.5}},
    {{"name", "analytic.x2"}, {"distribution", "normal"}, {"mean", -2.0}, {"sd", 0.3}},
    {{"name", "analytic.x3"}, {"distribution", "normal"}, {"mean", 4.0}, {"sd", 2.0}}};
constexpr double kLinearMean = 11.0;
const double kLinearSd = std::sqrt(2.81);
// The threshold with P(linear <= threshold) = Phi(0.8416...) = 0.8.
const double kThreshold = kLinearMean + normal_quantile(0.8) * kLinearSd;

const QuantityStatistics& quantity(const UncertaintyReport& report, const std::string& name) {
  for (const auto& q : report.quantities) {
    if (q.name == name) return q;
  }
  FAIL("no statistics of " << name);
  throw std::logic_error("unreachable");
}

// Runs `tandem sweep ARGUMENTS`, capturing what it printed.
tandem::testing::CliResult run_sweep(const std::string& arguments) {
  return tandem::testing::run_tandem("sweep " + arguments + " --progress none");
}

// Two reports are the same to the last bit (NaN equal to NaN).
void check_identical(const UncertaintyReport& a, const UncertaintyReport& b) {
  const auto same = [](const Estimate& x, const Estimate& y) {
    const auto eq = [](double u, double v) { return u == v || (std::isnan(u) && std::isnan(v)); };
    return eq(x.value, y.value) && eq(x.lower, y.lower) && eq(x.upper, y.upper);
  };
  REQUIRE(a.quantities.size() == b.quantities.size());
  for (std::size_t i = 0; i < a.quantities.size(); ++i) {
    CHECK(same(a.quantities[i].mean, b.quantities[i].mean));
    CHECK(same(a.quantities[i].sd, b.quantities[i].sd));
    for (std::size_t q = 0; q < a.quantities[i].quantiles.size(); ++q) {
      CHECK(same(a.quantities[i].quantiles[q], b.quantities[i].quantiles[q]));
    }
  }
  REQUIRE(a.probabilities.size() == b.probabilities.size());
  for (std::size_t i = 0; i < a.probabilities.size(); ++i) {
    CHECK(a.probabilities[i].holds.successes == b.probabilities[i].holds.successes);
    CHECK(a.probabilities[i].holds.trials == b.probabilities[i].holds.trials);
  }
  REQUIRE(a.sobol.size() == b.sobol.size());
  for (std::size_t i = 0; i < a.sobol.size(); ++i) {
    CHECK(same(a.sobol[i].first_order, b.sobol[i].first_order));
    CHECK(same(a.sobol[i].total, b.sobol[i].total));
  }
  CHECK(summary_text(a) == summary_text(b));
}

bool inside(const Estimate& e, double exact) { return e.lower <= exact && exact <= e.upper; }

json mc(int samples, int seed) {
  return {{"type", "monte_carlo"}, {"samples", samples}, {"seed", seed}};
}

}  // namespace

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

TEST_CASE("the Wigeon uncertainty study reads, and a small copy runs through tandem sweep",
          "[uncertainty][wigeon]") {
  const auto shipped = tandem::testing::source_path("configs/studies/wigeon_uncertainty.json");
  static const Registry registry = make_registry();  // the study's problem keeps pointers into it
  const Study study = read_study(registry, shipped);
  CHECK(study.uncertainty);
  CHECK(study.saltelli);
  CHECK(study.case_count == study.samples * (study.inputs.size() + 2));
  for (const auto& input : study.inputs) CHECK(input.distribution.has_value());

  // Three Saltelli rows of the same study (27 designs, controllers tuned), on two threads.
  json small = json::parse(tandem::testing::read_file(shipped));
  small["base_config"] = tandem::testing::wigeon::config_path();
  small["design"]["samples"] = 3;
  const auto dir = temp_dir();
  const auto path = dir / "wigeon_small.json";
  std::ofstream(path) << small.dump();
  const auto db = dir / "wigeon_small.sqlite";
  const auto result = run_sweep(path.string() + " --db " + db.string() + " -j 2");
  INFO(result.out << result.err);
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Catch::Contains("probability that each requirement holds"));
  CHECK_THAT(result.out, Catch::Contains("wing.static_stability"));
  CHECK_THAT(result.out, Catch::Contains("Sobol indices"));
  // Run again: nothing to do, the same statistics.
  const auto again = run_sweep(path.string() + " --db " + db.string());
  CHECK(again.exit_code == 0);
  CHECK_THAT(again.out, Catch::Contains(std::to_string(study.case_count / study.samples * 3) +
                                        " recorded before, 0 run now"));
  const auto at = [](const std::string& text) { return text.substr(text.find("uncertainty:")); };
  CHECK(at(again.out) == at(result.out));
  // The report's tables: a probability per constraint and one for all of them.
  sqlite3* handle = nullptr;
  REQUIRE(sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  REQUIRE(sqlite3_prepare_v2(handle, "SELECT COUNT(*) FROM probabilities", -1, &statement,
                             nullptr) == SQLITE_OK);
  REQUIRE(sqlite3_step(statement) == SQLITE_ROW);
  CHECK(static_cast<std::size_t>(sqlite3_column_int64(statement, 0)) ==
        study.constraints.size() + 1);
  sqlite3_finalize(statement);
  sqlite3_close(handle);
  // The plot script draws the probabilities and margins from those tables.
  const auto png = dir / "uncertainty.png";
  const std::string command = "/usr/bin/python3 " +
                              tandem::testing::source_path("scripts/plot_uncertainty.py") + " " +
                              db.string() + " " + png.string() + " > /dev/null";
  CHECK(std::system(command.c_str()) == 0);
  CHECK(fs::exists(png));
  CHECK(fs::file_size(png) > 10000);
}

TEST_CASE("bad uncertain inputs exit 2 naming the pointer, the value and the allowed range",
          "[uncertainty]") {
  const auto dir = temp_dir();
  const auto db = dir / "never.sqlite";
  auto study = [](json uncertain, json design = mc(10, 1)) {
    return json{{"base_config", tandem::testing::source_path("configs/eval/wing_placement.json")},
                {"run", {{"discipline", "wing_placement"}}},
                {"design", std::move(design)},
                {"uncertain", json::array({std::move(uncertain)})}};
  };
  const json area = {{"name", "wing.area_ratio"}};
  auto with = [&](json extra) {
    json entry = area;
    entry.update(extra);
    return entry;
  };
  struct Bad {
    json study;
    std::vector<std::string> expected;
  };
  json confidence = study(with({{"distribution", "normal"}, {"mean", 1.0}, {"sd", 0.05}}));
  confidence["statistics"] = {{"confidence", 1.5}};
  json quantiles = study(with({{"distribution", "normal"}, {"mean", 1.0}, {"sd", 0.05}}));
  quantiles["statistics"] = {{"quantiles", {0.05, -0.1}}};
  const std::vector<Bad> cases = {
      {study(with({{"distribution", "normal"}, {"mean", 1.0}, {"sd", -0.1}})),
       {"/uncertain/0/sd", "-0.1", "(0, inf)"}},
      {study(with({{"distribution", "uniform"}, {"lower", 1.2}, {"upper", 0.8}})),
       {"/uncertain/0/upper", "lower = 1.2", "upper = 0.8", "upper > lower"}},
      {study(with({{"distribution", "truncated_normal"},
                   {"mean", 1.0},
                   {"sd", 0.1},
                   {"lower", 1.1},
                   {"upper", 0.9}})),
       {"/uncertain/0/upper", "wrong order"}},
      {study(with({{"distribution", "triangular"}, {"lower", 0.8}, {"mode", 1.3}, {"upper", 1.2}})),
       {"/uncertain/0/mode", "1.3", "[0.8, 1.2]"}},
      {study(with({{"distribution", "gaussian"}, {"mean", 1.0}, {"sd", 0.1}})),
       {"/uncertain/0/distribution", "gaussian", "normal", "truncated_normal"}},
      {study(with(
           {{"distribution", "discrete"}, {"values", {0.9, 1.1}}, {"probabilities", {1.2, -0.2}}})),
       {"/uncertain/0/probabilities/0", "1.2", "[0, 1]"}},
      {study(with(
           {{"distribution", "discrete"}, {"values", {0.9, 1.1}}, {"probabilities", {0.5, 0.4}}})),
       {"/uncertain/0/probabilities", "sum to 0.9", "1"}},
      {study(with({{"distribution", "lognormal"}, {"median", 1.0}, {"log_sd", 0.0}})),
       {"/uncertain/0/log_sd", "0", "(0, inf)"}},
      {study(with({{"distribution", "normal"}, {"mean", 1.0}, {"sd", 0.1}, {"lower", 0.5}})),
       {"/uncertain/0/lower"}},
      {confidence, {"/statistics/confidence", "1.5", "(0, 1)"}},
      {quantiles, {"/statistics/quantiles/1", "-0.1", "(0, 1)"}},
      {study(with({{"distribution", "normal"}, {"mean", 1.0}, {"sd", 0.1}}), {{"type", "grid"}}),
       {"/design/type", "monte_carlo"}},
      // A normal reaches any value: its samples must stay inside the input's range.
      {study(with({{"distribution", "normal"}, {"mean", 0.0}, {"sd", 1.0}})),
       {"/uncertain/0", "wing.area_ratio", "outside the allowed range"}},
  };
  for (const auto& bad : cases) {
    const auto path = dir / "bad.json";
    std::ofstream(path) << bad.study.dump();
    const auto result = run_sweep(path.string() + " --db " + db.string());
    INFO(bad.study.dump() << "\n" << result.err);
    CHECK(result.exit_code == 2);
    for (const auto& text : bad.expected) CHECK_THAT(result.err, Catch::Contains(text));
    CHECK_FALSE(fs::exists(db));
  }
}
