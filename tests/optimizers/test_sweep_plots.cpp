// Design-space sweeps (issue 10): every plot script draws its figure from a small study.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/result.hpp"
#include "disciplines/all.hpp"
#include "optimizers/sweep/study.hpp"
#include "tests/support/sweep_fixtures.hpp"

using namespace tandem;
using namespace tandem::sweep;
using nlohmann::json;
namespace fs = std::filesystem;
using namespace tandem::testing::sweep_tests;

namespace {

bool python_has_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, numpy' > /dev/null 2>&1") == 0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Plot scripts

TEST_CASE("every plot script draws its figure from a small study", "[sweep][plots]") {
  if (!python_has_matplotlib()) {
    WARN("skipped: /usr/bin/python3 lacks matplotlib or numpy");
    return;
  }
  const auto dir = temp_dir();
  auto shrink = [&](const std::string& name, const json& inputs) {
    json study = json::parse(tandem::testing::read_file(source("configs/studies/" + name)));
    study["base_config"] = source("configs/studies/" + study["base_config"].get<std::string>());
    study["inputs"] = inputs;
    return write_study(dir, name, study);
  };
  const auto lin = [](double from, double to, int count) {
    return json{{"from", from}, {"to", to}, {"count", count}};
  };
  struct Plot {
    std::string script;
    fs::path study;
  };
  const std::vector<Plot> plots = {
      {"plot_trade_curve.py",
       shrink("wigeon_trade_static_margin.json",
              {{{"name", "/wing_placement/required_static_margin"}, {"values", {0.0, 0.05}}}})},
      {"plot_fig06_cm_alpha_map.py",
       shrink("fig06_cm_alpha_map.json",
              {{{"name", "wing.area_ratio"}, {"linspace", lin(0.5, 1.8, 6)}},
               {{"name", "wing.front_aspect_ratio"}, {"linspace", lin(3, 10, 5)}}})},
      {"plot_fig04_downwash.py",
       shrink("fig04_downwash_area.json",
              {{{"name", "wing.total_area_m2"}, {"linspace", lin(12, 30, 4)}}})},
      {"plot_fig05_aft_cg.py",
       shrink("fig05_aft_cg_aspect_ratio.json",
              {{{"name", "wing.front_aspect_ratio"}, {"values", {4.0, 6.8, 10.0}}},
               {{"name", "wing.rear_aspect_ratio"}, {"values", {4.0, 6.8, 10.0}}}})},
      {"plot_fig26_acai_cg.py",
       shrink("fig26_acai_cg.json", {{{"name", {"cg.hover_x_fwd_m", "cg.hover_x_aft_m"}},
                                      {"linspace", lin(1.5, 5.1, 5)}}})},
      {"plot_fig27_acai_k_mu.py",
       shrink("fig27_acai_k_mu.json",
              {{{"name", "hover.torque_coefficient_m"}, {"linspace", lin(0, 0.2, 3)}}})},
      {"plot_fig07_tail.py",
       shrink("fig07_tail_sweep_aspect.json",
              {{{"name", "tail.sweep_trailing_edge_deg"}, {"linspace", lin(0, 50, 4)}},
               {{"name", "tail.aspect_ratio"}, {"linspace", lin(1.0, 2.0, 4)}}})},
      {"plot_fig08_rudder.py",
       shrink("fig08_tail_rudder_ratios.json",
              {{{"name", "tail.rudder_span_ratio"}, {"linspace", lin(0.7, 1.0, 4)}},
               {{"name", "tail.rudder_chord_ratio"}, {"linspace", lin(0.15, 0.4, 4)}}})},
      {"plot_fig10_elevon.py",
       shrink("fig10_elevon_cm.json",
              {{{"name", "elevon.selected_chord_ratio"}, {"linspace", lin(0.05, 0.4, 4)}},
               {{"name", "elevon.fuselage_clearance_m"}, {"linspace", lin(0, 2, 3)}}})},
      {"plot_fig12_aileron.py",
       shrink("fig12_aileron_roll_rate.json",
              {{{"name", "aileron.given_area_ratio"}, {"linspace", lin(0.05, 0.2, 4)}},
               {{"name", "aileron.given_inner_edge_fraction"}, {"linspace", lin(0.2, 0.8, 4)}}})},
  };
  for (const auto& plot : plots) {
    const auto db = dir / (plot.study.stem().string() + ".sqlite");
    REQUIRE(run_sweep(plot.study.string() + " --db " + db.string()) == 0);
    const auto png = dir / (plot.study.stem().string() + ".png");
    const std::string command = "/usr/bin/python3 " + source("scripts/" + plot.script) + " " +
                                db.string() + " " + png.string() + " > /dev/null";
    INFO(command);
    CHECK(std::system(command.c_str()) == 0);
    CHECK(fs::exists(png));
    CHECK(fs::file_size(png) > 10000);
  }
  // Fig 2 reads a converge result JSON.
  const Problem problem = assemble_problem(registry(), ConfigDocument::load(wigeon_base()));
  const RunResult run = converge(problem, problem.start);
  const auto result = dir / "result.json";
  std::ofstream(result) << result_json(problem, run).dump();
  const auto png = dir / "fig02.png";
  const std::string command = "/usr/bin/python3 " + source("scripts/plot_fig02_loading.py") + " " +
                              result.string() + " " + png.string() + " > /dev/null";
  CHECK(std::system(command.c_str()) == 0);
  CHECK(fs::exists(png));
}

TEST_CASE("the stability and dynamics plot scripts draw their figures", "[sweep][plots]") {
  if (!python_has_matplotlib()) {
    WARN("skipped: /usr/bin/python3 lacks matplotlib or numpy");
    return;
  }
  const auto dir = temp_dir();
  const auto plot = [&](const std::string& script, const fs::path& input, const fs::path& out) {
    const std::string command = "/usr/bin/python3 " + source("scripts/" + script) + " " +
                                input.string() + " " + out.string() + " > /dev/null";
    INFO(command);
    CHECK(std::system(command.c_str()) == 0);
  };
  const auto check_png = [](const fs::path& png) {
    INFO(png.string());
    CHECK(fs::exists(png));
    CHECK((fs::exists(png) && fs::file_size(png) > 10000));
  };
  // Fig 15: the study shrunk to the dihedral pairs (0, 0), (0, -4), (-0.5, 0), (-0.5, -4) deg.
  json study = json::parse(
      tandem::testing::read_file(source("configs/studies/fig15_lateral_stability.json")));
  study["base_config"] = source("configs/studies/" + study["base_config"].get<std::string>());
  const double degree = std::numbers::pi / 180.0;
  study["inputs"] = {{{"name", "wing.front_dihedral_rad"}, {"values", {0.0, -0.5 * degree}}},
                     {{"name", "wing.rear_dihedral_rad"}, {"values", {0.0, -4.0 * degree}}}};
  const auto fig15 = write_study(dir, "fig15_lateral_stability.json", study);
  const auto db = dir / "fig15.sqlite";
  REQUIRE(run_sweep(fig15.string() + " --db " + db.string()) == 0);
  plot("plot_fig15_lateral.py", db, dir / "fig15.png");
  check_png(dir / "fig15.png");
  // Fig 16-19 read a converge result JSON with the zeros and responses of cruise_dynamics.
  const Problem problem = assemble_problem(registry(), ConfigDocument::load(wigeon_base()));
  const RunResult run = converge(problem, problem.start);
  const auto result = dir / "result.json";
  std::ofstream(result) << result_json(problem, run).dump();
  plot("plot_fig16_poles.py", result, dir / "fig16.png");
  check_png(dir / "fig16.png");
  plot("plot_fig17_19_responses.py", result, dir / "fig");
  for (const char* number : {"17", "18", "19"})
    check_png(dir / ("fig" + std::string(number) + ".png"));
}
