// Config composition by "extends" (issue 14 item 5): merge rules, "overrides", chains, bad
// composition, and the command and a study on composed configs.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"
#include "tests/support/config_fixtures.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/run_cli.hpp"

using namespace tandem;
using nlohmann::json;
namespace fs = std::filesystem;
using namespace tandem::testing::config_tests;

namespace {

using tandem::testing::error_of;

// The resolved JSON of the config at `path`.
json resolved(const fs::path& path) { return ConfigDocument::load(path)->json(); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// Issue 14 item 5: config composition ("extends", merge rules, "overrides").

namespace {

const char* const kBase = R"({
  "name": "base",
  "note": "the base",
  "solver": {"max_iterations": 50, "aitken": true, "initial_values": {"a": 1, "b": 2}},
  "wing": {"area_m2": 20, "stations": [1, 2, 3]},
  "extra": {"x": 1},
  "mass": {"items": [
    {"name": "battery", "mass_kg": 400, "x_m": 1.54, "note": "calibrated"},
    {"name": "pilot", "mass_kg": 90, "x_m": 2.0},
    {"name": "luggage", "mass_kg": 20, "x_m": 4.0}
  ]}
})";

}  // namespace

TEST_CASE("extends: objects merge key by key, other values and arrays are replaced",
          "[config][extends]") {
  const auto dir = fresh_dir("merge");
  write(dir, "base.json", kBase);
  const auto delta = write(dir, "delta.json", R"({
    "extends": "base.json",
    "name": "delta",
    "note": "the delta",
    "solver": {"aitken": false, "initial_values": {"b": 3}},
    "wing": {"stations": [9]},
    "extra": null,
    "optimization": {"backend": "nlopt"}
  })");
  const json expected = json::parse(R"({
    "name": "delta",
    "note": "the delta",
    "solver": {"max_iterations": 50, "aitken": false, "initial_values": {"a": 1, "b": 3}},
    "wing": {"area_m2": 20, "stations": [9]},
    "mass": {"items": [
      {"name": "battery", "mass_kg": 400, "x_m": 1.54, "note": "calibrated"},
      {"name": "pilot", "mass_kg": 90, "x_m": 2.0},
      {"name": "luggage", "mass_kg": 20, "x_m": 4.0}
    ]},
    "optimization": {"backend": "nlopt"}
  })");
  const auto document = ConfigDocument::load(delta);
  CHECK(document->json() == expected);
  CHECK(document->files() ==
        std::vector<std::string>{delta.string(), (dir / "base.json").string()});
  CHECK(document->origin("/solver/aitken") == delta.string());
  CHECK(document->origin("/solver/max_iterations") == (dir / "base.json").string());
  CHECK(document->origin("/optimization/backend") == delta.string());
  fs::remove_all(dir);
}

TEST_CASE("extends: an object over an array of named objects merges into the items by name",
          "[config][extends]") {
  const auto dir = fresh_dir("named");
  write(dir, "base.json", kBase);
  const auto delta = write(dir, "delta.json", R"({
    "extends": "base.json",
    "mass": {"items": {
      "note": "design-code positions",
      "battery": {"x_m": 0.5, "note": "design code"},
      "pilot": null
    }}
  })");
  const json items = resolved(delta)["mass"]["items"];
  CHECK(items == json::parse(R"([
    {"name": "battery", "mass_kg": 400, "x_m": 0.5, "note": "design code"},
    {"name": "luggage", "mass_kg": 20, "x_m": 4.0}
  ])"));
  // The origins follow the removed item: luggage moved from index 2 to 1.
  const auto document = ConfigDocument::load(delta);
  CHECK(document->origin("/mass/items/0/x_m") == delta.string());
  CHECK(document->origin("/mass/items/1/x_m") == (dir / "base.json").string());
  // An array replaces the array whole, named or not.
  const auto whole = write(dir, "whole.json",
                           R"({"extends": "base.json", "mass": {"items": [{"name": "only"}]}})");
  CHECK(resolved(whole)["mass"]["items"] == json::parse(R"([{"name": "only"}])"));
  fs::remove_all(dir);
}

