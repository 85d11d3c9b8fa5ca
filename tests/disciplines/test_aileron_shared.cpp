// Elevons that are also the ailerons (issue 16: the Vahana's four surfaces, one per half wing,
// each working as elevon and aileron): `sizing: shared_elevon` takes the whole elevon as the
// aileron and rolls it with the travel the cruise trim leaves. Our extension of paper III.C.3,
// docs/equations.md.
#include <catch2/catch.hpp>
#include <string>

#include "disciplines/tail/components.hpp"
#include "tests/support/control_surface_fixtures.hpp"

using namespace tandem;
using namespace tandem::testing::control_surfaces;

namespace {

// The Wigeon aileron example with its elevon shared: a 20 deg surface of which the trim may use
// half, so 10 deg roll.
nlohmann::json shared(double trim_share = 0.5) {
  return example(
      kAileronPath,
      {{"sizing", "shared_elevon"},
       {"area_ratio", nullptr},
       {"max_deflection_deg", nullptr},
       {"coupled",
        {{"elevon.max_deflection_deg", 20.0}, {"trim.max_elevon_travel_share", trim_share}}}});
}

// The elevon's inner edge over the half span: the 0.5 m clearance on the 8.209297 m span.
constexpr double kInnermost = 2.0 * 0.5 / 8.209297;

}  // namespace

TEST_CASE("A shared elevon rolls as the whole elevon at the travel the trim leaves",
          "[tail][aileron][shared]") {
  const Evaluated e = evaluate(aileron_discipline(), shared());
  CHECK(e["aileron.roll_deflection_deg"] == Approx(10.0).epsilon(1e-15));
  CHECK(e["aileron.inner_edge_fraction"] == Approx(kInnermost).epsilon(1e-15));
  CHECK(e["aileron.area_ratio"] == e["aileron.max_area_ratio_in_elevon"]);
  // The same surface as an aileron with its inner edge given at the elevon's and 10 deg of its
  // own travel: the same Eq 33-38, so the same roll rate to the last bit.
  const Evaluated separate = evaluate(
      aileron_discipline(), example(kAileronPath, {{"sizing", "tapered_elevon_intersection"},
                                                   {"area_ratio", nullptr},
                                                   {"inner_edge_fraction", kInnermost},
                                                   {"max_deflection_deg", 10.0}}));
  CHECK(e["aileron.roll_rate_rad_s"] == Approx(separate["aileron.roll_rate_rad_s"]).epsilon(1e-15));
  CHECK(e["aileron.area_ratio"] == Approx(separate["aileron.area_ratio"]).epsilon(1e-15));
  // Eq 33 is linear in the deflection: a trim that may use three quarters leaves half the roll.
  const Evaluated tighter = evaluate(aileron_discipline(), shared(0.75));
  CHECK(tighter["aileron.roll_rate_rad_s"] ==
        Approx(0.5 * e["aileron.roll_rate_rad_s"]).epsilon(1e-14));
  // Nothing is sized: the roll requirement is checked, Eq 38 holds by definition.
  const auto constraints = e.problem.model->evaluate_constraints(e.values);
  REQUIRE(constraints.size() == 1);
  CHECK(constraints[0].name == "aileron.roll_rate");
  CHECK_FALSE(constraints[0].active_by_sizing);
  CHECK(e.holds("aileron.roll_rate") ==
        (e["aileron.roll_rate_rad_s"] >= e["aileron.required_roll_rate_rad_s"]));
}

TEST_CASE("A shared elevon takes its travel from the elevon, not a key of its own",
          "[tail][aileron][shared][input]") {
  using Catch::Contains;
  nlohmann::json own_travel = shared();
  own_travel["max_deflection_deg"] = 25.0;
  CHECK_THAT(input_error(aileron_discipline(), own_travel), Contains("/max_deflection_deg"));
  nlohmann::json no_share = shared();
  no_share["coupled"].erase("trim.max_elevon_travel_share");
  CHECK_THAT(input_error(aileron_discipline(), no_share), Contains("trim.max_elevon_travel_share"));
}
