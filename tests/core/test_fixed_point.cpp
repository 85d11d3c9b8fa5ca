// Fixed-point solver and Model: the Sellar MDA (Sellar, Batill, Renaud 1996; the OpenMDAO
// reference problem), a divergent and a NaN-producing toy problem, and model assembly errors.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.hpp"
#include "core/fixed_point.hpp"
#include "core/model.hpp"
#include "tests/support/sellar.hpp"

using namespace tandem;

namespace {

using tandem::testing::SellarDiscipline1;
using tandem::testing::SellarDiscipline2;

// y = a x + b with x and y in the given units: two of them make a coupled linear pair.
class Linear final : public Component {
 public:
  Linear(std::string name, std::string in, std::string in_unit, std::string out,
         std::string out_unit, double factor, double offset)
      : Component(std::move(name), "y = a x + b", "linear"), factor_(factor), offset_(offset) {
    in_ = add_input({.name = std::move(in), .unit = std::move(in_unit)});
    out_ = add_output({.name = std::move(out), .unit = std::move(out_unit), .default_value = 1.0});
  }

 private:
  void do_compute(const Inputs& in, Outputs& out) const override {
    out[out_] = factor_ * in[in_] + offset_;
  }
  double factor_, offset_;
  InputId in_;
  OutputId out_;
};

// x = factor * x + offset, one self-coupled component: diverges for |factor| > 1, NaN for a NaN
// offset.
std::unique_ptr<Component> affine(double factor, double offset) {
  return std::make_unique<Linear>("affine", "x", "-", "x", "-", factor, offset);
}

// Reads a vector whose size its producer decides, and sums it.
class VectorSum final : public Component {
 public:
  VectorSum() : Component("vector_sum", "sum of a vector", "vector_sum") {
    in_ = add_input({.name = "v", .unit = "m", .size = kSizeOfProducer});
    out_ = add_output({.name = "sum", .unit = "m"});
  }

 private:
  void do_compute(const Inputs& in, Outputs& out) const override {
    double sum = 0.0;
    for (const double v : in.vector(in_)) sum += v;
    out[out_] = sum;
  }
  InputId in_;
  OutputId out_;
};

class VectorSource final : public Component {
 public:
  explicit VectorSource(std::string unit) : Component("vector_source", "a vector", "source") {
    out_ = add_output({.name = "v", .unit = std::move(unit), .size = 3});
  }

 private:
  void do_compute(const Inputs&, Outputs& out) const override {
    auto v = out.vector(out_);
    v[0] = 1.0;
    v[1] = 2.0;
    v[2] = 4.0;
  }
  OutputId out_;
};

struct Sellar {
  std::unique_ptr<Model> model;
  std::vector<double> values;
};

Sellar make_sellar() {
  std::vector<std::unique_ptr<Component>> components;
  components.push_back(std::make_unique<SellarDiscipline1>());
  components.push_back(std::make_unique<SellarDiscipline2>());
  Sellar s{std::make_unique<Model>(std::move(components)), {}};
  s.values = s.model->make_values();
  const auto set = [&](const char* name, double v) { s.values[s.model->variable(name).start] = v; };
  set("z1", 5.0);
  set("z2", 2.0);
  set("x1", 1.0);
  set("y2", 1.0);  // starting value of the coupling variable
  return s;
}

double value(const Sellar& s, const char* name) { return s.values[s.model->variable(name).start]; }

}  // namespace

TEST_CASE("Model assembly resolves parameters and coupling", "[core][model]") {
  const Sellar s = make_sellar();
  REQUIRE(s.model->parameters().size() == 3);  // z1, z2, x1
  REQUIRE(s.model->coupling().size() == 1);    // y2 is read by d1 before d2 produces it
  CHECK(s.model->variables()[s.model->coupling()[0]].spec.name == "y2");
}

