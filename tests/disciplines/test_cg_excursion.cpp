// CG excursion discipline (paper section II, Fig 2): loading diagram and CG envelope.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/mass/cg_excursion_component.hpp"
#include "disciplines/mass/mass_component.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::mass;
using tandem::testing::error_of;
using tandem::testing::run_tandem;
using tandem::testing::source_path;
using tandem::testing::write_temp;

namespace {

// A converged problem of mass and cg_excursion (the run order of disciplines/all.cpp).
struct Solved {
  Problem problem;
  RunResult run;
  std::vector<double> operator[](const std::string& name) const {
    const auto& info = problem.model->variable(name);
    return {run.values.begin() + static_cast<long>(info.start),
            run.values.begin() + static_cast<long>(info.start + info.spec.size)};
  }
  double scalar(const std::string& name) const { return (*this)[name].at(0); }
};

Solved solve(const nlohmann::json& config) {
  Registry registry;
  registry.add(mass_discipline());
  registry.add(cg_excursion_discipline());
  Problem problem = assemble_problem(registry, ConfigDocument::from_json(config, "test"));
  RunResult run = converge(problem, problem.start);
  return {std::move(problem), std::move(run)};
}

Solved solve_file(const std::string& relative) {
  return solve(nlohmann::json::parse(tandem::testing::read_file(source_path(relative))));
}

// The small aircraft of tests/disciplines/test_mass.cpp (every number there computed by hand).
const nlohmann::json kSmallItems = nlohmann::json::parse(R"([
  {"name": "structure", "category": "empty", "mass_kg": 600, "x_m": 3, "y_m": 0, "z_m": 1},
  {"name": "wing", "category": "empty", "mass_kg": 200, "x_m": 5, "y_m": 0, "z_m": 2,
   "ixx_kg_m2": 100},
  {"name": "battery", "category": "battery", "mass_kg": 200, "x_m": 2, "y_m": 0, "z_m": 0.5},
  {"name": "pilot", "category": "pilot", "mass_kg": 100, "x_m": 1, "y_m": 0, "z_m": 1},
  {"name": "p1", "category": "passenger", "row": 1, "mass_kg": 100, "x_m": 2, "y_m": 0.5,
   "z_m": 1},
  {"name": "p2", "category": "passenger", "row": 2, "mass_kg": 100, "x_m": 4, "y_m": -0.5,
   "z_m": 1},
  {"name": "bags", "category": "luggage", "mass_kg": 50, "x_m": 6, "y_m": 0, "z_m": 0.5}])");

// Three items: the structure, a pilot and one passenger. By hand: the base state is the
// structure, 800 kg at x 3, z 1. After the pilot (100 kg at 1, z 1.5): 900 kg, x = 2500/900,
// z = 950/900. After the passenger (100 kg at 4, z 0.5): 1000 kg, x = 2900/1000, z = 1000/1000.
const char* kThreeItems = R"({
  "items": [
    {"name": "structure", "category": "empty", "mass_kg": 800, "x_m": 3, "y_m": 0, "z_m": 1},
    {"name": "pilot", "category": "pilot", "mass_kg": 100, "x_m": 1, "y_m": 0, "z_m": 1.5},
    {"name": "seat", "category": "passenger", "row": 1, "mass_kg": 100, "x_m": 4, "y_m": 0,
     "z_m": 0.5}],
  "loading_order": ["pilot", "passengers"],
  "boarding_orders": ["front_to_back"]})";

// The golden outputs of the combined component before the split (origin in the file's note).
const nlohmann::json& golden() {
  static const nlohmann::json g = nlohmann::json::parse(
      tandem::testing::read_file(source_path("tests/data/cg_excursion_golden_927b39a.json")));
  return g;
}

// Every golden output, compared to the last bit.
void check_bit_identical(const Solved& s, const nlohmann::json& expected) {
  for (const auto& [name, value] : expected.items()) {
    INFO(name);
    const auto got = s[name];
    if (value.is_array()) {
      REQUIRE(got.size() == value.size());
      for (std::size_t k = 0; k < got.size(); ++k) CHECK(got[k] == value[k].get<double>());
    } else {
      CHECK(got.at(0) == value.get<double>());
    }
  }
}

const auto kEpsilon = 1e-14;

}  // namespace

