// The tandem command line as a user meets it: exit codes, help, version, and bad input (exit 2
// with a message naming the key).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "core/output_file.hpp"
#include "core/result.hpp"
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

// ---------------------------------------------------------------------------------------------
// Issue 21, class 1: an output never destroys an input, and is written whole

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir() {
  static int counter = 0;
  const auto dir = fs::temp_directory_path() / ("tandem_cli_out_" + std::to_string(::getpid()) +
                                                "_" + std::to_string(counter++));
  fs::remove_all(dir);  // a leftover of an earlier process with the same (reused) pid
  fs::create_directories(dir);
  return dir;
}

// The names in `dir` that start with ".": temporary files left behind.
std::vector<std::string> hidden_files(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(".")) names.push_back(name);
  }
  return names;
}

}  // namespace

TEST_CASE("converge and optimize -o refuse an input, a directory and an empty path",
          "[cli][outputs]") {
  const auto dir = fresh_dir();
  const auto config = dir / "wigeon.json";
  fs::copy_file(source_path("configs/wigeon.json"), config);
  const std::string config_bytes = tandem::testing::read_file(config);
  const auto refused = [&](const std::string& arguments, const std::string& path,
                           const std::string& why) {
    const auto run = run_tandem(arguments);
    INFO(arguments);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains("-o/--output: " + path) && Catch::Contains(why));
    CHECK(tandem::testing::read_file(config) == config_bytes);
  };
  const std::string c = config.string();
  refused("converge " + c + " -o " + c, c, "is the config, an input of this run");
  refused("optimize " + c + " -o " + c, c, "is the config, an input of this run");
  // By identity, not by spelling: through a linked directory, a hard link, a symlink.
  fs::create_directory_symlink(dir, dir / "again");
  const std::string again = (dir / "again" / "wigeon.json").string();
  refused("converge " + c + " -o " + again, again, "is the config (the same file as " + c + ")");
  const auto hard = dir / "hard.json";
  fs::create_hard_link(config, hard);
  refused("converge " + c + " --output " + hard.string(), hard.string(), "is the config");
  const auto soft = dir / "soft.json";
  fs::create_symlink(config, soft);
  refused("optimize " + c + " -o " + soft.string(), soft.string(), "is the config");
  // A file the config extends.
  const auto child = dir / "child.json";
  std::ofstream(child) << R"({"extends": "wigeon.json"})";
  refused("converge " + child.string() + " -o " + c, c, "is a file that the config extends");
  // The warm-start file of the same run.
  const auto result = dir / "result.json";
  REQUIRE(run_tandem("-q converge " + c + " -o " + result.string()).exit_code == 0);
  const std::string result_bytes = tandem::testing::read_file(result);
  refused("converge " + c + " --warm-start " + result.string() + " -o " + result.string(),
          result.string(), "is the warm-start file, an input of this run");
  CHECK(tandem::testing::read_file(result) == result_bytes);
  refused("converge " + c + " -o " + dir.string(), dir.string(), "is a directory");
  refused("converge " + c + " -o " + dir.string() + "/", dir.string() + "/", "is a directory");
  refused("optimize " + c + " -o \"\"", "", "the output path is empty");
  refused("converge " + c + " -o " + (dir / "no" / "such.json").string(),
          (dir / "no" / "such.json").string(), "does not exist or is not writable");
  CHECK(hidden_files(dir).empty());
}

TEST_CASE("converge -o - writes the result JSON alone to standard output", "[cli][outputs]") {
  const auto cwd_dash = fs::current_path() / "-";
  const bool dash_before = fs::exists(cwd_dash);
  const auto run = run_tandem("-q converge " + source_path("configs/wigeon.json") + " -o -");
  REQUIRE(run.exit_code == 0);
  const auto result = nlohmann::json::parse(run.out);  // nothing but the JSON
  CHECK(result["status"] == "converged");
  CHECK_THAT(run.err, Catch::Contains("converged"));  // the summary, on standard error
  CHECK(fs::exists(cwd_dash) == dash_before);         // no file named "-"
  // /dev/stdout is written in place, not replaced by a rename (which would swap out the file the
  // shell redirected standard output to).
  const auto dev =
      run_tandem("-q converge " + source_path("configs/wigeon.json") + " -o /dev/stdout");
  REQUIRE(dev.exit_code == 0);
  CHECK_THAT(dev.out,
             Catch::Contains("\"status\": \"converged\"") && Catch::Contains(": converged after"));
}