TEST_CASE("Sellar MDA converges to the published fixed point", "[core][fixed_point]") {
  // Reference: OpenMDAO Sellar MDA at z = (5, 2), x1 = 1: y1 = 25.58830237, y2 = 12.05848815.
  Sellar s = make_sellar();
  FixedPointOptions options;
  options.absolute_tolerance = 1e-12;
  options.relative_tolerance = 1e-12;
  SECTION("plain Gauss-Seidel") {
    const auto result = solve_fixed_point(*s.model, s.values, options);
    REQUIRE(result.status == SolveStatus::converged);
    CHECK(result.iterations == 8);  // pinned: contraction rate about 0.03 per pass
    CHECK(value(s, "y1") == Approx(25.588302370).epsilon(1e-10));
    CHECK(value(s, "y2") == Approx(12.058488151).epsilon(1e-10));
    CHECK(result.residual_history.size() == result.iterations);
    CHECK(result.worst_variable == "y2");
  }
  SECTION("Aitken acceleration converges in fewer passes") {
    options.aitken = true;
    const auto result = solve_fixed_point(*s.model, s.values, options);
    REQUIRE(result.status == SolveStatus::converged);
    CHECK(result.iterations == 5);  // pinned
    CHECK(value(s, "y1") == Approx(25.588302370).epsilon(1e-10));
    CHECK(value(s, "y2") == Approx(12.058488151).epsilon(1e-10));
  }
  SECTION("Anderson acceleration converges in Aitken's passes") {
    // One coupling variable: both are then secant steps on the residual.
    options.anderson = true;
    const auto result = solve_fixed_point(*s.model, s.values, options);
    REQUIRE(result.status == SolveStatus::converged);
    CHECK(result.iterations == 5);  // pinned
    CHECK(value(s, "y1") == Approx(25.588302370).epsilon(1e-10));
    CHECK(value(s, "y2") == Approx(12.058488151).epsilon(1e-10));
  }
  SECTION("under-relaxation converges too, more slowly") {
    options.relaxation = 0.5;
    const auto result = solve_fixed_point(*s.model, s.values, options);
    REQUIRE(result.status == SolveStatus::converged);
    CHECK(result.iterations > 8);
    CHECK(value(s, "y2") == Approx(12.058488151).epsilon(1e-10));
  }
  SECTION("too few iterations is a status, not an exception") {
    options.max_iterations = 2;
    const auto result = solve_fixed_point(*s.model, s.values, options);
    CHECK(result.status == SolveStatus::max_iterations);
    CHECK(result.iterations == 2);
  }
}

TEST_CASE("Divergent and non-finite problems return their statuses", "[core][fixed_point]") {
  FixedPointOptions options;
  options.max_iterations = 200;
  SECTION("x = 3 x + 1 diverges") {
    std::vector<std::unique_ptr<Component>> c;
    c.push_back(affine(3.0, 1.0));
    const Model model(std::move(c));
    auto values = model.make_values();
    values[model.variable("x").start] = 1.0;
    const auto result = solve_fixed_point(model, values, options);
    CHECK(result.status == SolveStatus::diverged);
    CHECK(std::string(to_string(result.status)) == "diverged");
  }
  SECTION("Anderson solves x = 3 x + 1, which the plain iteration cannot") {
    // An affine map in one unknown: the secant step of the second pass lands on x = -0.5.
    std::vector<std::unique_ptr<Component>> c;
    c.push_back(affine(3.0, 1.0));
    const Model model(std::move(c));
    auto values = model.make_values();
    values[model.variable("x").start] = 1.0;
    options.anderson = true;
    const auto result = solve_fixed_point(model, values, options);
    CHECK(result.status == SolveStatus::converged);
    CHECK(result.iterations == 3);  // x0, the secant step to -0.5, the pass that confirms it
    CHECK(values[model.variable("x").start] == Approx(-0.5).epsilon(1e-12));
  }
  SECTION("a NaN output is caught by the component check as an analysis failure") {
    std::vector<std::unique_ptr<Component>> c;
    c.push_back(affine(0.5, std::nan("")));
    const Model model(std::move(c));
    auto values = model.make_values();
    values[model.variable("x").start] = 1.0;
    const auto result = solve_fixed_point(model, values, options);
    CHECK(result.status == SolveStatus::analysis_failed);
    CHECK(result.failed_component == "affine");
    CHECK_THAT(result.message, Catch::Contains("output x is not finite"));
  }
  SECTION("overflow to infinity is non_finite or diverged, never converged") {
    std::vector<std::unique_ptr<Component>> c;
    c.push_back(affine(1e300, 0.0));
    const Model model(std::move(c));
    auto values = model.make_values();
    values[model.variable("x").start] = 1e10;
    const auto result = solve_fixed_point(model, values, options);
    CHECK_FALSE(result.converged());
  }
  SECTION("a stalled iteration (x = -x oscillates) is reported as stalled") {
    std::vector<std::unique_ptr<Component>> c;
    c.push_back(affine(-1.0, 0.0));
    const Model model(std::move(c));
    auto values = model.make_values();
    values[model.variable("x").start] = 1.0;
    const auto result = solve_fixed_point(model, values, options);
    CHECK(result.status == SolveStatus::stalled);
    CHECK(result.iterations == options.stall_limit + 1);
  }
}

