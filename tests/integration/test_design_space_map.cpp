// The coupled design-space map (issue 25): configs/studies/design_space_map.json shrunk to a small
// grid, run as a user would, and scripts/plot_design_space_map.py drawing it with its own checks
// (--verify): every contour point on a grid edge between cases of opposite margin sign, and the
// design point and the optimum where their own convergences say.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using nlohmann::json;
using tandem::testing::read_file;
using tandem::testing::run_tandem;
using tandem::testing::source_path;
namespace fs = std::filesystem;

namespace {

bool python_has_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, numpy' > /dev/null 2>&1") == 0;
}

// The script's exit code, its standard output in `out`.
int plot(const std::string& arguments, std::string& out) {
  const fs::path log = fs::temp_directory_path() / ("tandem_map_" + std::to_string(::getpid()));
  const std::string command = "/usr/bin/python3 " +
                              source_path("scripts/plot_design_space_map.py") + " " + arguments +
                              " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  out = read_file(log);
  fs::remove(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("The design-space map draws its boundaries where the margins change sign",
          "[integration][map][plots]") {
  if (!python_has_matplotlib()) {
    WARN("skipped: /usr/bin/python3 lacks matplotlib or numpy");
    return;
  }
  const fs::path dir = fs::temp_directory_path() / ("tandem_map_dir_" + std::to_string(::getpid()));
  fs::remove_all(dir);  // a leftover of an earlier process with the same (reused) pid
  fs::create_directories(dir);
  json study = json::parse(read_file(source_path("configs/studies/design_space_map.json")));
  study["base_config"] = tandem::testing::wigeon::config_path();
  study["inputs"][0]["linspace"]["count"] = 11;
  study["inputs"][1]["linspace"]["count"] = 7;
  const fs::path study_path = dir / "map.json";
  std::ofstream(study_path) << study.dump(2);
  const fs::path db = dir / "map.sqlite";
  REQUIRE(run_tandem("-q sweep " + study_path.string() + " --db " + db.string()).exit_code == 0);
  const fs::path design = dir / "design.json", optimum = dir / "optimum.json";
  REQUIRE(
      run_tandem("-q converge " + tandem::testing::wigeon::config_path() + " -o " + design.string())
          .exit_code == 0);
  // Exit 4: the controller checked at the optimum fails one requirement (test_wigeon_optimize);
  // the optimum itself is written.
  REQUIRE(run_tandem("-q optimize " + source_path("configs/wigeon_optimize.json") + " -o " +
                     optimum.string())
              .exit_code == 4);

  const fs::path png = dir / "map.png";
  std::string out;
  CHECK(plot(db.string() + " " + png.string() + " --design " + design.string() + " --optimum " +
                 optimum.string() + " --verify",
             out) == 0);
  INFO(out);
  CHECK(fs::file_size(png) > 20000);
  CHECK_THAT(out, Catch::Contains("0 failures") && Catch::Contains("2 points placed"));
  // The wing pair is bounded by static stability on the small-S_rear side and by pitch control
  // at stall on the large-S_rear side (paper Fig 6), in the coupled model too.
  CHECK_THAT(out, Catch::Contains("binding, low wing.area_ratio: wing.static_stability"));
  CHECK_THAT(out, Catch::Contains("binding, high wing.area_ratio: wing.pitch_controllability"));

  // The check can fail: a design point that claims to hold every constraint where the map has
  // none (S_rear/S_fwd 0.62, AR_fwd 4.2: statically unstable) is refused.
  json wrong = json::parse(read_file(design));
  wrong["outputs"]["wing.area_ratio"] = 0.62;
  wrong["outputs"]["wing.front_aspect_ratio"] = 4.2;
  const fs::path wrong_path = dir / "wrong.json";
  std::ofstream(wrong_path) << wrong.dump();
  CHECK(plot(db.string() + " " + (dir / "wrong.png").string() + " --design " + wrong_path.string() +
                 " --verify",
             out) == 1);
  CHECK_THAT(out, Catch::Contains("holds every constraint but lies among infeasible designs"));
  fs::remove_all(dir);
}