TEST_CASE("Three items by hand: loading diagram, envelope and its loading states",
          "[cg_excursion]") {
  const auto eval = run_tandem("eval cg_excursion " + write_temp(kThreeItems));
  REQUIRE(eval.exit_code == 0);
  const auto out = nlohmann::json::parse(eval.out)["outputs"];
  const auto value = [&](const char* name) { return out[name].get<double>(); };
  CHECK(value("cg.x_oem_m") == Approx(3.0).epsilon(kEpsilon));
  CHECK(value("cg.x_mtom_m") == Approx(2.9).epsilon(kEpsilon));
  CHECK(value("cg.z_mtom_m") == Approx(1.0).epsilon(kEpsilon));
  CHECK(value("cg.x_fwd_m") == Approx(2500.0 / 900.0).epsilon(kEpsilon));
  CHECK(value("cg.mass_at_fwd_kg") == Approx(900.0).epsilon(kEpsilon));
  CHECK(value("cg.x_aft_m") == Approx(2.9).epsilon(kEpsilon));
  CHECK(value("cg.mass_at_aft_kg") == Approx(1000.0).epsilon(kEpsilon));
  CHECK(value("cg.z_m") == Approx(950.0 / 900.0).epsilon(kEpsilon));
  const auto x = out["cg.loading.front_to_back.x_m"].get<std::vector<double>>();
  const auto m = out["cg.loading.front_to_back.mass_kg"].get<std::vector<double>>();
  REQUIRE(x.size() == 3);
  CHECK(x[0] == Approx(3.0).epsilon(kEpsilon));
  CHECK(x[1] == Approx(2500.0 / 900.0).epsilon(kEpsilon));
  CHECK(x[2] == Approx(2.9).epsilon(kEpsilon));
  CHECK(m == std::vector<double>{800.0, 900.0, 1000.0});
  // One position per stand-alone item: the hover CG is the cruise CG.
  CHECK(value("cg.hover_x_fwd_m") == value("cg.x_fwd_m"));
  CHECK(value("cg.hover_x_mtom_m") == value("cg.x_mtom_m"));
  CHECK_FALSE(out.contains("cg.loading.back_to_front.x_m"));

  // The passenger named as an item is the same one-item step as the "passengers" category.
  auto by_name = nlohmann::json::parse(kThreeItems);
  by_name["loading_order"] = {"seat", "pilot"};
  by_name["cg_margin_m"] = 0.1;
  const auto reversed = run_tandem("eval cg_excursion " + write_temp(by_name.dump()));
  REQUIRE(reversed.exit_code == 0);
  const auto r = nlohmann::json::parse(reversed.out)["outputs"];
  // After the passenger: 900 kg at 2800/900 (the aft end); then the pilot: 1000 kg at 2.9.
  CHECK(r["cg.x_aft_m"].get<double>() == Approx(2800.0 / 900.0 + 0.1).epsilon(kEpsilon));
  CHECK(r["cg.mass_at_aft_kg"].get<double>() == 900.0);
  CHECK(r["cg.x_fwd_m"].get<double>() == Approx(2.9 - 0.1).epsilon(kEpsilon));
  CHECK(r["cg.mass_at_fwd_kg"].get<double>() == 1000.0);
}

TEST_CASE("mass then cg_excursion gives the combined component's outputs to the last bit",
          "[cg_excursion][golden]") {
  SECTION("Wigeon, calibrated positions") {
    const Solved s = solve_file("tests/data/wigeon_mass_calibrated.json");
    REQUIRE(s.run.solve.converged());
    check_bit_identical(s, golden()["wigeon_mass_calibrated"]);
  }
  SECTION("Wigeon, design-code positions") {
    const Solved s = solve_file("tests/data/wigeon_mass_design_code.json");
    REQUIRE(s.run.solve.converged());
    check_bit_identical(s, golden()["wigeon_mass_design_code"]);
  }
  SECTION("small aircraft") {
    const Solved s =
        solve({{"mass", {{"items", kSmallItems}}}, {"cg_excursion", nlohmann::json::object()}});
    REQUIRE(s.run.solve.converged());
    check_bit_identical(s, golden()["small_aircraft"]);
  }
}

TEST_CASE("Stand-alone items give the same envelope as the items of a mass section",
          "[cg_excursion]") {
  const Solved model =
      solve({{"mass", {{"items", kSmallItems}}}, {"cg_excursion", nlohmann::json::object()}});
  nlohmann::json own = kSmallItems;
  own[1].erase("ixx_kg_m2");  // inertia is the mass discipline's
  const Solved alone = solve({{"cg_excursion", {{"items", own}}}});
  for (const char* name : {"cg.x_fwd_m", "cg.x_aft_m", "cg.z_m", "cg.x_oem_m", "cg.x_mtom_m",
                           "cg.mass_at_fwd_kg", "cg.mass_at_aft_kg"}) {
    INFO(name);
    CHECK(alone.scalar(name) == model.scalar(name));
  }
  CHECK(alone["cg.loading.back_to_front.x_m"] == model["cg.loading.back_to_front.x_m"]);
  // By hand (test_mass.cpp): forward end after row 1 front to back, 1250 kg; aft end after
  // the luggage, 1050 kg.
  CHECK(model.scalar("cg.mass_at_fwd_kg") == 1250.0);
  CHECK(model.scalar("cg.mass_at_aft_kg") == 1050.0);
}