TEST_CASE("A coupled input outside its range stops the solve with the variable named",
          "[core][component]") {
  Sellar s = make_sellar();
  s.values[s.model->variable("z1").start] = 0.0;
  s.values[s.model->variable("z2").start] = -50.0;  // y1 becomes negative: sqrt domain
  const auto result = solve_fixed_point(*s.model, s.values, FixedPointOptions{});
  CHECK(result.status == SolveStatus::analysis_failed);
  CHECK(result.failed_component == "d2");
  CHECK_THAT(result.message, Catch::Contains("input y1 = ") && Catch::Contains("[0, inf)"));
}

TEST_CASE("An output produced twice is rejected at assembly", "[core][model]") {
  std::vector<std::unique_ptr<Component>> c;
  c.push_back(std::make_unique<SellarDiscipline1>());
  c.push_back(std::make_unique<SellarDiscipline1>());
  REQUIRE_THROWS_WITH(Model(std::move(c)),
                      Catch::Contains("output y1 is produced by both d1 and d1"));
}

TEST_CASE("Solver options are validated", "[core][fixed_point]") {
  FixedPointOptions options;
  CHECK(options.validate().empty());
  options.relaxation = 0.0;
  CHECK_THAT(options.validate(), Catch::Contains("relaxation"));
  options = {};
  options.absolute_tolerance = 0.0;
  options.relative_tolerance = 0.0;
  CHECK_THAT(options.validate(), Catch::Contains("tolerance"));
  options = {};
  options.max_iterations = 0;
  CHECK_THAT(options.validate(), Catch::Contains("max_iterations"));
  options = {};
  options.anderson = true;
  CHECK(options.validate().empty());
  options.aitken = true;
  CHECK_THAT(options.validate(), Catch::Contains("aitken and anderson"));
  options = {};
  options.anderson_depth = 0;
  CHECK_THAT(options.validate(), Catch::Contains("anderson_depth"));
}

TEST_CASE("Post-convergence components run once, after the fixed point", "[core][model]") {
  // d1, d2 iterate; a third component reading y1 runs only after convergence.
  class Square final : public Component {
   public:
    Square() : Component("square", "z = y1^2", "square") {
      y1_ = add_input({.name = "y1", .unit = "-"});
      z_ = add_output({.name = "z", .unit = "-"});
    }

   private:
    void do_compute(const Inputs& in, Outputs& out) const override { out[z_] = in[y1_] * in[y1_]; }
    InputId y1_;
    OutputId z_;
  };
  std::vector<std::unique_ptr<Component>> c;
  c.push_back(std::make_unique<SellarDiscipline1>());
  c.push_back(std::make_unique<SellarDiscipline2>());
  c.push_back(std::make_unique<Square>());
  const Model model(std::move(c), 2);
  CHECK(model.loop_size() == 2);
  auto values = model.make_values();
  for (const auto* name : {"z1", "z2", "x1", "y2"}) values[model.variable(name).start] = 1.0;
  values[model.variable("z1").start] = 5.0;
  values[model.variable("z2").start] = 2.0;
  const auto result = solve_fixed_point(model, values, FixedPointOptions{});
  REQUIRE(result.converged());
  CHECK(std::isnan(values[model.variable("z").start]));  // not run inside the loop
  model.run_post(values);
  const double y1 = values[model.variable("y1").start];
  CHECK(values[model.variable("z").start] == Approx(y1 * y1));
  // An iterated component may not read what only a post-convergence one produces.
  std::vector<std::unique_ptr<Component>> wrong;
  wrong.push_back(std::make_unique<SellarDiscipline1>());
  wrong.push_back(std::make_unique<SellarDiscipline2>());
  REQUIRE_THROWS_WITH(Model(std::move(wrong), 1),
                      Catch::Contains("d1 reads y2, which only the post-convergence analysis d2"));
}

