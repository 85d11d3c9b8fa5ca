// The terminal summary of a run (core/summary): constraints ordered binding first, violated ones
// marked, design variables, key outputs by discipline, and --all printing everything.
#include <algorithm>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/summary.hpp"
#include "tests/support/run_cli.hpp"

using tandem::testing::run_tandem;
using tandem::testing::source_path;
using tandem::testing::write_temp;

namespace {

// A hand-checkable point: with a = 2, x = 2 a = 4, y = a + 1 = 3, z = a - 3 = -1.
class ToyComponent final : public tandem::Component {
 public:
  ToyComponent() : Component("toy_sizer", "x = 2 a, y = a + 1, z = a - 3", "toy") {
    a_ = add_input({.name = "toy.a", .unit = "m", .description = "the design input", .key = true});
    b_ = add_input({.name = "toy.b", .unit = "-", .description = "another input"});
    x_ = output("toy.x_m", "m", "twice a", true);
    y_ = output("toy.y", "-", "a + 1", true);
    z_ = output("toy.z", "-", "a - 3", true);
    hidden_ = output("toy.hidden", "-", "b itself, no key output");
    // Scaled margins: far 4 / 1 = 4; tight (3.1 - 3) / 3.1 = 0.032; sized 0; violated -1.
    add_constraint({.name = "toy.far", .variable = "toy.x_m", .lower = tandem::limit(1.0)});
    add_constraint({.name = "toy.tight", .variable = "toy.y", .upper = tandem::limit(3.1)});
    add_constraint(
        {.name = "toy.sized", .variable = "toy.x_m", .upper = tandem::limit(4.0), .sized = true});
    add_constraint({.name = "toy.violated", .variable = "toy.z", .lower = tandem::limit(0.0)});
  }