TEST_CASE("extends: overrides by JSON pointer, with item names as segments", "[config][extends]") {
  const auto dir = fresh_dir("overrides");
  write(dir, "base.json", kBase);
  const auto delta = write(dir, "delta.json", R"({
    "extends": "base.json",
    "solver": {"max_iterations": 70},
    "overrides": {
      "note": "pointers apply after the merge",
      "/mass/items/battery/x_m": 1.6,
      "/mass/items/2/mass_kg": 25,
      "/solver/max_iterations": 80,
      "/solver/tolerance": 1e-9,
      "/wing/stations/1": 7,
      "/solver/initial_values/a": null
    }
  })");
  const json config = resolved(delta);
  CHECK(config["mass"]["items"][0]["x_m"] == 1.6);
  CHECK(config["mass"]["items"][2]["mass_kg"] == 25);
  CHECK(config["solver"]["max_iterations"] == 80);
  CHECK(config["solver"]["tolerance"] == 1e-9);
  CHECK(config["wing"]["stations"] == json{1, 7, 3});
  CHECK(config["solver"]["initial_values"] == json{{"b", 2}});
  CHECK_FALSE(config.contains("overrides"));
  CHECK_FALSE(config.contains("extends"));
  // A key with "/" or "~" is addressed with RFC 6901 escapes.
  write(dir, "odd.json", R"({"a/b": {"~c": 1}})");
  const auto odd =
      write(dir, "odd_delta.json", R"({"extends": "odd.json", "overrides": {"/a~1b/~0c": 2}})");
  CHECK(resolved(odd) == json::parse(R"({"a/b": {"~c": 2}})"));
  fs::remove_all(dir);
}

TEST_CASE("extends: a chain resolves from the last base up", "[config][extends]") {
  const auto dir = fresh_dir("chain");
  fs::create_directories(dir / "sub");
  write(dir, "base.json", kBase);
  write(dir, "sub/middle.json",
        R"({"extends": "../base.json", "wing": {"area_m2": 22}, "solver": {"aitken": false}})");
  const auto top =
      write(dir, "top.json", R"({"extends": "sub/middle.json", "wing": {"area_m2": 24}})");
  const json config = resolved(top);
  CHECK(config["wing"]["area_m2"] == 24);
  CHECK(config["solver"]["aitken"] == false);
  CHECK(config["name"] == "base");
  CHECK(ConfigDocument::load(top)->files().size() == 3);
  // An unknown key names the file of the chain that holds it.
  const auto typo = write(dir, "typo.json", R"({"extends": "base.json", "wing": {"area_m": 1}})");
  const auto document = ConfigDocument::load(typo);
  (void)ConfigNode::root(document).object("wing").number("area_m2", "m2", positive());
  CHECK(error_of([&] {
          document->check_unknown_keys({"name", "solver", "extra", "mass"});
        }) == "/wing/area_m: unknown key \"area_m\" (in " + typo.string() +
                  "); did you mean \"area_m2\"?");
  fs::remove_all(dir);
}

