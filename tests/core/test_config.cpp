// Strict config reading: JSON pointers in every message, line and column for malformed JSON,
// unknown keys with the closest known key.
#include <catch2/catch.hpp>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"
#include "tests/support/input_error.hpp"

using namespace tandem;

namespace {

using tandem::testing::error_of;

}  // namespace

TEST_CASE("Malformed JSON names the line and column", "[config]") {
  const std::string text = "{\n  \"a\": 1,\n  \"b\": ]\n}";
  CHECK_THAT(error_of([&] { (void)ConfigDocument::parse(text, "bad.json"); }),
             Catch::Contains("bad.json: malformed JSON at line 3, column 8"));
  CHECK_THAT(error_of([] { (void)ConfigDocument::parse("[1, 2]", "list.json"); }),
             Catch::Contains("must be a JSON object"));
  CHECK_THAT(error_of([] { (void)ConfigDocument::load("/nonexistent/x.json"); }),
             Catch::Contains("cannot open config file /nonexistent/x.json"));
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