TEST_CASE("converge -o replaces an existing result whole and keeps its permissions",
          "[cli][outputs]") {
  const auto dir = fresh_dir();
  const auto out = dir / "result.json";
  std::ofstream(out) << "old\n";
  fs::permissions(out, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  // Through a symlink: the file it points at is replaced, the link stays a link.
  const auto link = dir / "link.json";
  fs::create_symlink(out, link);
  REQUIRE(run_tandem("-q converge " + source_path("configs/wigeon.json") + " -o " + link.string())
              .exit_code == 0);
  CHECK(fs::is_symlink(link));
  CHECK(nlohmann::json::parse(tandem::testing::read_file(out))["status"] == "converged");
  CHECK(fs::status(out).permissions() ==
        (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
  CHECK(hidden_files(dir).empty());
}

TEST_CASE("OutputFile: a failed write leaves the old file and no temporary file",
          "[cli][outputs]") {
  const auto dir = fresh_dir();
  const auto out = dir / "out.txt";
  std::ofstream(out) << "precious\n";
  const tandem::OutputFile output("--out", out.string(), {}, tandem::StandardOutput::refused);
  CHECK_THROWS_WITH(output.write([](std::ostream& stream) {
    stream << "half";
    throw tandem::InputError("", "the content failed");
  }),
                    "the content failed");
  CHECK(tandem::testing::read_file(out) == "precious\n");
  CHECK(hidden_files(dir).empty());
  output.write([](std::ostream& stream) { stream << "new\n"; });
  CHECK(tandem::testing::read_file(out) == "new\n");
  CHECK(hidden_files(dir).empty());
  // A device is written directly, never replaced.
  const tandem::OutputFile null("--out", "/dev/null", {}, tandem::StandardOutput::refused);
  null.write([](std::ostream& stream) { stream << "discarded\n"; });
  CHECK(fs::is_character_file("/dev/null"));
  CHECK_THROWS_WITH(tandem::OutputFile("--out", "-", {}, tandem::StandardOutput::refused),
                    "--out: \"-\" (standard output) cannot be used here; give a file path");
  CHECK(tandem::same_file(dir / "a" / ".." / "b", dir / "b"));  // neither exists yet
  CHECK(!tandem::same_file(out, dir / "b"));
}

namespace {

// configs/wigeon.json with `edit` applied, written to a temporary file.
std::string wigeon_with(const std::function<void(nlohmann::json&)>& edit) {
  auto config =
      nlohmann::json::parse(tandem::testing::read_file(source_path("configs/wigeon.json")));
  edit(config);
  return write_temp(config.dump(2));
}

}  // namespace

TEST_CASE("class 7: bad starting values exit 2 naming the starting value", "[cli][class7]") {
  // Issue 21: a negative mass in solver.initial_values exited 3 with a hint about another
  // discipline; it is checked against the variable's range like any input.
  const auto negative = run_tandem("converge " + wigeon_with([](nlohmann::json& c) {
                                     c["solver"]["initial_values"]["mass.mtom_kg"] = -5.0;
                                   }));
  CHECK(negative.exit_code == 2);
  CHECK_THAT(negative.err,
             Catch::Contains("/solver/initial_values/mass.mtom_kg") && Catch::Contains("-5"));
  const auto text = run_tandem("converge " + wigeon_with([](nlohmann::json& c) {
                                 c["solver"]["initial_values"]["mass.mtom_kg"] = "heavy";
                               }));
  CHECK(text.exit_code == 2);
  CHECK_THAT(text.err, Catch::Contains("/solver/initial_values/mass.mtom_kg"));

  // The same through --warm-start: a negative mass, a string, a null.
  const std::string config = source_path("configs/wigeon.json");
  const std::string good = write_temp("", ".result.json");
  REQUIRE(run_tandem("-q converge " + config + " -o " + good).exit_code != 2);
  const auto result = nlohmann::json::parse(tandem::testing::read_file(good));
  REQUIRE(result.contains("config_hash"));
  for (const nlohmann::json& bad : {nlohmann::json(-5.0), nlohmann::json("x"), nlohmann::json()}) {
    INFO(bad.dump());
    nlohmann::json warm = result;
    warm["outputs"]["mass.mtom_kg"] = bad;
    const auto run = run_tandem("converge " + config + " --warm-start " + write_temp(warm.dump()));
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains("--warm-start: /outputs/mass.mtom_kg"));
  }
}

TEST_CASE("class 7: a warm start from another config is accepted with a warning by config hash",
          "[cli][class7]") {
  const std::string config = source_path("configs/wigeon.json");
  const std::string from = write_temp("", ".result.json");
  REQUIRE(run_tandem("-q converge " + config + " -o " + from).exit_code != 2);
  const std::string hash =
      nlohmann::json::parse(tandem::testing::read_file(from))["config_hash"].get<std::string>();
  CHECK(hash.size() == 16);
  // Same config: no warning.
  const auto same = run_tandem("converge " + config + " --warm-start " + from);
  CHECK(same.exit_code != 2);
  CHECK_THAT(same.err, !Catch::Contains("another config"));
  // Another design (a different area ratio): accepted, and the difference is named by hash.
  const std::string other = wigeon_with([](nlohmann::json& c) { c["name"] = "other design"; });
  const auto warned = run_tandem("converge " + other + " --warm-start " + from);
  CHECK(warned.exit_code != 2);
  CHECK_THAT(warned.err, Catch::Contains("another config") && Catch::Contains(hash));
}

TEST_CASE("class 7: hints respect the current settings", "[cli][class7]") {
  // Issue 21: "set solver.aitken = true" appeared when Aitken was already on (the Wigeon's).
  const auto run = run_tandem("converge " + wigeon_with([](nlohmann::json& c) {
                                c["solver"]["aitken"] = true;
                                c["solver"]["max_iterations"] = 2;
                              }));
  CHECK(run.exit_code == 3);
  CHECK_THAT(run.out, Catch::Contains("hint: raise solver.max_iterations (now 2)"));
  CHECK_THAT(run.out, !Catch::Contains("aitken = true"));
  const auto off = run_tandem("converge " + wigeon_with([](nlohmann::json& c) {
                                c["solver"]["aitken"] = false;
                                c["solver"]["max_iterations"] = 2;
                              }));
  CHECK(off.exit_code == 3);
  CHECK_THAT(off.out, Catch::Contains("set solver.aitken = true"));
  // Aitken and Anderson cannot both be on: with Anderson the hint never suggests Aitken.
  const auto anderson = run_tandem("converge " + wigeon_with([](nlohmann::json& c) {
                                     c["solver"]["aitken"] = false;
                                     c["solver"]["anderson"] = true;
                                     c["solver"]["max_iterations"] = 2;
                                   }));
  CHECK(anderson.exit_code == 3);
  CHECK_THAT(anderson.out, Catch::Contains("hint: raise solver.max_iterations (now 2), or lower "
                                           "solver.relaxation"));
  CHECK_THAT(anderson.out, !Catch::Contains("aitken = true"));
}

TEST_CASE("class 8: an unknown command is named, with the closest one", "[cli][class8]") {
  const auto unknown = run_tandem("frobnicate");
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("unknown command \"frobnicate\"") &&
                              Catch::Contains("converge, eval, optimize, sweep, list"));
  const auto close = run_tandem("-q conver " + source_path("configs/wigeon.json"));
  CHECK(close.exit_code == 2);
  CHECK_THAT(close.err, Catch::Contains("did you mean \"converge\"?"));
}

TEST_CASE("class 8: a renamed section gets a did-you-mean, not only a missing input",
          "[cli][class8]") {
  const auto run = run_tandem("converge " + wigeon_with([](nlohmann::json& c) {
                                c["landing_gears"] = c["landing_gear"];
                                c.erase("landing_gear");
                              }));
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("/mass/coupled/gear.mass_kg") &&
                          Catch::Contains("section \"landing_gears\"") &&
                          Catch::Contains("did you mean \"landing_gear\"?"));
}

TEST_CASE("class 7: an analysis_failed result does not claim its constraints hold",
          "[cli][class7]") {
  // Issue 21: "all_constraints_hold": true with an empty constraint list. The disciplines are not
  // needed: a failed run of any assembled problem has no constraints to show.
  tandem::RunResult run;
  run.solve.status = tandem::SolveStatus::analysis_failed;
  run.solve.failed_component = "mass";
  run.solve.message = "mass: cannot be evaluated here";
  CHECK_FALSE(run.constraints_evaluated());
  CHECK_FALSE(run.all_constraints_hold());
  run.solve.status = tandem::SolveStatus::converged;
  CHECK(run.all_constraints_hold());  // evaluated, none fails
}
