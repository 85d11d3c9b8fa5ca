// One aircraft away from the design point (issue 14): the Wigeon converged at other wing pairs and
// total areas, where every discipline must read the layout, the masses and the geometry of the
// design being converged, not the Wigeon's.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/problem.hpp"
#include "core/result.hpp"
#include "core/summary.hpp"
#include "core/units.hpp"
#include "disciplines/all.hpp"
#include "disciplines/tail/vertical_tail.hpp"
#include "disciplines/weights/fuselage_mass.hpp"
#include "disciplines/weights/tail_mass.hpp"
#include "disciplines/weights/wing_mass.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;

namespace {

struct Converged {
  Problem problem;
  RunResult run;
  double operator[](const std::string& name) const {
    return run.values[problem.model->variable(name).start];
  }
  std::vector<double> vector(const std::string& name) const {
    const VariableInfo& info = problem.model->variable(name);
    return {run.values.begin() + static_cast<long>(info.start),
            run.values.begin() + static_cast<long>(info.start + info.spec.size)};
  }
};

// configs/wigeon.json with one wing_placement input changed; the post-convergence analyses are
// left out (they read the converged design, they do not shape it).
Converged converge_wigeon(const std::string& key, double value) {
  auto config = ConfigDocument::load(tandem::testing::wigeon::config_path())->json();
  for (const char* post : {"stability_derivatives", "cruise_dynamics", "cruise_control"}) {
    config.erase(post);
  }
  config["wing_placement"][key] = value;
  Problem problem = assemble_problem(make_registry(), ConfigDocument::from_json(config, "test"));
  RunResult run = converge(problem, problem.start);
  return {std::move(problem), std::move(run)};
}

// The index of each mass item by name, in the order of configs/wigeon.json.
std::map<std::string, std::size_t> item_index() {
  const auto config = ConfigDocument::load(tandem::testing::wigeon::config_path())->json();
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < config["mass"]["items"].size(); ++i) {
    index[config["mass"]["items"][i]["name"].get<std::string>()] = i;
  }
  return index;
}

bool reads(const Converged& c, const std::string& component, const std::string& name) {
  for (const auto& entry : c.problem.model->components()) {
    if (entry->name() != component) continue;
    for (const auto& input : entry->inputs()) {
      if (input.name == name) return true;
    }
  }
  return false;
}

const char* const kRotors[] = {"front_port_1",      "front_port_3", "front_starboard_2",
                               "front_starboard_3", "rear_port_1",  "rear_starboard_3"};

}  // namespace

