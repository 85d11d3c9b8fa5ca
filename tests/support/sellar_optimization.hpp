#pragma once

// The Sellar optimisation problem the optimizer tests share (test_optimizers.cpp,
// test_optimizers_config.cpp): the objective, a discipline that fails inside a band of z1, the
// problem, the spec, and the published optimum with its check.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/problem.hpp"
#include "optimizers/config_reader.hpp"
#include "optimizers/optimizer.hpp"
#include "tests/support/sellar.hpp"

namespace tandem::testing::sellar_optimization {

// Published optimum (Sellar et al. 1996; OpenMDAO's Sellar MDF tutorial prints the same digits):
// f = 3.18339 at z = (1.9776, 0), x1 = 0, where g1 is active (y1 = 3.16).
inline constexpr double kSellarMinimum = 3.18339;
inline constexpr double kSellarZ1 = 1.9776;

// An "optimization" section read against `problem`, as tandem optimize reads a config's.
inline OptimizationConfig read_section(const Problem& problem, const nlohmann::json& section) {
  const auto document = ConfigDocument::from_json({{"optimization", section}}, "test");
  return read_optimization_config(ConfigNode::root(document).object("optimization"), problem);
}

using tandem::testing::SellarDiscipline1;
using tandem::testing::SellarDiscipline2;

// f = x1^2 + z2 + y1 + exp(-y2) and its negative; g1: y1 >= 3.16, g2: y2 <= 24.
class SellarObjective final : public Component {
 public:
  explicit SellarObjective(bool with_constraints) : Component("obj", "Sellar objective", "obj") {
    x1_ = add_input({.name = "x1", .unit = "-", .bounds = non_negative()});
    z2_ = add_input({.name = "z2", .unit = "-"});
    y1_ = add_input({.name = "y1", .unit = "-"});
    y2_ = add_input({.name = "y2", .unit = "-"});
    f_ = add_output({.name = "f", .unit = "-"});
    neg_f_ = add_output({.name = "neg_f", .unit = "-"});
    if (with_constraints) {
      add_constraint(
          {.name = "g1", .variable = "y1", .description = "3.16 - y1 <= 0", .lower = limit(3.16)});
      add_constraint(
          {.name = "g2", .variable = "y2", .description = "y2 - 24 <= 0", .upper = limit(24.0)});
    }
  }

 private:
  void do_compute(const Inputs& in, Outputs& out) const override {
    const double f = in[x1_] * in[x1_] + in[z2_] + in[y1_] + std::exp(-in[y2_]);
    out[f_] = f;
    out[neg_f_] = -f;
  }
  InputId x1_, z2_, y1_, y2_;
  OutputId f_, neg_f_;
};

// Fails (AnalysisError, as a discipline does outside its domain) for z1 in (fail_above,
// fail_below), or throws a plain std::runtime_error there when `crash` (a bug, not a rejected
// point).
class Cliff final : public Component {
 public:
  Cliff(double fail_above, double fail_below, bool crash)
      : Component("cliff", "fails inside a band of z1", "cliff"),
        above_(fail_above),
        below_(fail_below),
        crash_(crash) {
    z1_ = add_input({.name = "z1", .unit = "-"});
    ok_ = add_output({.name = "cliff.ok", .unit = "-"});
  }

 private:
  void do_compute(const Inputs& in, Outputs& out) const override {
    if (in[z1_] > above_ && in[z1_] < below_) {
      if (crash_) throw std::runtime_error("cliff crashed");
      fail("z1 = " + std::to_string(in[z1_]) + " is inside the failing band");
    }
    out[ok_] = 1.0;
  }
  double above_, below_;
  bool crash_;
  InputId z1_;
  OutputId ok_;
};

struct SellarSetup {
  bool discipline_constraints = true;
  double fail_above = 0.0, fail_below = 0.0;  // empty band: no cliff
  bool crash = false;
};

inline Problem make_sellar(const SellarSetup& setup = {}) {
  std::vector<std::unique_ptr<Component>> components;
  if (setup.fail_above < setup.fail_below) {
    components.push_back(std::make_unique<Cliff>(setup.fail_above, setup.fail_below, setup.crash));
  }
  components.push_back(std::make_unique<SellarDiscipline1>());
  components.push_back(std::make_unique<SellarDiscipline2>());
  components.push_back(std::make_unique<SellarObjective>(setup.discipline_constraints));
  Problem problem;
  problem.name = "sellar";
  problem.model = std::make_unique<Model>(std::move(components));
  problem.start = problem.model->make_values();
  const auto set = [&](const char* name, double v) {
    problem.start[problem.model->variable(name).start] = v;
  };
  set("z1", 5.0);  // the usual Sellar starting design z = (5, 2), x1 = 1
  set("z2", 2.0);
  set("x1", 1.0);
  set("y2", 1.0);  // starting value of the coupling variable
  problem.options.absolute_tolerance = 1e-12;
  problem.options.relative_tolerance = 1e-12;
  return problem;
}

inline OptimizationSpec sellar_spec(const std::string& algorithm = "cobyla") {
  OptimizationSpec spec;
  spec.design_variables = {{.name = "z1", .lower = -10.0, .upper = 10.0, .initial = 5.0},
                           {.name = "z2", .lower = 0.0, .upper = 10.0, .initial = 2.0},
                           {.name = "x1", .lower = 0.0, .upper = 10.0, .initial = 1.0}};
  spec.objective = "f";
  spec.options.algorithm = algorithm;
  return spec;
}

inline double value_of(const Problem& problem, const RunResult& run, const char* name) {
  return run.values[problem.model->variable(name).start];
}

// The published optimum holds to its printed digits: f to 1e-5 relative (3.18339 has 6
// significant digits; both backends stop at 1e-6 relative or tighter), z1 to 1e-4 relative
// (1.9776 has 5), the two bound-active variables to 1e-5 absolute (Ipopt stays an interior-point
// distance inside its bounds).
inline void check_sellar_optimum(const Problem& problem, const OptimizationResult& result) {
  INFO("termination: " << result.termination);
  REQUIRE(result.success);
  REQUIRE(result.run.solve.converged());
  CHECK(result.objective == Approx(kSellarMinimum).epsilon(1e-5));
  REQUIRE(result.design.size() == 3);
  CHECK(result.design[0] == Approx(kSellarZ1).epsilon(1e-4));
  CHECK(result.design[1] == Approx(0.0).margin(1e-5));
  CHECK(result.design[2] == Approx(0.0).margin(1e-5));
  // g1 is active at the optimum (y1 = 3.16), g2 is not (y2 = 3.7553 < 24).
  CHECK(value_of(problem, result.run, "y1") == Approx(3.16).epsilon(1e-5));
  CHECK(value_of(problem, result.run, "y2") == Approx(3.75528).epsilon(1e-5));
  REQUIRE(result.constraints.size() == 2);
  CHECK(result.constraints[0].name == "g1");
  CHECK(result.constraints[0].holds);
  CHECK(result.constraints[1].margin == Approx(24.0 - 3.75528).epsilon(1e-5));
  CHECK(result.optimum_feasible());
}

}  // namespace tandem::testing::sellar_optimization