TEST_CASE("extends: bad composition names the file and the pointer", "[config][extends]") {
  const auto dir = fresh_dir("bad");
  write(dir, "base.json", kBase);
  const auto base = (dir / "base.json").string();
  const auto error = [&](const std::string& text) {
    return error_of([&] { (void)ConfigDocument::load(write(dir, "delta.json", text)); });
  };
  const std::string delta = (dir / "delta.json").string();

  // A cycle, through two files and onto itself.
  write(dir, "a.json", R"({"extends": "b.json"})");
  write(dir, "b.json", R"({"extends": "a.json"})");
  CHECK(error_of([&] { (void)ConfigDocument::load(dir / "a.json"); }) ==
        "/extends: " + (dir / "b.json").string() + ": extends cycle: " + (dir / "a.json").string() +
            " -> " + (dir / "b.json").string() + " -> " + (dir / "a.json").string());
  CHECK(error(R"({"extends": "delta.json"})") ==
        "/extends: " + delta + ": extends cycle: " + delta + " -> " + delta);
  // A missing base, a directory, a base that is not an object, a base that is not JSON.
  CHECK(error(R"({"extends": "nope.json"})") ==
        "/extends: " + delta + ": cannot open base config " + (dir / "nope.json").string() +
            ": No such file or directory");
  CHECK(error(R"({"extends": "."})") == "/extends: " + delta + ": cannot open base config " +
                                            (dir / ".").string() +
                                            ": it is a directory, not a file");
  write(dir, "list.json", "[1, 2]");
  CHECK(error(R"({"extends": "list.json"})") == "/extends: " + delta + ": the base config " +
                                                    (dir / "list.json").string() +
                                                    " is an array, not a JSON object");
  write(dir, "broken.json", R"({"a": {"b": 1e400}})");
  CHECK_THAT(error(R"({"extends": "broken.json"})"),
             Catch::StartsWith("/a/b: " + (dir / "broken.json").string() + ": the number 1e400"));
  CHECK(error(R"({"extends": 3})") ==
        "/extends: " + delta +
            ": expected the path of the base config (a non-empty string, relative to this file), "
            "got a number 3");
  CHECK(error(R"({"overrides": {"/a": 1}})") ==
        "/overrides: " + delta +
            ": \"overrides\" changes the config named by \"extends\", and this file extends none");
  // Merge errors: an unknown item name, a null for a key the base lacks, a non-named array.
  CHECK(error(R"({"extends": "base.json", "mass": {"items": {"batery": {"x_m": 1}}}})") ==
        "/mass/items/batery: " + delta + ": /mass/items of " + base +
            " has no item named \"batery\"; did you mean \"battery\"?");
  CHECK(error(R"({"extends": "base.json", "mass": {"items": {"pilot": 3}}})") ==
        "/mass/items/pilot: " + delta +
            ": expected an object (merged into the item \"pilot\") or null (removes it), got a "
            "number");
  CHECK(error(R"({"extends": "base.json", "solver": {"aitkn": null}})") ==
        "/solver/aitkn: " + delta + ": null removes a key of the base, but /solver of " + base +
            " has no key \"aitkn\"; did you mean \"aitken\"?");
  CHECK_THAT(error(R"({"extends": "base.json", "wing": {"stations": {"a": 1}}})"),
             Catch::StartsWith("/wing/stations: " + delta +
                               ": an object merges into an array of the base by item name, but "
                               "/wing/stations of " +
                               base + " is not an array of objects"));
  // Pointers that do not resolve.
  CHECK(error(R"({"extends": "base.json", "overrides": {"/mass/items/batery/x_m": 1}})") ==
        "/overrides/~1mass~1items~1batery~1x_m: " + delta +
            ": the pointer \"/mass/items/batery/x_m\" does not resolve in the config it extends (" +
            base + "): /mass/items has no item named \"batery\"; did you mean \"battery\"?");
  CHECK(error(R"({"extends": "base.json", "overrides": {"/wing/stations/3": 1}})") ==
        "/overrides/~1wing~1stations~13: " + delta +
            ": the pointer \"/wing/stations/3\" does not resolve in the config it extends (" +
            base + "): /wing/stations has no element \"3\" (it has 3)");
  CHECK(error(R"({"extends": "base.json", "overrides": {"/wing/area_m2/x": 1}})") ==
        "/overrides/~1wing~1area_m2~1x: " + delta +
            ": the pointer \"/wing/area_m2/x\" does not resolve in the config it extends (" + base +
            "): /wing/area_m2 is a number, not an object or an array");
  CHECK(error(R"({"extends": "base.json", "overrides": {"/wingz/area_m2": 1}})") ==
        "/overrides/~1wingz~1area_m2: " + delta +
            ": the pointer \"/wingz/area_m2\" does not resolve in the config it extends (" + base +
            "): the top level has no key \"wingz\"; did you mean \"wing\"?");
  CHECK_THAT(error(R"({"extends": "base.json", "overrides": {"wing": 1}})"),
             Catch::StartsWith("/overrides/wing: " + delta + ": \"wing\" is not a JSON pointer"));
  CHECK_THAT(error(R"({"extends": "base.json", "overrides": {"/a~2": 1}})"),
             Catch::StartsWith("/overrides/~1a~02: " + delta + ": \"/a~2\" is not a JSON pointer"));
  fs::remove_all(dir);
}