TEST_CASE("Every discipline reads the design being converged", "[integration][coupling]") {
  struct Design {
    const char* key;
    double value;
  };
  const Converged base = converge_wigeon("area_ratio", 1.0);
  REQUIRE(base.run.solve.converged());
  const auto items = item_index();
  for (const Design d : {Design{"front_aspect_ratio", 6.8}, Design{"front_aspect_ratio", 9.0},
                         Design{"area_ratio", 0.8}, Design{"area_ratio", 1.2},
                         Design{"total_area_m2", 17.0}, Design{"total_area_m2", 23.0}}) {
    INFO(d.key << " = " << d.value);
    const Converged c = converge_wigeon(d.key, d.value);
    REQUIRE(c.run.solve.converged());

    // The rotor mass items stand at the layout's hubs: hover and cruise positions.
    const auto hover_x = c.vector("mass.items.hover_x_m");
    const auto hover_y = c.vector("mass.items.hover_y_m");
    const auto cruise_x = c.vector("mass.items.cruise_x_m");
    const auto cruise_z = c.vector("mass.items.cruise_z_m");
    for (const std::string rotor : kRotors) {
      INFO(rotor);
      const std::size_t i = items.at("rotor_" + rotor);
      const std::string at = "hover.rotor." + rotor + ".";
      CHECK(hover_x[i] == c[at + "x_m"]);
      CHECK(hover_y[i] == c[at + "y_m"]);
      CHECK(cruise_x[i] == c[at + "cruise_x_m"]);
      CHECK(cruise_z[i] == c[at + "cruise_z_m"]);
    }
    // The outermost rotors follow the spans (b/2 less the tip inset, configs/wigeon.json).
    CHECK(c["hover.rotor.front_starboard_3.y_m"] ==
          Approx(0.5 * c["wing.front_span_m"] - 0.0046485).epsilon(1e-12));
    CHECK(c["hover.rotor.rear_starboard_3.y_m"] ==
          Approx(0.5 * c["wing.rear_span_m"] - 0.0046485).epsilon(1e-12));
    // The gear's rotor clearance and the engine-out case read the layout, not lists of their own.
    CHECK(reads(c, "landing_gear", "hover.rotor_y_m"));
    CHECK(reads(c, "landing_gear", "hover.rotor_cruise_z_m"));
    CHECK(reads(c, "vertical_tail", "hover.rotor_y_m"));
    // Eq 22-24: N_a = (1 + 0.25) T sum of the starboard arms, at the trimmed cruise thrust per
    // engine (the tail reads the trim of the last pass: the solver's 1e-9 ties it to the final).
    CHECK(reads(c, "vertical_tail", "trim.thrust_per_engine_n"));
    double starboard_arms_m = 0.0;
    for (const double y : c.vector("hover.rotor_y_m")) starboard_arms_m += y > 0.0 ? y : 0.0;
    CHECK(c["tail.oei_yaw_moment_n_m"] ==
          Approx(1.25 * c["trim.thrust_per_engine_n"] * starboard_arms_m).epsilon(1e-8));
    // The cruise is trimmed (issue 15): lift is weight and C_m is 0 at MTOM and both CG extremes,
    // thrust is drag, and the wings fly the trim's C_L, thrust and shaft power.
    CHECK(c["trim.lift_residual"] <= 1e-12);
    CHECK(c["trim.cm_residual"] <= 1e-9);
    CHECK(c["trim.thrust_n"] == Approx(c["trim.cd"] * c["flight.cruise_dynamic_pressure_pa"] *
                                       (c["wing.front_area_m2"] + c["wing.rear_area_m2"]))
                                    .epsilon(1e-12));
    CHECK(c["wing.front_cruise_cl"] == Approx(c["trim.front_cl"]).epsilon(1e-8));
    CHECK(c["wing.rear_cruise_cl"] == Approx(c["trim.rear_cl"]).epsilon(1e-8));
    CHECK(reads(c, "wing_placement", "trim.shaft_power_per_engine_w"));
    CHECK(c["trim.cl"] == Approx(c["mass.mtom_kg"] * c["flight.gravity_m_s2"] /
                                 (c["flight.cruise_dynamic_pressure_pa"] *
                                  (c["wing.front_area_m2"] + c["wing.rear_area_m2"])))
                              .epsilon(1e-12));
    // Wing and tail masses are their laws at this design's MTOM and sizes (the wings see the MTOM
    // of the last pass, which the solver's 1e-9 relative tolerance ties to the final one).
    const double mtom_kg = c["mass.mtom_kg"];
    for (const std::string side : {"front", "rear"}) {
      const double aspect_ratio =
          side == "front" ? c["wing.front_aspect_ratio"] : c["wing.rear_aspect_ratio"];
      CHECK(c["wing." + side + "_mass_kg"] ==
            Approx(weights::roskam_cessna_wing_mass_kg({.take_off_mass_kg = mtom_kg,
                                                        .area_m2 = c["wing." + side + "_area_m2"],
                                                        .aspect_ratio = aspect_ratio,
                                                        .ultimate_load_factor = 4.8,
                                                        .thickness_to_chord = 0.0,
                                                        .taper = 0.45,
                                                        .sweep_quarter_chord_rad = 0.0,
                                                        .dynamic_pressure_pa = 0.0}))
                .epsilon(1e-9));
    }
    // The fuselage keeps its dimensions (configs/wigeon.json: the Wigeon's, 5 occupants): its mass
    // is Roskam's law at this design's MTOM (of the last pass, as the wings').
    CHECK(c["fuselage.mass_kg"] ==
          Approx(weights::roskam_cessna_fuselage_mass_kg(
                     {.take_off_mass_kg = mtom_kg,
                      .length_m = testing::wigeon::kFuselageLength_m,
                      .max_perimeter_m = weights::elliptic_perimeter_m(
                          testing::wigeon::kFuselageWidth_m, testing::wigeon::kFuselageHeight_m),
                      .occupants = 5}))
              .epsilon(1e-9));
    // The tail: Roskam's law at this MTOM for the sized tail (configs/wigeon.json: AR_v 1.4, taper
    // 0.4, trailing-edge sweep 25 deg converted with the tail's own taper, root t/c 0.12).
    const tail::VerticalTailShape tail_shape{.aspect_ratio = 1.4,
                                             .taper = 0.4,
                                             .sweep_trailing_edge_rad = radians(25.0),
                                             .sweep_conversion_taper = 0.4};
    CHECK(c["tail.mass_kg"] ==
          Approx(weights::roskam_cessna_vertical_tail_mass_kg(
                     {.take_off_mass_kg = mtom_kg,
                      .area_m2 = c["tail.vertical_area_m2"],
                      .aspect_ratio = 1.4,
                      .root_thickness_m = 0.12 * c["tail.root_chord_m"],
                      .sweep_quarter_chord_rad = tail::vertical_tail_sweep_rad(tail_shape, 0.25)}))
              .epsilon(1e-9));
  }
}