TEST_CASE("The residual is relative: its history does not depend on the units",
          "[core][fixed_point]") {
  // x = 0.5 y + 1, y = 0.5 x + 2 (x, y in m), and the same pair with y in mm.
  const auto solve = [](double y_scale) {
    std::vector<std::unique_ptr<Component>> c;
    const std::string unit = y_scale == 1.0 ? "m" : "mm";
    c.push_back(std::make_unique<Linear>("first", "y", unit, "x", "m", 0.5 / y_scale, 1.0));
    c.push_back(
        std::make_unique<Linear>("second", "x", "m", "y", unit, 0.5 * y_scale, 2.0 * y_scale));
    const Model model(std::move(c));
    auto values = model.make_values();
    values[model.variable("y").start] = 10.0 * y_scale;
    FixedPointOptions options;
    options.absolute_tolerance = 0.0;
    options.relative_tolerance = 1e-12;
    return solve_fixed_point(model, values, options);
  };
  const auto metres = solve(1.0);
  const auto millimetres = solve(1000.0);
  REQUIRE(metres.converged());
  REQUIRE(millimetres.converged());
  CHECK(metres.iterations == millimetres.iterations);
  REQUIRE(metres.residual_history.size() == millimetres.residual_history.size());
  for (std::size_t i = 0; i < metres.residual_history.size(); ++i) {
    CHECK(metres.residual_history[i] == Approx(millimetres.residual_history[i]).epsilon(1e-12));
  }
}

TEST_CASE("Assembly compares units and sizes inputs from their producer", "[core][model]") {
  SECTION("a vector input takes its producer's size") {
    std::vector<std::unique_ptr<Component>> c;
    c.push_back(std::make_unique<VectorSource>("m"));
    c.push_back(std::make_unique<VectorSum>());
    const Model model(std::move(c));
    auto values = model.make_values();
    model.run(values);
    CHECK(values[model.variable("sum").start] == 7.0);
  }
  SECTION("a unit that differs from the producer's is refused, naming both") {
    std::vector<std::unique_ptr<Component>> c;
    c.push_back(std::make_unique<VectorSource>("mm"));
    c.push_back(std::make_unique<VectorSum>());
    CHECK_THROWS_WITH(Model(std::move(c)),
                      Catch::Contains("vector_sum reads v in [m]") &&
                          Catch::Contains("vector_source produces it in [mm]"));
  }
  SECTION("a size from a producer that does not exist is refused") {
    std::vector<std::unique_ptr<Component>> c;
    c.push_back(std::make_unique<VectorSum>());
    CHECK_THROWS_WITH(Model(std::move(c)),
                      Catch::Contains("no discipline of the model produces it"));
  }
}

namespace {

// y = value of its input, counting its evaluations: a probe of PassMemo (only a test component
// keeps a count).
class CountedCopy final : public Component {
 public:
  CountedCopy(std::string in, std::string out)
      : Component("counted_" + out, "y = x, counted", "counted") {
    in_ = add_input({.name = std::move(in), .unit = "-"});
    out_ = add_output({.name = std::move(out), .unit = "-", .default_value = 0.0});
  }
  mutable int calls = 0;

 private:
  void do_compute(const Inputs& in, Outputs& out) const override {
    ++calls;
    out[out_] = in[in_];
  }
  InputId in_;
  OutputId out_;
};

}  // namespace

