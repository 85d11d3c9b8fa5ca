// tandem eval hover_controllability: the Wigeon example, uncontrollable inputs and bad input.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/hover_fixtures.hpp"
#include "tests/support/run_cli.hpp"

using namespace tandem;
using namespace tandem::hover;
using namespace tandem::testing::hover_fixtures;

namespace {

// tandem's exit code for an evaluation with a violated constraint (architecture.md).
constexpr int kExitConstraintViolated = 4;

nlohmann::json eval_cli(const nlohmann::json& section, int expected_exit = 0) {
  const auto result = tandem::testing::run_tandem("eval hover_controllability " +
                                                  tandem::testing::write_temp(section.dump()));
  INFO(result.err);
  REQUIRE(result.exit_code == expected_exit);
  return nlohmann::json::parse(result.out)["outputs"];
}

}  // namespace

TEST_CASE("tandem eval hover_controllability runs the Wigeon example", "[hover][cli]") {
  const auto result = tandem::testing::run_tandem(
      "eval hover_controllability " +
      tandem::testing::source_path("configs/eval/hover_controllability.json"));
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  const auto json = nlohmann::json::parse(result.out);
  CHECK(json["status"] == "evaluated");
  const auto& out = json["outputs"];
  // wigeon.md section 2: about 714 at x_cg = 2.604 m; ours to full precision (the thrust is
  // 3745 N per rotor to the last bits of the thrust-to-weight ratio that fixes it).
  CHECK(out["hover.acai_nominal"].get<double>() == Approx(714.0087486670302).epsilon(1e-10));
  CHECK(out["hover.max_thrust_per_rotor_n"].get<double>() == Approx(3745.0).epsilon(1e-14));
  CHECK(out["hover.controllable"] == 1.0);
  CHECK(out["hover.single_failure_acai"].size() == 12);
  CHECK(out["hover.worst_single_failure_acai"].get<double>() > 0.0);
}

TEST_CASE("tandem eval hover_controllability: k_mu = 0 and too heavy are not controllable",
          "[hover][cli]") {
  SECTION("k_mu = 0") {
    auto section = hexacopter_section();
    section["torque_coefficient_m"] = 0.0;
    const auto out = eval_cli(section, kExitConstraintViolated);
    CHECK(out["hover.acai_nominal"].get<double>() <= 0.0);
    CHECK(out["hover.controllable"] == 0.0);
  }
  SECTION("weight above the total thrust") {
    // 36.75 N of thrust against the weight of 4 kg, 39.2 N.
    const auto out = eval_cli(hexacopter_section(36.75 / 39.2), kExitConstraintViolated);
    CHECK(out["hover.acai_nominal"].get<double>() < 0.0);
    CHECK(out["hover.controllable"] == 0.0);
  }
}

TEST_CASE("tandem eval hover_controllability rejects bad input with exit 2", "[hover][cli]") {
  const auto base = hexacopter_section();
  const auto expect = [&](const nlohmann::json& input, const std::string& key) {
    const auto result = tandem::testing::run_tandem("eval hover_controllability " +
                                                    tandem::testing::write_temp(input.dump()));
    INFO(result.err);
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Catch::Contains(key));
  };
  SECTION("empty rotor list") {
    auto input = base;
    input["rotors"] = nlohmann::json::array();
    expect(input, "/rotors");
  }
  SECTION("fewer than 4 rotors") {
    auto input = base;
    input["rotors"].erase(3);
    input["rotors"].erase(2);
    input["rotors"].erase(1);
    expect(input, "at least 4");
  }
  SECTION("negative torque coefficient") {
    auto input = base;
    input["torque_coefficient_m"] = -0.1;
    expect(input, "/torque_coefficient_m");
  }
  SECTION("spin 2") {
    auto input = base;
    input["rotors"][0]["spin"] = 2;
    expect(input, "/rotors/0/spin");
  }
  SECTION("NaN mass") {
    auto input = base;
    input["coupled"]["mass.mtom_kg"] = "NaN";
    expect(input, "/coupled/mass.mtom_kg");
  }
  SECTION("unknown key") {
    auto input = base;
    input["rotors"][0]["colour"] = "red";
    expect(input, "/rotors/0/colour");
  }
  SECTION("missing CG") {
    auto input = base;
    input["coupled"].erase("cg.hover_x_fwd_m");
    expect(input, "cg.hover_x_fwd_m");
  }
}