TEST_CASE("Masses and inertia move with the design, as physics says", "[integration][coupling]") {
  const Converged base = converge_wigeon("front_aspect_ratio", 6.8);
  const Converged long_front = converge_wigeon("front_aspect_ratio", 9.0);
  const Converged small = converge_wigeon("total_area_m2", 17.0);
  const Converged large = converge_wigeon("total_area_m2", 23.0);
  for (const Converged* c : {&base, &long_front, &small, &large}) REQUIRE(c->run.solve.converged());
  // A longer front wing (A^1.712 in Roskam's law) is heavier, and so is the aircraft; the outer
  // rotors and the wing plate move outboard, so the roll and yaw inertias grow.
  CHECK(long_front["wing.front_mass_kg"] > 1.4 * base["wing.front_mass_kg"]);
  CHECK(long_front["mass.mtom_kg"] > base["mass.mtom_kg"]);
  CHECK(long_front["hover.rotor.front_starboard_3.y_m"] >
        base["hover.rotor.front_starboard_3.y_m"] + 0.5);
  CHECK(long_front["mass.ixx_kg_m2"] > base["mass.ixx_kg_m2"]);
  CHECK(long_front["mass.izz_kg_m2"] > base["mass.izz_kg_m2"]);
  // More wing area: heavier wings, longer spans, larger roll, pitch and yaw inertias.
  CHECK(large["wing.front_mass_kg"] > small["wing.front_mass_kg"]);
  CHECK(large["mass.ixx_kg_m2"] > small["mass.ixx_kg_m2"]);
  CHECK(large["mass.iyy_kg_m2"] > small["mass.iyy_kg_m2"]);
  CHECK(large["mass.izz_kg_m2"] > small["mass.izz_kg_m2"]);
  // A larger tail is a heavier tail (Roskam: S_v^1.249), at whatever MTOM.
  const Converged* by_area[] = {&base, &long_front, &small, &large};
  for (const Converged* a : by_area) {
    for (const Converged* b : by_area) {
      if ((*a)["tail.vertical_area_m2"] > 1.05 * (*b)["tail.vertical_area_m2"]) {
        CHECK((*a)["tail.mass_kg"] > (*b)["tail.mass_kg"]);
      }
    }
  }
}

