// Strict config reading: JSON pointers in every message, line and column for malformed JSON,
// unknown keys with the closest known key; hostile input (issue 21 classes 5 and 6: numbers and
// JSON, paths that are not files); config composition by "extends" (issue 14 item 5).
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/run_cli.hpp"

using namespace tandem;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

using tandem::testing::error_of;

// A fresh directory for the files of one test.
fs::path fresh_dir(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("tandem_config_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The resolved JSON of the config at `path`.
json resolved(const fs::path& path) { return ConfigDocument::load(path)->json(); }

}  // namespace

TEST_CASE("Malformed JSON names the line and column", "[config]") {
  const std::string text = "{\n  \"a\": 1,\n  \"b\": ]\n}";
  CHECK_THAT(error_of([&] { (void)ConfigDocument::parse(text, "bad.json"); }),
             Catch::Contains("bad.json: malformed JSON at line 3, column 8"));
  CHECK_THAT(error_of([] { (void)ConfigDocument::parse("[1, 2]", "list.json"); }),
             Catch::Contains("must be a JSON object"));
  CHECK(error_of([] { (void)ConfigDocument::load("/nonexistent/x.json"); }) ==
        "cannot open config file /nonexistent/x.json: No such file or directory");
}

TEST_CASE("Typed getters check type and range and name the pointer", "[config]") {
  const auto doc = ConfigDocument::parse(
      R"({"wing": {"area_m2": -2, "name": 5, "count": 2.5, "flag": "yes", "ratio": 0.5}})", "t");
  const ConfigNode wing = ConfigNode::root(doc).object("wing");
  CHECK_THAT(
      error_of([&] { (void)wing.number("area_m2", "m2", positive()); }),
      Catch::Contains("/wing/area_m2: value -2 m2 is outside the allowed range (0, inf) m2"));
  CHECK_THAT(error_of([&] { (void)wing.string("name"); }),
             Catch::Contains("/wing/name: expected a string, got a number 5"));
  CHECK_THAT(error_of([&] { (void)wing.integer("count", 1, 10); }),
             Catch::Contains("/wing/count: expected a whole number in [1, 10]"));
  CHECK_THAT(error_of([&] { (void)wing.boolean("flag", false); }),
             Catch::Contains("/wing/flag: expected true or false"));
  CHECK_THAT(error_of([&] { (void)wing.number("span_m", "m", positive()); }),
             Catch::Contains("/wing/span_m: missing required key \"span_m\""));
  CHECK(wing.number("ratio", "-", open_unit_interval()) == 0.5);
  CHECK(wing.number("taper", "-", unit_interval(), 0.45) == 0.45);
}

TEST_CASE("Unknown keys are reported with the closest known key", "[config]") {
  const auto doc = ConfigDocument::parse(
      R"({"note": "free text", "wing": {"totl_area_m2": 19.8, "note_x": "ok"}})", "t");
  const ConfigNode wing = ConfigNode::root(doc).object("wing");
  (void)wing.number("total_area_m2", "m2", positive(), 19.8);  // asked for, absent
  CHECK_THAT(error_of([&] { doc->check_unknown_keys(); }),
             Catch::Contains("/wing/totl_area_m2: unknown key \"totl_area_m2\"; did you mean "
                             "\"total_area_m2\"?"));
}

TEST_CASE("An unknown section without a close match gets no suggestion", "[config]") {
  const auto doc = ConfigDocument::parse(R"({"zzz": {}})", "t");
  (void)ConfigNode::root(doc).has("wing_placement");
  CHECK(error_of([&] { doc->check_unknown_keys(); }) == "/zzz: unknown key \"zzz\"");
}

TEST_CASE("Choices list the allowed values", "[config]") {
  const auto doc = ConfigDocument::parse(R"({"order": "front_to_bak"})", "t");
  CHECK_THAT(error_of([&] {
               (void)ConfigNode::root(doc).choice("order", {"front_to_back", "back_to_front"});
             }),
             Catch::Contains("is not one of front_to_back, back_to_front; did you mean "
                             "\"front_to_back\"?"));
}

TEST_CASE("Text helpers", "[config]") {
  CHECK(edit_distance("kitten", "sitting") == 3);
  const std::vector<std::string> keys{"mass_kg", "x_m", "y_m"};
  CHECK(closest_match("mass_gk", keys) == "mass_kg");
  CHECK(closest_match("completely_different", keys).empty());
  CHECK(format_number(0.1) == "0.1");
  CHECK(format_number(std::nan("")) == "nan");
  CHECK(Bounds{}.describe() == "any finite value");
  CHECK(closed(0, 90).describe() == "[0, 90]");
  CHECK_FALSE(positive().contains(0.0));
  CHECK_FALSE(any_value().contains(std::numeric_limits<double>::infinity()));
}

// ---------------------------------------------------------------------------------------------
// Issue 21 class 6: every path the engine reads is a regular file below the size limit.

TEST_CASE("Paths that are not regular files are refused naming the path and the reason",
          "[config][input]") {
  const auto dir = fresh_dir("paths");
  CHECK(error_of([] { (void)ConfigDocument::load(""); }) ==
        "cannot open config file \"\": the path is empty");
  CHECK(error_of([] { (void)ConfigDocument::load("."); }) ==
        "cannot open config file .: it is a directory, not a file");
  CHECK(error_of([&] { (void)ConfigDocument::load(dir); }) ==
        "cannot open config file " + dir.string() + ": it is a directory, not a file");
  // /dev/zero would read until memory runs out; it is refused without a read.
  CHECK(error_of([] { (void)read_json_file("/dev/zero", "warm-start file", "--warm-start"); }) ==
        "--warm-start: cannot open warm-start file /dev/zero: it is a character device, not a "
        "regular file");
  // A FIFO without a writer would block forever on open; it is refused without an open.
  const auto fifo = dir / "fifo.json";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(error_of([&] { (void)ConfigDocument::load(fifo); }) ==
        "cannot open config file " + fifo.string() +
            ": it is a FIFO (named pipe), not a regular file");
  // Over the limit (a sparse file: no disk space used).
  const auto big = write(dir, "big.json", "{}");
  fs::resize_file(big, kMaxInputFileBytes + 1);
  CHECK(error_of([&] { (void)ConfigDocument::load(big); }) ==
        "cannot open config file " + big.string() +
            ": it is 67108865 bytes, more than the 64 MiB "
            "limit for an input file");
  // A symlink to a regular file is that file.
  const auto file = write(dir, "ok.json", R"({"a": 1})");
  fs::create_symlink(file, dir / "link.json");
  CHECK(ConfigDocument::load(dir / "link.json")->json() == json{{"a", 1}});
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// Issue 21 class 5: numbers and JSON. Every refusal is an InputError (exit 2) with the pointer.

TEST_CASE("A number beyond double range names its pointer", "[config][input]") {
  CHECK(
      error_of([] { (void)ConfigDocument::parse(R"({"wing": {"area_m2": 1e400}})", "t.json"); }) ==
      "/wing/area_m2: t.json: the number 1e400 at line 1, column 22 is beyond the range of a "
      "double (about 1.8e308)");
  CHECK_THAT(error_of([] { (void)ConfigDocument::parse(R"({"a": [1, -1e999]})", "t.json"); }),
             Catch::StartsWith("/a/1: t.json: the number -1e999 "));
  const std::string digits(400, '7');
  CHECK_THAT(
      error_of([&] { (void)ConfigDocument::parse("{\"x\": [" + digits + "]}", "t.json"); }),
      Catch::StartsWith("/x/0: t.json: the number 77777777777777777777... (400 characters) at "
                        "line 1, column 8 is beyond the range of a double"));
  // Tiny numbers underflow to zero or a subnormal, which is a number: accepted.
  CHECK(ConfigDocument::parse(R"({"a": 1e-400})", "t")->json()["a"] == 0.0);
  // A big integer that fits a double is a double.
  CHECK(ConfigDocument::parse("{\"a\": 1" + std::string(30, '0') + "}", "t")->json()["a"] == 1e30);
}

TEST_CASE("A key given twice in one object names the pointer and the key", "[config][input]") {
  CHECK(error_of([] {
          (void)ConfigDocument::parse(R"({"mass": {"items": [{"name": "a", "x_m": 1, "x_m": 2}]}})",
                                      "t.json");
        }) ==
        "/mass/items/0/x_m: t.json: the key \"x_m\" appears twice in one object (JSON keys "
        "must be unique)");
  CHECK_THAT(
      error_of([] { (void)ConfigDocument::parse(R"({"a": 1, "b": {}, "a": 2})", "t.json"); }),
      Catch::StartsWith("/a: t.json: the key \"a\" appears twice"));
  // The same key in two objects is fine.
  CHECK(ConfigDocument::parse(R"({"a": {"x": 1}, "b": {"x": 2}})", "t")->json()["b"]["x"] == 2);
  // Duplicates in a study or a warm start are refused too (read_json_file).
  const auto dir = fresh_dir("duplicates");
  const auto file = write(dir, "study.json", R"({"inputs": [], "inputs": []})");
  CHECK(error_of([&] { (void)read_json_file(file, "study file"); }) ==
        "/inputs: " + file.string() +
            ": the key \"inputs\" appears twice in one object (JSON keys must be unique)");
  fs::remove_all(dir);
}

TEST_CASE("Keys with '/', '~' or a NUL are escaped in pointers and messages", "[config][input]") {
  // RFC 6901: "~" is "~0", "/" is "~1".
  const auto doc = ConfigDocument::parse(R"({"wing": {"a/b~c": 1}})", "t");
  (void)ConfigNode::root(doc).object("wing");
  CHECK(error_of([&] { doc->check_unknown_keys(); }) == "/wing/a~1b~0c: unknown key \"a/b~c\"");
  CHECK(ConfigNode::root(doc).object("wing").pointer_of("x/y") == "/wing/x~1y");
  CHECK(pointer_token("~/") == "~0~1");
  // A NUL (or any control character) is shown escaped: the message is not cut at it.
  const auto nul = ConfigDocument::parse("{\"x\\u0000y\": 1}", "t");
  CHECK(error_of([&] { nul->check_unknown_keys(); }) == "/x\\u0000y: unknown key \"x\\u0000y\"");
  const auto choice = ConfigDocument::parse("{\"order\": \"a\\u0000b\"}", "t");
  CHECK_THAT(error_of([&] { (void)ConfigNode::root(choice).choice("order", {"ab"}); }),
             Catch::StartsWith("/order: \"a\\u0000b\" is not one of ab"));
  const auto string = ConfigDocument::parse("{\"n\": \"\\u0000\", \"s\": 1}", "t");
  CHECK(error_of([&] { (void)ConfigNode::root(string).number("n", "m", positive()); }) ==
        "/n: expected a number m, got a string \"\\u0000\"");
}

TEST_CASE("Invalid UTF-8, raw control characters and deep nesting are malformed JSON",
          "[config][input]") {
  CHECK(error_of([] { (void)ConfigDocument::parse("{\"name\": \"a\xff\"}", "t.json"); }) ==
        "/name: t.json: malformed JSON at line 1, column 12: syntax error while parsing value - "
        "invalid string: ill-formed UTF-8 byte; last read: '\"a\\xff'");
  CHECK_THAT(error_of([] { (void)ConfigDocument::parse("{\"\xc3\x28\": 1}", "t.json"); }),
             Catch::Contains("t.json: malformed JSON") && Catch::Contains("ill-formed UTF-8"));
  // A raw NUL inside a string: refused, and the message is whole.
  const std::string raw_nul("{\"a\": \"x\0y\"}", 12);
  CHECK_THAT(error_of([&] { (void)ConfigDocument::parse(raw_nul, "t.json"); }),
             Catch::StartsWith("/a: t.json: malformed JSON at line 1, column 9") &&
                 Catch::Contains("\\u0000"));
  // Valid UTF-8 stays as it is.
  CHECK(ConfigDocument::parse("{\"note\": \"10 \xc2\xb0\"}", "t")->json()["note"] == "10 \xc2\xb0");
  const std::string deep = std::string(300, '[') + std::string(300, ']');
  // The pointer is /a then 255 times /0 (the 256th array is one too many).
  std::string pointer = "/a";
  for (int i = 0; i < 255; ++i) pointer += "/0";
  CHECK(error_of([&] { (void)ConfigDocument::parse("{\"a\": " + deep + "}", "t.json"); }) ==
        pointer + ": t.json: JSON nested deeper than 256 levels");
}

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
