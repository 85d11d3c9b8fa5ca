// Strict config reading: JSON pointers in every message, line and column for malformed JSON,
// unknown keys with the closest known key; hostile input (issue 21 classes 5 and 6: numbers and
// JSON, paths that are not files). Composition by "extends": test_config_extends.cpp.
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