TEST_CASE("Every shipped config assembles: none restates an owned quantity",
          "[integration][coupling]") {
  // Assembly refuses a key that restates what another section or discipline owns (the rotor
  // arms, the fuselage dimensions), naming the owner; eval configs (configs/eval/) are exempt.
  for (const char* name : {"wigeon.json", "wigeon_published.json", "wigeon_design_code.json",
                           "wigeon_optimize.json"}) {
    INFO(name);
    const auto run =
        testing::run_tandem("list " + testing::source_path(std::string("configs/") + name));
    CHECK(run.exit_code == 0);
  }
  // A mass item sized by a discipline is placed by its owner too: with mass_from, its x and z
  // come from a variable (y may be the plane of symmetry), never a number that copies the layout.
  for (const char* name : {"wigeon.json", "wigeon_published.json", "wigeon_design_code.json",
                           "wigeon_optimize.json"}) {
    const auto config =
        ConfigDocument::load(testing::source_path(std::string("configs/") + name))->json();
    for (const auto& item : config["mass"]["items"]) {
      if (!item.contains("mass_from")) continue;
      INFO(name << ": " << item["name"].get<std::string>());
      CHECK(item.contains("x_from"));
      CHECK(item.contains("z_from"));
      CHECK((item.contains("y_from") || item.value("y_m", 1.0) == 0.0));
    }
  }
  // tandem list names the producer of every coupled input: the gear's rotor discs come from the
  // layout of hover_controllability, the tail's fuselage height from the fuselage section.
  const auto listing = testing::run_tandem("list " + tandem::testing::wigeon::config_path());
  CHECK_THAT(listing.out,
             Catch::Contains("hover.rotor_cruise_z_m[12] [m] cruise z of each rotor (the layout, "
                             "in cruise: wings horizontal) (from hover_controllability)") &&
                 Catch::Contains("(from cg_excursion)") &&
                 Catch::Contains("fuselage.height_m [m] fuselage height: the tail root sits on "
                                 "top (from the fuselage section)"));
  auto config = ConfigDocument::load(tandem::testing::wigeon::config_path())->json();
  config["landing_gear"]["fuselage_width_m"] = testing::wigeon::kFuselageWidth_m;
  // list assembles the model as converge does, so it refuses the same config.
  CHECK(testing::run_tandem("list " + testing::write_temp(config.dump())).exit_code == 2);
  const auto restated = testing::run_tandem("converge " + testing::write_temp(config.dump()));
  CHECK(restated.exit_code == 2);
  CHECK_THAT(restated.err, Catch::Contains("/landing_gear/fuselage_width_m") &&
                               Catch::Contains("restates fuselage.width_m") &&
                               Catch::Contains("which fuselage owns"));
}

TEST_CASE("Wiring a quantity to a reader of another unit is refused at assembly",
          "[integration][coupling]") {
  // A mass item placed at a mass: the mass discipline reads wing.front_mass_kg as a position in
  // [m], which wing_placement produces in [kg].
  auto config = ConfigDocument::load(tandem::testing::wigeon::config_path())->json();
  for (auto& item : config["mass"]["items"]) {
    if (item["name"] == "luggage") {
      item.erase("x_m");
      item["x_from"] = "wing.front_mass_kg";
    }
  }
  const auto run = testing::run_tandem("converge " + testing::write_temp(config.dump()));
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("mass reads wing.front_mass_kg in [m]") &&
                          Catch::Contains("wing_placement produces it in [kg]"));
}

TEST_CASE("The rear wing on the fuselage top follows the fuselage height",
          "[integration][coupling]") {
  // configs/wigeon.json: rear_on_fuselage_top, so wing.rear_z_m is the fuselage section's height
  // (1.705 m), and a taller fuselage lifts the wing, its rotors and the tail root with it.
  auto config = ConfigDocument::load(tandem::testing::wigeon::config_path())->json();
  for (const char* post : {"stability_derivatives", "cruise_dynamics", "cruise_control"}) {
    config.erase(post);
  }
  config["fuselage"]["height_m"] = 1.8;
  Problem problem = assemble_problem(make_registry(), ConfigDocument::from_json(config, "test"));
  const RunResult run = converge(problem, problem.start);
  REQUIRE(run.solve.converged());
  const auto value = [&](const char* name) {
    return run.values[problem.model->variable(name).start];
  };
  CHECK(value("wing.rear_z_m") == 1.8);
  CHECK(value("hover.rotor.rear_starboard_1.cruise_z_m") ==
        Approx(1.8 + 1.0 * std::tan(-4.0 * 3.14159265358979323846 / 180.0)).epsilon(1e-12));
  CHECK(value("tail.z_mac_m") > 1.8);
}

