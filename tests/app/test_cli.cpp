// The tandem command line as a user meets it: exit codes, help, version, and bad input (exit 2
// with a message naming the key).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/support/run_cli.hpp"

using tandem::testing::run_tandem;
using tandem::testing::source_path;
using tandem::testing::write_temp;

namespace {

const char* kItem =
    R"({"name": "a", "category": "empty", "mass_kg": 5, "x_m": 1, "y_m": 0, "z_m": 0})";

std::string mass_config(const std::string& item) {
  return std::string(R"({"mass": {"items": [)") + item + "]}}";
}

}  // namespace

TEST_CASE("help, version and list", "[cli]") {
  const auto help = run_tandem("--help");
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out,
             Catch::Contains("converge") && Catch::Contains("eval") && Catch::Contains("list"));
  const auto version = run_tandem("--version");
  CHECK(version.exit_code == 0);
  CHECK_THAT(version.out, Catch::Contains("0.1.0"));
  const auto list = run_tandem("list");
  CHECK(list.exit_code == 0);
  CHECK_THAT(list.out, Catch::Contains("mass") && Catch::Contains("cg.x_aft_m [m]"));
  CHECK(run_tandem("").exit_code == 2);
  CHECK(run_tandem("frobnicate").exit_code == 2);
}

TEST_CASE("converge writes a result JSON a script can read", "[cli]") {
  const std::string out = write_temp("", ".result.json");
  const auto run = run_tandem("-q converge " + source_path("configs/wigeon.json") + " -o " + out);
  REQUIRE(run.exit_code == 0);
  const auto result = nlohmann::json::parse(tandem::testing::read_file(out));
  CHECK(result["status"] == "converged");
  CHECK(result["all_constraints_hold"] == true);
  CHECK(result["outputs"].contains("cg.x_fwd_m"));
  CHECK(result["residual_history"].is_array());
  // A warm start from that result converges too.
  const auto warm =
      run_tandem("-q converge " + source_path("configs/wigeon.json") + " --warm-start " + out);
  CHECK(warm.exit_code == 0);
}

TEST_CASE("bad input exits 2 with the key named", "[cli][bad_input]") {
  const auto check = [](const std::string& config, const std::string& expected) {
    const auto run = run_tandem("converge " + write_temp(config));
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(expected));
  };
  check("{\"mass\": {\"items\": [\n", "malformed JSON at line 2");
  check(R"({"mass": {"items": []}})", "/mass/items: expected at least 1 element");
  check(R"({"mas": {}})", "/mas: unknown key \"mas\"; did you mean \"mass\"?");
  check(R"({"name": "x"})", "the config has no discipline section");
  check(mass_config(R"({"name": "a", "category": "empty", "mass_kg": 5, "x_m": 1, "y_m": 0})"),
        "/mass/items/0/z_m: missing required key");
  check(mass_config(
            R"({"name": "a", "category": "empty", "mass_kg": "5", "x_m": 1, "y_m": 0, "z_m": 0})"),
        "/mass/items/0/mass_kg: expected a number kg, got a string");
  check(mass_config(
            R"({"name": "a", "category": "empty", "mass_kg": -1, "x_m": 1, "y_m": 0, "z_m": 0})"),
        "/mass/items/0/mass_kg: value -1 kg is outside the allowed range [0, inf) kg");
  check(
      mass_config(
          R"({"name": "a", "category": "empty", "mass_kg": "NaN", "x_m": 1, "y_m": 0, "z_m": 0})"),
      "/mass/items/0/mass_kg: value NaN is not a finite number");
  check(mass_config(std::string(kItem) + R"(], "cg_margn_m": 0.1, "x": [)" + kItem),
        "unknown key \"cg_margn_m\"; did you mean \"cg_margin_m\"?");
  check(mass_config(kItem).insert(1, R"("solver": {"relaxation": 3}, )"),
        "/solver/relaxation: value 3 is outside the allowed range (0, 2]");
  const auto missing = run_tandem("converge /nonexistent/config.json");
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Catch::Contains("cannot open config file"));
  const auto unknown = run_tandem("eval wing_placment " + write_temp("{}"));
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("unknown discipline"));
}
