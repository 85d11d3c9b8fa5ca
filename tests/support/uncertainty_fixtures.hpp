#pragma once

// The uncertainty tests' shared pieces (test_uncertainty.cpp, test_uncertainty_cli.cpp): an
// analytic discipline with closed-form statistics and its registry, studies of it, serial runs,
// the normal inputs and their exact moments, and comparisons of reports.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/registry.hpp"
#include "optimizers/sweep/distributions.hpp"
#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/statistics.hpp"
#include "optimizers/sweep/study.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/study_fixtures.hpp"

namespace tandem::testing::uncertainty_fixtures {

using namespace tandem::sweep;
using nlohmann::json;
namespace fs = std::filesystem;

inline constexpr double kPi = std::numbers::pi;

// Ishigami and Homma (1990) with a = 7, b = 0.1, the usual Sobol-index test function.
inline constexpr double kIshigamiA = 7.0;
inline constexpr double kIshigamiB = 0.1;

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

inline const Registry& analytic_registry() {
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

inline fs::path temp_dir() { return tandem::testing::fresh_temp_dir("tandem_uncertainty"); }

// A study of the analytic discipline, written beside its base section.
inline Study analytic_study(const json& uncertain, const json& design,
                            json section = json::object(), json statistics = nullptr) {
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
inline std::vector<CaseResult> run_serially(const Study& study) {
  std::vector<CaseResult> results;
  CaseCursor cursor(study);
  std::uint64_t index = 0;
  std::vector<double> inputs, scratch;
  while (cursor.next(index, inputs)) results.push_back(run_case(study, index, inputs, scratch));
  return results;
}

// x1 ~ N(1, 0.5), x2 ~ N(-2, 0.3), x3 ~ N(4, 2): linear has mean 1 + 2 + 6 + 2 = 11 and
// sd sqrt(4 0.25 + 9 0.09 + 0.25 4) = sqrt(2.81).
inline const json kNormals = {
    {{"name", "analytic.x1"}, {"distribution", "normal"}, {"mean", 1.0}, {"sd", 0.5}},
    {{"name", "analytic.x2"}, {"distribution", "normal"}, {"mean", -2.0}, {"sd", 0.3}},
    {{"name", "analytic.x3"}, {"distribution", "normal"}, {"mean", 4.0}, {"sd", 2.0}}};
inline constexpr double kLinearMean = 11.0;
inline const double kLinearSd = std::sqrt(2.81);
// The threshold with P(linear <= threshold) = Phi(0.8416...) = 0.8.
inline const double kThreshold = kLinearMean + normal_quantile(0.8) * kLinearSd;

inline const QuantityStatistics& quantity(const UncertaintyReport& report,
                                          const std::string& name) {
  for (const auto& q : report.quantities) {
    if (q.name == name) return q;
  }
  FAIL("no statistics of " << name);
  throw std::logic_error("unreachable");
}

// Runs `tandem sweep ARGUMENTS`, capturing what it printed.
inline tandem::testing::CliResult run_sweep(const std::string& arguments) {
  return tandem::testing::run_tandem("sweep " + arguments + " --progress none");
}

// Two reports are the same to the last bit (NaN equal to NaN).
inline void check_identical(const UncertaintyReport& a, const UncertaintyReport& b) {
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

inline bool inside(const Estimate& e, double exact) { return e.lower <= exact && exact <= e.upper; }

inline json mc(int samples, int seed) {
  return {{"type", "monte_carlo"}, {"samples", samples}, {"seed", seed}};
}

}  // namespace tandem::testing::uncertainty_fixtures
