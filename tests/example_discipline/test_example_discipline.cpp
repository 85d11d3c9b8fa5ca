// The example discipline of docs/adding_a_discipline.md, added to the engine's registry as the
// walk-through says and converged with the Wigeon (issue 20 item 4): if the walk-through stops
// working, this test stops compiling or fails.
#include <algorithm>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/all.hpp"
#include "tests/example_discipline/wing_loading.hpp"
#include "tests/example_discipline/wing_loading_component.hpp"
#include "tests/support/run_cli.hpp"

using namespace tandem;

namespace {

// Step 4 of the walk-through: the engine's list plus the new entry.
Registry registry_with_example() {
  Registry registry = make_registry();
  registry.add(example::wing_loading_discipline());
  return registry;
}

// configs/wigeon.json with a "wing_loading" section; the post-convergence analyses are left out
// (they do not shape the converged design this discipline reads).
nlohmann::json wigeon_with(const nlohmann::json& section) {
  auto config = ConfigDocument::load(testing::source_path("configs/wigeon.json"))->json();
  for (const char* post : {"stability_derivatives", "cruise_dynamics", "cruise_control"}) {
    config.erase(post);
  }
  config["wing_loading"] = section;
  return config;
}

struct Converged {
  Problem problem;
  RunResult run;
  double operator[](const std::string& name) const {
    return run.values[problem.model->variable(name).start];
  }
};

Converged converge_with(const Registry& registry, const nlohmann::json& section) {
  Problem problem =
      assemble_problem(registry, ConfigDocument::from_json(wigeon_with(section), "test"));
  RunResult run = converge(problem, problem.start);
  return {std::move(problem), std::move(run)};
}

const ConstraintResult& constraint(const RunResult& run, const std::string& name) {
  for (const auto& c : run.constraints) {
    if (c.name == name) return c;
  }
  FAIL("no constraint " << name);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("The example discipline's physics: W/S = m g / S", "[example]") {
  // 1000 kg on 10 m2 at g = 10 m/s2: 1000 N/m2, exactly.
  CHECK(example::wing_loading_n_m2(1000.0, 10.0, 10.0) == 1000.0);
}

TEST_CASE("The example discipline runs at its run position, inside the fixed point", "[example]") {
  const Registry registry = registry_with_example();
  const auto names = registry.names();
  const auto at = [&](const std::string& n) {
    return std::find(names.begin(), names.end(), n) - names.begin();
  };
  CHECK(at("wing_loading") == at("aileron") + 1);
  CHECK(at("wing_loading") == at("stability_derivatives") - 1);

  const Converged c = converge_with(registry, {{"max_wing_loading_n_m2", 1500.0}});
  REQUIRE(c.run.solve.converged());
  // It reads the converged aircraft by name: W/S of the converged MTOM and wing pair, to the
  // last bits (the same product and quotient).
  const double expected = c["mass.mtom_kg"] * c["flight.gravity_m_s2"] /
                          (c["wing.front_area_m2"] + c["wing.rear_area_m2"]);
  CHECK(c["loading.wing_loading_n_m2"] == Approx(expected).epsilon(1e-14));
  // The converged Wigeon: 2324.97 kg on 19.82 m2, about 1150 N/m2.
  CHECK(c["loading.wing_loading_n_m2"] == Approx(1150.3).epsilon(1e-4));
  const ConstraintResult& limit = constraint(c.run, "loading.wing_loading_limit");
  CHECK(limit.holds);
  CHECK(limit.margin == Approx(1500.0 - expected).epsilon(1e-12));
}

TEST_CASE("The example discipline's limit is a parameter: a lower one is violated", "[example]") {
  const Registry registry = registry_with_example();
  const Converged c = converge_with(registry, {{"max_wing_loading_n_m2", 1000.0}});
  REQUIRE(c.run.solve.converged());
  const ConstraintResult& limit = constraint(c.run, "loading.wing_loading_limit");
  CHECK_FALSE(limit.holds);
  CHECK(limit.margin == Approx(1000.0 - c["loading.wing_loading_n_m2"]).epsilon(1e-12));
  // Without the key, the declared default applies.
  const Converged d = converge_with(registry, nlohmann::json::object());
  CHECK(d["loading.max_wing_loading_n_m2"] == 1500.0);
}

TEST_CASE("The example discipline's bad input names the key, value, unit and range", "[example]") {
  const Registry registry = registry_with_example();
  try {
    (void)assemble_problem(registry, ConfigDocument::from_json(
                                         wigeon_with({{"max_wing_loading_n_m2", -5.0}}), "test"));
    FAIL("a negative limit was accepted");
  } catch (const InputError& error) {
    const std::string message = error.what();
    CHECK_THAT(message, Catch::Contains("/wing_loading/max_wing_loading_n_m2") &&
                            Catch::Contains("-5") && Catch::Contains("N/m2") &&
                            Catch::Contains("(0, inf)"));
  }
}

TEST_CASE("The shipped engine does not have the example discipline", "[example]") {
  const auto names = make_registry().names();
  CHECK(std::find(names.begin(), names.end(), "wing_loading") == names.end());
}