TEST_CASE("A pass spares a component whose inputs have not changed, with the same values",
          "[core][model][fixed_point]") {
  // reader: z = 2 y + 1 reads y before the counted copy of the parameter p produces it (y is a
  // coupling variable), so the solver relaxes y between passes.
  std::vector<std::unique_ptr<Component>> components;
  components.push_back(std::make_unique<Linear>("reader", "y", "-", "z", "-", 2.0, 1.0));
  auto counted = std::make_unique<CountedCopy>("p", "y");
  const CountedCopy& probe = *counted;
  components.push_back(std::move(counted));
  const Model model(std::move(components));
  std::vector<double> start = model.make_values();
  start[model.variable("p").start] = 3.0;
  start[model.variable("y").start] = 0.0;

  SECTION("the copy runs once; its output is written back after the relaxation moved it") {
    FixedPointOptions options;
    options.relaxation = 0.5;  // y: 0 -> 1.5 relaxed; the spared copy must give 3 again
    std::vector<double> values = start;
    const auto result = solve_fixed_point(model, values, options);
    REQUIRE(result.status == SolveStatus::converged);
    CHECK(probe.calls == 1);
    CHECK(values[model.variable("y").start] == 3.0);
    CHECK(values[model.variable("z").start] == Approx(7.0).epsilon(1e-9));
    CHECK(result.iterations > 2);
  }
  SECTION("a pass with the memo gives the bits of a pass without it") {
    std::vector<double> plain = start, memoised = start;
    PassMemo memo(model);
    for (int pass = 0; pass < 3; ++pass) {
      model.run(plain);
      model.run(memoised, memo);
      CHECK(plain == memoised);
    }
    CHECK(memo.skipped() == 3);  // the copy in passes 2 and 3, the reader in pass 3
  }
  SECTION("a changed input, even -0 for 0, runs the component again") {
    PassMemo memo(model);
    std::vector<double> values = start;
    model.run(values, memo);
    values[model.variable("p").start] = 4.0;
    model.run(values, memo);
    CHECK(values[model.variable("y").start] == 4.0);
    values[model.variable("p").start] = 0.0;
    model.run(values, memo);
    values[model.variable("p").start] = -0.0;
    model.run(values, memo);
    CHECK(std::signbit(values[model.variable("y").start]));
    CHECK(memo.skipped() == 0);
  }
}

namespace {

// x_next = x - 1 on an input x in [0, inf): from 1.5 the third pass reads x = -0.5.
class CountDown final : public Component {
 public:
  CountDown() : Component("count_down", "x - 1", "count_down") {
    in_ = add_input({.name = "x", .unit = "-", .bounds = non_negative()});
    parameter_ = add_input({.name = "p", .unit = "-", .bounds = non_negative()});
    out_ = add_output({.name = "x", .unit = "-", .default_value = 1.5});
  }

 private:
  void do_compute(const Inputs& in, Outputs& out) const override {
    out[out_] = in[in_] - 1.0 + 0.0 * in[parameter_];
  }
  InputId in_, parameter_;
  OutputId out_;
};

}  // namespace

TEST_CASE("A memoised pass checks the range of an input that changed since the last call",
          "[core][model][fixed_point]") {
  // The first call checks every input; later calls re-check only the changed ones (the
  // parameter p passed once and keeps its bits), and a changed one out of range stops the run
  // with compute()'s own message.
  std::vector<std::unique_ptr<Component>> c;
  c.push_back(std::make_unique<CountDown>());
  const Model model(std::move(c));
  auto values = model.make_values();
  values[model.variable("x").start] = 1.5;
  values[model.variable("p").start] = 2.0;
  const auto result = solve_fixed_point(model, values, FixedPointOptions{});
  CHECK(result.status == SolveStatus::analysis_failed);
  CHECK(result.iterations == 3);
  CHECK(result.failed_component == "count_down");
  CHECK_THAT(result.message, Catch::Contains("input x = -0.5") && Catch::Contains("[0, inf)"));
}