TEST_CASE("tandem converge on bad input exits 2 naming the file and the pointer",
          "[config][extends][cli]") {
  using tandem::testing::run_tandem;
  const auto dir = fresh_dir("cli");
  write(dir, "a.json", R"({"extends": "b.json"})");
  write(dir, "b.json", R"({"extends": "a.json"})");
  auto result = run_tandem("converge " + (dir / "a.json").string());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err,
             Catch::Contains("/extends: " + (dir / "b.json").string() + ": extends cycle"));
  write(dir, "missing.json", R"({"extends": "nope.json"})");
  result = run_tandem("converge " + (dir / "missing.json").string());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains("cannot open base config"));
  // Issue 21: numbers beyond range and duplicate keys are exit 2, not an internal error.
  write(dir, "overflow.json", R"({"wing_placement": {"area_ratio": 1e400}})");
  result = run_tandem("converge " + (dir / "overflow.json").string());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains("/wing_placement/area_ratio") &&
                             Catch::Contains("beyond the range of a double"));
  write(dir, "twice.json", R"({"solver": {}, "solver": {}})");
  result = run_tandem("converge " + (dir / "twice.json").string());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains("/solver") && Catch::Contains("appears twice"));
  // Paths that are not files: none hangs, each exits 2.
  for (const std::string& path : std::vector<std::string>{"''", ".", dir.string(), "/dev/zero"}) {
    result = run_tandem("converge " + path);
    INFO(path);
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Catch::Contains("cannot open config file"));
  }
  result = run_tandem("converge " + tandem::testing::source_path("configs/wigeon.json") +
                      " --warm-start /dev/zero");
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains("/dev/zero: it is a character device"));
  fs::remove_all(dir);
}

TEST_CASE("A study's base_config may extend; its hash covers the chain, and bad paths exit 2",
          "[config][extends][cli]") {
  using tandem::testing::run_tandem;
  const auto dir = fresh_dir("study");
  json base = json::parse(
      tandem::testing::read_file(tandem::testing::source_path("configs/eval/wing_placement.json")));
  write(dir, "base.json", base.dump(2));
  write(dir, "delta.json", R"({"extends": "base.json", "rear_taper": 0.5})");
  const json study = {{"base_config", "delta.json"},
                      {"run", {{"discipline", "wing_placement"}}},
                      {"design", {{"type", "grid"}}},
                      {"inputs", {{{"name", "wing.area_ratio"}, {"values", {0.9, 1.1}}}}},
                      {"outputs", {"wing.neutral_point_x_m"}}};
  const auto study_path = write(dir, "study.json", study.dump(2));
  const std::string sweep =
      "sweep " + study_path.string() + " --progress none --db " + (dir / "study.sqlite").string();
  auto result = run_tandem(sweep);
  REQUIRE(result.exit_code == 0);
  // A note edited in the base: the resolved config is the same, so the study resumes.
  base["note"] = "edited";
  write(dir, "base.json", base.dump(2));
  result = run_tandem(sweep);
  CHECK(result.exit_code == 0);
  CHECK_THAT(result.out, Catch::Contains("2 recorded before, 0 run now"));
  // A value edited in the base: the resume is refused.
  base["front_taper"] = 0.5;
  write(dir, "base.json", base.dump(2));
  result = run_tandem(sweep);
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains("--restart"));

  // base_config that is not a regular file: exit 2 with the path and the reason, no hang.
  for (const auto& [path, reason] : std::vector<std::pair<std::string, std::string>>{
           {".", "it is a directory, not a file"},
           {"/dev/zero", "it is a character device, not a regular file"},
           {"nope.json", "No such file or directory"}}) {
    json bad = study;
    bad["base_config"] = path;
    const auto bad_path = write(dir, "bad.json", bad.dump(2));
    result = run_tandem("sweep " + bad_path.string() + " --progress none --db " +
                        (dir / "bad.sqlite").string());
    INFO(path);
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err,
               Catch::Contains("/base_config: cannot open base config") && Catch::Contains(reason));
  }
  fs::remove_all(dir);
}