TEST_CASE("The cruise is trimmed in every design of the 200-design Latin hypercube",
          "[integration][trim]") {
  // configs/studies/wigeon_lhs.json (S_rear/S_fwd 0.7-1.3, AR_fwd 5-9, S 17-23 m2), run as a user
  // would, its cases read back from --csv - (issue 15: lift against weight to 1e-9 relative and
  // |C_m| at most 1e-9 in every case; the trim itself stops at |C_m| <= 1e-13).
  const std::string db = tandem::testing::write_temp("", ".sqlite");
  std::filesystem::remove(db);
  const auto run = tandem::testing::run_tandem(
      "-q sweep " + tandem::testing::source_path("configs/studies/wigeon_lhs.json") + " --db " +
      db + " --csv -");
  std::filesystem::remove(db);
  REQUIRE(run.exit_code == 0);
  std::istringstream csv(run.out);
  std::string line;
  REQUIRE(std::getline(csv, line));
  const auto cells = [](const std::string& row) {
    std::vector<std::string> out;
    std::stringstream stream(row);
    for (std::string cell; std::getline(stream, cell, ',');) out.push_back(cell);
    return out;
  };
  const auto header = cells(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    REQUIRE(it != header.end());
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t status = column("status");
  const std::size_t lift = column("trim.lift_residual");
  const std::size_t moment = column("trim.cm_residual");
  const std::size_t travel = column("holds:trim.elevon_travel");
  int cases = 0;
  while (std::getline(csv, line)) {
    const auto row = cells(line);
    INFO("case " << cases);
    CHECK(row[status] == "converged");
    CHECK(std::stod(row[lift]) <= 1e-9);
    CHECK(std::stod(row[moment]) <= 1e-9);
    CHECK(std::stod(row[travel]) == 1.0);
    ++cases;
  }
  CHECK(cases == 200);
}

TEST_CASE("A requirement that sized the part is reported active by sizing",
          "[integration][sizing]") {
  // Issue 15 item 5: the tail is sized by the larger of its two requirements, the gear height by
  // the largest clearance and its track by the turn-over angle, the aileron on the Eq 38 / Eq 33
  // intersection. The one that sized the part in this run holds with margin 0 and is reported
  // active by sizing; the other keeps its margin.
  for (const double area_ratio : {0.8, 1.0, 1.2}) {
    INFO("area_ratio = " << area_ratio);
    const Converged c = converge_wigeon("area_ratio", area_ratio);
    REQUIRE(c.run.solve.converged());
    std::map<std::string, ConstraintResult> by_name;
    for (const auto& r : c.run.constraints) by_name[r.name] = r;
    const bool stability_sizes = c["tail.sizing_requirement"] == 0.0;
    CHECK(by_name.at("tail.cn_beta_target").active_by_sizing == stability_sizes);
    CHECK(by_name.at("tail.oei_yaw_trim").active_by_sizing == !stability_sizes);
    CHECK(by_name.at(stability_sizes ? "tail.oei_yaw_trim" : "tail.cn_beta_target").margin > 0.0);
    CHECK(by_name.at("gear.turnover").active_by_sizing == (c["gear.track_driver"] == 1.0));
    CHECK(by_name.at("aileron.roll_rate").active_by_sizing);
    // A requirement no rule sizes is never reported so, whatever its margin.
    CHECK_FALSE(by_name.at("wing.static_stability").active_by_sizing);
    CHECK_FALSE(by_name.at("gear.placement_feasible").active_by_sizing);
    for (const auto& r : c.run.constraints) {
      if (r.active_by_sizing) CHECK(r.holds);
    }
    // In the result JSON, and as "size" in the summary.
    for (const auto& j : constraints_json(c.run.constraints)) {
      CHECK(j["active_by_sizing"] == by_name.at(j["name"].get<std::string>()).active_by_sizing);
    }
    CHECK_THAT(summary_text(c.problem, c.run), Catch::Contains("  sized    tail."));
  }
  // The rule itself: sized, holding and on its bound to 1e-9 of the value.
  const ConstraintSpec sized{.name = "x", .variable = "x", .sized = true};
  CHECK(evaluate_constraint(sized, "-", 2.0, 2.0, 1e300).active_by_sizing);
  CHECK(evaluate_constraint(sized, "-", 2.0 + 1e-12, 2.0, 1e300).active_by_sizing);
  CHECK_FALSE(evaluate_constraint(sized, "-", 2.001, 2.0, 1e300).active_by_sizing);
  CHECK_FALSE(evaluate_constraint(sized, "-", 1.999, 2.0, 1e300).active_by_sizing);
  const ConstraintSpec unsized{.name = "x", .variable = "x"};
  CHECK_FALSE(evaluate_constraint(unsized, "-", 2.0, 2.0, 1e300).active_by_sizing);
}