TEST_CASE("Hover and cruise positions: the envelope is the cruise one, the hover CG is its own",
          "[cg_excursion][mass]") {
  // A rotor 100 kg at x 1 in hover tilts forward to x 0.8 in cruise (and z 1.4 to 1.0).
  nlohmann::json items = kSmallItems;
  items.push_back({{"name", "rotor"},
                   {"category", "empty"},
                   {"mass_kg", 100},
                   {"x_m", 1.0},
                   {"y_m", 0},
                   {"z_m", 1.4},
                   {"cruise_x_m", 0.8},
                   {"cruise_z_m", 1.0}});
  const Solved s =
      solve({{"mass", {{"items", items}}}, {"cg_excursion", nlohmann::json::object()}});
  REQUIRE(s.run.solve.converged());
  // MTOM 1450 kg; cruise x = (4200 + 80) / 1450, hover x = (4200 + 100) / 1450.
  CHECK(s.scalar("cg.x_mtom_m") == Approx(4280.0 / 1450.0).epsilon(kEpsilon));
  CHECK(s.scalar("cg.hover_x_mtom_m") == Approx(4300.0 / 1450.0).epsilon(kEpsilon));
  // z at MTOM: the small aircraft's 1425 kg m plus 100 (cruise) or 140 (hover).
  CHECK(s.scalar("cg.z_mtom_m") == Approx(1525.0 / 1450.0).epsilon(kEpsilon));
  CHECK(s.scalar("cg.hover_z_mtom_m") == Approx(1565.0 / 1450.0).epsilon(kEpsilon));
  // Envelope: forward end after row 1 (1350 kg): cruise (3800 + 80) / 1350, hover 3900 / 1350.
  CHECK(s.scalar("cg.x_fwd_m") == Approx(3880.0 / 1350.0).epsilon(kEpsilon));
  CHECK(s.scalar("cg.hover_x_fwd_m") == Approx(3900.0 / 1350.0).epsilon(kEpsilon));
  CHECK(s["mass.items.hover_x_m"].back() == 1.0);
  CHECK(s["mass.items.cruise_x_m"].back() == 0.8);
  CHECK(s["mass.items.cruise_y_m"].back() == 0.0);  // defaults to the hover y
}

TEST_CASE("Bad loading orders exit 2 naming the pointer", "[cg_excursion][bad_input]") {
  const auto three = nlohmann::json::parse(kThreeItems);
  const auto message = [&](const nlohmann::json& order) {
    auto input = three;
    input["loading_order"] = order;
    const auto result = run_tandem("eval cg_excursion " + write_temp(input.dump()));
    CHECK(result.exit_code == 2);
    return result.err;
  };
  CHECK_THAT(message({"pilot", "cargo"}), Catch::Contains("/loading_order/1") &&
                                              Catch::Contains("\"cargo\"") &&
                                              Catch::Contains("names no category and no item"));
  CHECK_THAT(message(nlohmann::json::array()),
             Catch::Contains("/loading_order") && Catch::Contains("the loading order is empty"));
  CHECK_THAT(message({"pilot", "passengers", "pilot"}),
             Catch::Contains("/loading_order/2") &&
                 Catch::Contains("item \"pilot\" is loaded twice in this order"));
  CHECK_THAT(message({"seat", "passengers"}),
             Catch::Contains("/loading_order/1") &&
                 Catch::Contains("item \"seat\" is loaded twice in this order (by step \"seat\" "
                                 "and by step \"passengers\")"));
  CHECK_THAT(message({"luggage"}), Catch::Contains("/loading_order/0") &&
                                       Catch::Contains("has no item of that category"));
  CHECK_THAT(message({"structure"}),
             Catch::Contains("/loading_order/0") && Catch::Contains("not a loading step"));
  CHECK_THAT(message({42}), Catch::Contains("/loading_order/0") && Catch::Contains("42"));

  // In a model, the same messages name the cg_excursion section.
  const auto in_model = [](const nlohmann::json& cg_section) {
    return error_of([&] {
      (void)solve({{"mass", {{"items", kSmallItems}}}, {"cg_excursion", cg_section}});
    });
  };
  CHECK_THAT(in_model({{"loading_order", {"pilot", "p3"}}}),
             Catch::Contains("/cg_excursion/loading_order/1") && Catch::Contains("\"p3\""));
  CHECK_THAT(in_model({{"loading_order", {"p1", "passengers"}}}),
             Catch::Contains("/cg_excursion/loading_order/1") && Catch::Contains("loaded twice"));
  CHECK_THAT(in_model({{"boarding_orders", {"front_to_back", "front_to_back"}}}),
             Catch::Contains("/cg_excursion/boarding_orders/1") && Catch::Contains("twice"));
  CHECK_THAT(in_model({{"cg_margin_m", -0.1}}),
             Catch::Contains("/cg_excursion/cg_margin_m") && Catch::Contains("-0.1 m"));
  CHECK_THAT(in_model({{"items", kSmallItems}}), Catch::Contains("/cg_excursion/items") &&
                                                     Catch::Contains("belong to the mass section"));
  CHECK_THAT(error_of([] {
               (void)solve({{"cg_excursion", nlohmann::json::object()}});
             }),
             Catch::Contains("/cg_excursion/items") && Catch::Contains("needs items"));
  // The loading keys moved out of the mass section.
  CHECK_THAT(error_of([] {
               (void)solve({{"mass", {{"items", kSmallItems}, {"loading_order", {"pilot"}}}}});
             }),
             Catch::Contains("/mass/loading_order") &&
                 Catch::Contains("belongs to the \"cg_excursion\" section"));
}