 private:
  void do_compute(const tandem::Inputs& in, tandem::Outputs& out) const override {
    out[x_] = 2.0 * in[a_];
    out[y_] = in[a_] + 1.0;
    out[z_] = in[a_] - 3.0;
    out[hidden_] = in[b_];
  }
  tandem::InputId a_, b_;
  tandem::OutputId x_, y_, z_, hidden_;
};

struct ToyRun {
  tandem::Problem problem;
  tandem::RunResult run;
};

ToyRun toy_run() {
  std::vector<std::unique_ptr<tandem::Component>> components;
  components.push_back(std::make_unique<ToyComponent>());
  tandem::Problem problem;
  problem.model = std::make_unique<tandem::Model>(std::move(components));
  problem.name = "toy";
  problem.start = problem.model->make_values();
  problem.start[problem.model->variable("toy.a").start] = 2.0;
  problem.start[problem.model->variable("toy.b").start] = 7.0;
  tandem::RunResult run = tandem::converge(problem, problem.start);
  return {std::move(problem), std::move(run)};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

// The line that starts, after the indent, with `status` and then names `constraint`.
bool has_row(const std::string& text, const std::string& status, const std::string& constraint) {
  for (const auto& line : lines_of(text)) {
    if (line.starts_with("  " + status) && line.find(" " + constraint + " ") != std::string::npos)
      return true;
  }
  return false;
}

}  // namespace

TEST_CASE("scaled margin: over the bound it is measured against, the margin itself at 0",
          "[summary]") {
  const tandem::ConstraintSpec spec{.name = "c", .variable = "v"};
  CHECK(tandem::scaled_margin(tandem::evaluate_constraint(spec, "-", 3.0, 1.0, 1e300)) ==
        Approx(2.0));  // (3 - 1) / 1
  CHECK(tandem::scaled_margin(tandem::evaluate_constraint(spec, "-", 3.0, -1e300, 4.0)) ==
        Approx(0.25));  // (4 - 3) / 4
  CHECK(tandem::scaled_margin(tandem::evaluate_constraint(spec, "-", 0.5, 0.0, 1e300)) ==
        Approx(0.5));  // bound 0: the margin
  // Both ends set: the nearer one, 10 - 9 = 1 over 10.
  CHECK(tandem::scaled_margin(tandem::evaluate_constraint(spec, "-", 9.0, 2.0, 10.0)) ==
        Approx(0.1));
}

TEST_CASE("the constraint table lists violated ones first, then binding ones", "[summary]") {
  const ToyRun toy = toy_run();
  REQUIRE(toy.run.solve.converged());
  std::vector<std::string> order;
  for (const auto* c : tandem::constraints_by_margin(toy.run.constraints)) order.push_back(c->name);
  CHECK(order == std::vector<std::string>{"toy.violated", "toy.sized", "toy.tight", "toy.far"});

  const std::string text = tandem::summary_text(toy.problem, toy.run);
  CHECK(lines_of(text).front() == "toy: converged after 1 iteration (last change 0)");
  CHECK(lines_of(text)[1] == "constraints: 3 hold (1 sized), 1 violated: toy.violated");
  CHECK(has_row(text, "VIOLATED", "toy.violated"));
  CHECK(has_row(text, "sized   ", "toy.sized"));
  CHECK(has_row(text, "ok      ", "toy.tight"));
  CHECK(text.find("toy.violated  ") < text.find("toy.sized "));
  CHECK(text.find("toy.sized ") < text.find("toy.tight "));
  // The far one (scaled margin 3 >= 0.05) is only counted.
  CHECK_FALSE(has_row(text, "ok      ", "toy.far"));
  CHECK_THAT(text, Catch::Contains("(1 more hold with a scaled margin of 0.05 or more; --all"));
}

TEST_CASE("design variables: parameters flagged key and those the caller names", "[summary]") {
  const ToyRun toy = toy_run();
  const std::string text = tandem::summary_text(toy.problem, toy.run);
  CHECK_THAT(text, Catch::Contains("  toy.a ") && !Catch::Contains("  toy.b "));
  const std::vector<std::string> named{"toy.b"};
  const std::string with_named =
      tandem::summary_text(toy.problem, toy.run, tandem::SummaryDetail::brief, named);
  CHECK_THAT(with_named, Catch::Contains("  toy.a ") && Catch::Contains("  toy.b "));
}

TEST_CASE("key outputs by discipline on one line, those a constraint checks first", "[summary]") {
  const ToyRun toy = toy_run();
  const std::string text = tandem::summary_text(toy.problem, toy.run);
  CHECK_THAT(text, Catch::Contains("\n  toy.x_m 4, toy.y 3, toy.z -1\n"));
  CHECK_THAT(text, !Catch::Contains("hidden"));
}

TEST_CASE("the full summary lists every constraint, output and parameter", "[summary]") {
  const ToyRun toy = toy_run();
  const std::string text = tandem::summary_text(toy.problem, toy.run, tandem::SummaryDetail::full);
  CHECK(has_row(text, "ok      ", "toy.far"));
  CHECK_THAT(text, !Catch::Contains("more hold"));
  for (const auto& info : toy.problem.model->variables()) {
    CHECK_THAT(text, Catch::Contains("    " + info.spec.name + " "));
  }
}

TEST_CASE("tandem converge: one screen for the Wigeon, --all for everything", "[summary][cli]") {
  const std::string config = source_path("configs/wigeon.json");
  const std::string brief_json = write_temp("", ".result.json");
  const auto brief = run_tandem("-q converge " + config + " -o " + brief_json);
  REQUIRE(brief.exit_code == 0);
  const auto lines = lines_of(brief.out);
  CHECK(lines.size() <= 45);
  CHECK_THAT(lines.front(), Catch::StartsWith("wigeon: converged after "));
  CHECK(lines[1] == "constraints: 33 hold (5 sized), none violated");
  for (const auto& line : lines) CHECK(line.size() <= tandem::kBriefWidth);

  const std::string all_json = write_temp("", ".result.json");
  const auto all = run_tandem("-q converge " + config + " --all -o " + all_json);
  REQUIRE(all.exit_code == 0);
  // The result JSON does not depend on the summary.
  CHECK(tandem::testing::read_file(all_json) == tandem::testing::read_file(brief_json));
  const auto result = nlohmann::json::parse(tandem::testing::read_file(all_json));
  for (const auto& [name, value] : result["outputs"].items()) {
    CHECK_THAT(all.out, Catch::Contains("    " + name + " "));
  }
  for (const auto& c : result["constraints"]) {
    CHECK_THAT(all.out, Catch::Contains(" " + c["name"].get<std::string>() + " "));
  }
  CHECK_THAT(run_tandem("converge --help").out, Catch::Contains("--all"));
}

TEST_CASE("tandem converge: a violated constraint leads the table, marked, exit 4",
          "[summary][cli]") {
  auto config =
      nlohmann::json::parse(tandem::testing::read_file(source_path("configs/wigeon.json")));
  config["wing_placement"]["required_static_margin"] = 0.2;  // the geometry gives 0.094
  const auto run = run_tandem("converge " + write_temp(config.dump()));
  CHECK(run.exit_code == 4);
  CHECK_THAT(run.out, Catch::Contains("1 violated: wing.static_stability\n"));
  const auto lines = lines_of(run.out);
  const auto header = std::find_if(lines.begin(), lines.end(), [](const std::string& line) {
    return line.starts_with("  status   constraint");
  });
  REQUIRE(header + 1 < lines.end());
  CHECK_THAT(*(header + 1), Catch::StartsWith("  VIOLATED wing.static_stability "));
}