TEST_CASE("The Wigeon stand-alone example gives the paper's envelope", "[cg_excursion][wigeon]") {
  // configs/eval/cg_excursion.json: the reference section 1 masses at the calibrated positions;
  // the paper's 2.541-2.609 m envelope (section II: a 7 cm range), tolerance 5e-4 as in
  // test_mass.cpp (3-4 digits quoted). The aft end is the back row boarded first: everything
  // aboard but the front row, 2784.1729 - 176 kg (the gear given as 111.3669 kg, 0.04 MTOM).
  const auto eval =
      run_tandem("eval cg_excursion " + tandem::testing::wigeon::eval_path("cg_excursion"));
  REQUIRE(eval.exit_code == 0);
  const auto out = nlohmann::json::parse(eval.out)["outputs"];
  CHECK(out["cg.x_fwd_m"].get<double>() == Approx(tandem::testing::wigeon::kCgFwd_m).epsilon(5e-4));
  CHECK(out["cg.x_aft_m"].get<double>() == Approx(tandem::testing::wigeon::kCgAft_m).epsilon(5e-4));
  CHECK(out["cg.mass_at_aft_kg"].get<double>() == Approx(2608.1729).epsilon(1e-12));
}

TEST_CASE("The Fig 2 loading study records the envelope and the diagrams", "[cg_excursion][cli]") {
  // configs/studies/fig02_loading.json on two battery positions: the design code's 0.5 m and the
  // calibrated 1.54 m, where the envelope is the eval example's (2.5409 m forward, Fig 2).
  auto study = nlohmann::json::parse(
      tandem::testing::read_file(source_path("configs/studies/fig02_loading.json")));
  study["base_config"] = tandem::testing::wigeon::eval_path("cg_excursion");
  study["inputs"] = {{{"name", "cg_excursion.items.battery.x_m"}, {"values", {0.5, 1.54}}}};
  const auto dir =
      std::filesystem::temp_directory_path() / ("tandem_fig02_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  study["database"] = (dir / "fig02.sqlite").string();
  const auto csv = (dir / "fig02.csv").string();
  const auto run =
      run_tandem("sweep --progress none -j 1 --csv " + csv + " " + write_temp(study.dump()));
  REQUIRE(run.exit_code == 0);
  std::istringstream lines(tandem::testing::read_file(csv));
  std::string header, first, second;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    return cells;
  };
  const auto names = split(header);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    REQUIRE(it != names.end());
    return static_cast<std::size_t>(it - names.begin());
  };
  for (const char* name : {"cg.x_aft_m", "cg.mass_at_fwd_kg", "cg.loading.front_to_back.x_m[4]",
                           "cg.loading.back_to_front.mass_kg[0]"}) {
    INFO(name);
    (void)column(name);
  }
  const auto calibrated = split(second);
  CHECK(std::stod(calibrated[column("cg_excursion.items.battery.x_m")]) == 1.54);
  CHECK(std::stod(calibrated[column("cg.x_fwd_m")]) == Approx(2.5409).epsilon(1e-4));
  CHECK(std::stod(calibrated[column("cg.x_aft_m")]) == Approx(2.6090).epsilon(1e-4));
  // The battery forward moves the whole envelope forward.
  CHECK(std::stod(split(first)[column("cg.x_aft_m")]) <
        std::stod(calibrated[column("cg.x_fwd_m")]));
  std::filesystem::remove_all(dir);
}
