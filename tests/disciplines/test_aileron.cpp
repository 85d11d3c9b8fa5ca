// Aileron sizing (paper III.C.3, Eq 32-38): hand-computed strip theory, the Wigeon's published
// aileron (reference section 1), the design code's tapered Eq 38 geometry (reference section
// 5.5), the Fig 12 trend and intersection, unreachable requirements, bad input and `tandem eval`.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/aero/drag.hpp"
#include "disciplines/aero/pitching_moment.hpp"
#include "disciplines/tail/aileron.hpp"
#include "disciplines/tail/components.hpp"
#include "disciplines/tail/effectiveness.hpp"
#include "disciplines/tail/elevon.hpp"
#include "tests/support/control_surface_fixtures.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::tail;
using namespace tandem::testing::wigeon;
using namespace tandem::testing::control_surfaces;

namespace {

const DisciplineEntry kAileron = aileron_discipline();

Evaluated aileron(const nlohmann::json& changes = nlohmann::json::object()) {
  return evaluate(kAileron, example(kAileronPath, changes));
}

}  // namespace

TEST_CASE("Eq 34-36 strip theory for the Wigeon", "[tail][aileron]") {
  // Eq 35 by hand: -(6.028232 + 0.00347) c_r b (1 + 3 x 0.45) / (24 S) = -0.8146 (reference
  // section 4 item 3).
  const double damping = wing_roll_damping(kWing);
  CHECK(damping == Approx(-(kAirfoilLiftSlope_per_rad + 0.00347) * kWingRootChord_m * kWingSpan_m *
                          2.35 / (24.0 * kWingArea_m2))
                       .epsilon(1e-14));
  CHECK(damping == Approx(-0.8146).epsilon(1e-4));
  // Eq 36 with equal wings: each counts half.
  CHECK(tandem_roll_coefficient(damping, kWing, damping, kWing, 1.0) ==
        Approx(damping).epsilon(1e-15));
  CHECK(tandem_roll_coefficient(1.0, kWing, 0.0, kWing, 1.0) == Approx(0.5).epsilon(1e-15));
  CHECK(tandem_roll_coefficient(0.0, kWing, 1.0, kWing, 0.9) == Approx(0.5 * 0.81).epsilon(1e-15));
  // The design code's front wing counts its exposed span: -0.7462 as in Table 5.
  const double exposed = 1.0 - 1.38 / kWingSpan_m;
  const double aircraft_damping =
      tandem_roll_coefficient(exposed * damping, kWing, damping, kWing, 1.0);
  CHECK(aircraft_damping == Approx(-0.7462).epsilon(1e-4));
  // Eq 34 by hand at the published aileron: b1 = 0.470294 b/2, b2 = 0.99 b/2, tau_a = 0.292175.
  const double b1 = 0.470294 * kWingSpan_m / 2.0, b2 = 0.99 * kWingSpan_m / 2.0;
  const auto integral = [&](double y) {
    return y * y / 2.0 + 2.0 / 3.0 * (0.45 - 1.0) / kWingSpan_m * y * y * y;
  };
  const double derivative = wing_aileron_derivative_per_rad(kWing, 0.292175, b1, b2);
  CHECK(derivative == Approx(-kWingLiftSlope_per_rad * 0.292175 * kWingRootChord_m /
                             (kWingArea_m2 * kWingSpan_m) * (integral(b2) - integral(b1)))
                          .epsilon(1e-14));
  CHECK(derivative == Approx(-0.09817).epsilon(1e-4));  // reference section 1
  // Eq 33 at V_MC = 48 m/s, 30 deg: the published aileron meets 60 deg in 1.3 s (reference
  // section 1: exactly, to the digits printed).
  const double rate =
      steady_roll_rate_rad_s(48.0, kWingSpan_m, derivative, aircraft_damping, 30.0 * kDeg);
  CHECK(rate == Approx(2.0 * 48.0 / kWingSpan_m * derivative / aircraft_damping * 30.0 * kDeg)
                    .epsilon(1e-14));
  CHECK(required_roll_rate_rad_s(60.0 * kDeg, 1.3) == Approx(std::numbers::pi / 3.0 / 1.3));
  CHECK(rate == Approx(required_roll_rate_rad_s(60.0 * kDeg, 1.3)).epsilon(1e-4));
  // Eq 38 for a constant chord, and a tapered one.
  CHECK(aileron_area_ratio(0.3, 0.3, 1.0, 3.0, 10.0) == Approx(0.3 * 2.0 * 2.0 / 10.0));
  CHECK(aileron_area_ratio(0.4, 0.2, 1.0, 3.0, 10.0) == Approx(0.3 * 2.0 * 2.0 / 10.0));
}

TEST_CASE("Wigeon aileron: published S_a/S_i, inner edge from Eq 33 (reference section 1)",
          "[tail][aileron][wigeon]") {
  const Evaluated e = aileron();
  CHECK(e["aileron.area_ratio"] == 0.115423);
  // Published b1 = 0.470294 b/2 rolls 4e-5 faster than required: ours meets it exactly.
  CHECK(e["aileron.inner_edge_fraction"] == Approx(0.470294).epsilon(1e-4));
  CHECK(e["aileron.inner_edge_fraction"] == Approx(0.4703).epsilon(1e-4));  // paper III.C.3
  CHECK(e["aileron.effectiveness"] == Approx(0.292175).epsilon(2e-6));
  CHECK(e["aileron.effectiveness"] == Approx(0.2922).epsilon(1e-4));
  CHECK(e["aileron.cl_delta_a_per_rad"] == Approx(-0.09817).epsilon(1e-4));
  CHECK(e["aileron.roll_damping_cl_p"] == Approx(-0.7462).epsilon(1e-4));
  CHECK(e["aileron.roll_rate_rad_s"] >= e["aileron.required_roll_rate_rad_s"]);
  CHECK(e["aileron.roll_rate_rad_s"] == Approx(std::numbers::pi / 3.0 / 1.3).epsilon(1e-12));
  CHECK(e["aileron.outer_edge_fraction"] == 0.99);
  CHECK(e["aileron.front_inner_edge_y_m"] ==
        Approx(e["aileron.inner_edge_fraction"] * kWingSpan_m / 2.0).epsilon(1e-15));
  CHECK(e["aileron.front_span_m"] ==
        Approx((0.99 - e["aileron.inner_edge_fraction"]) * kWingSpan_m / 2.0).epsilon(1e-14));
  // Eq 38 on the tapered elevon (reference section 5.5): root chord 2 x 0.316287 / 1.45, the
  // chord falling by 2 x 0.55 / b_e per m from y = 0.5 m, b_e = 0.99 b - 1 m.
  const double root = 2.0 * 0.316287 / 1.45, elevon_span = 0.99 * kWingSpan_m - 1.0;
  const double at_b1 = root * (1.0 - 1.1 * (e["aileron.front_inner_edge_y_m"] - 0.5) / elevon_span);
  CHECK(e["aileron.front_root_chord_m"] == Approx(at_b1).epsilon(1e-14));
  CHECK(e["aileron.front_tip_chord_m"] == Approx(0.45 * root).epsilon(1e-14));
  CHECK(e["aileron.max_area_ratio_in_elevon"] ==
        Approx((0.45 * root + at_b1) * e["aileron.front_span_m"] / kWingArea_m2).epsilon(1e-14));
  // The published S_a/S_i with our Eq 33 edge (2.5e-5 b/2 outboard of the published 0.470294)
  // is 2.5e-6 more than the tapered elevon offers there: the published pair lies on both curves
  // to 5 digits only, so Eq 38 is reported violated by 2.2e-5 of S_a/S_i.
  CHECK(e["aileron.max_area_ratio_in_elevon"] == Approx(0.1154205).epsilon(1e-6));
  CHECK(e.margin("aileron.inside_elevon") == Approx(-2.5e-6).epsilon(0.01));
  CHECK(e.holds("aileron.roll_rate"));
  CHECK_FALSE(e.holds("aileron.inside_elevon"));
}

TEST_CASE("Design-code tapered elevon and Eq 38 (reference section 5.5)", "[tail][aileron]") {
  // By hand: mean chord 0.3 m, taper 0.5, from y = 0.5 m over b_e = 4 m (tip at y = 2.5 m): root
  // 2 x 0.3 / 1.5 = 0.4 m, tip 0.2 m, 0.3 m at y = 1.5 m, and from y = 1.5 to 2.5 m on S_i = 10 m2
  // an aileron of (0.2 + 0.3)/2 x 2 x 1 / 10 = 0.05.
  const TaperedElevon simple{
      .inner_edge_y_m = 0.5, .span_m = 4.0, .mean_chord_m = 0.3, .taper = 0.5};
  CHECK(elevon_root_chord_m(simple) == Approx(0.4).epsilon(1e-15));
  CHECK(elevon_tip_chord_m(simple) == Approx(0.2).epsilon(1e-15));
  CHECK(elevon_chord_at_m(simple, 0.5) == Approx(0.4).epsilon(1e-15));
  CHECK(elevon_chord_at_m(simple, 1.5) == Approx(0.3).epsilon(1e-15));
  CHECK(elevon_chord_at_m(simple, 2.5) == Approx(0.2).epsilon(1e-15));
  CHECK(tapered_aileron_area_ratio(simple, 1.5, 2.5, 10.0) == Approx(0.05).epsilon(1e-15));
  CHECK(tapered_aileron_area_ratio(simple, 2.5, 2.5, 10.0) == 0.0);
  // Taper 1 is the constant-chord strip.
  const TaperedElevon strip{
      .inner_edge_y_m = 0.5, .span_m = 4.0, .mean_chord_m = 0.3, .taper = 1.0};
  CHECK(tapered_aileron_area_ratio(strip, 1.0, 2.5, 10.0) ==
        Approx(aileron_area_ratio(0.3, 0.3, 1.0, 2.5, 10.0)).epsilon(1e-15));

  // The Wigeon as the design code draws it: b_e = 0.868 b, c_e = 0.25 c-bar, lambda 0.45. The
  // check values are printed to 6 digits (chords to 5 at b1): relative tolerances of half a unit
  // in the last digit, rounded up.
  const TaperedElevon wigeon{.inner_edge_y_m = 0.5,
                             .span_m = 0.868 * kWingSpan_m,
                             .mean_chord_m = 0.25 * kWingMac_m,
                             .taper = 0.45};
  CHECK(wigeon.span_m == Approx(7.12567).epsilon(1e-6));
  CHECK(elevon_root_chord_m(wigeon) == Approx(0.436258).epsilon(2e-6));
  CHECK(elevon_tip_chord_m(wigeon) == Approx(0.196316).epsilon(3e-6));
  const double b1 = 0.470306, y1 = b1 * kWingSpan_m / 2.0, y2 = 0.99 * kWingSpan_m / 2.0;
  CHECK(y1 == Approx(1.93044).epsilon(3e-6));
  CHECK(y2 - y1 == Approx(2.13316).epsilon(3e-6));
  CHECK(elevon_chord_at_m(wigeon, y1) == Approx(0.33992).epsilon(2e-5));
  const double area_ratio = tapered_aileron_area_ratio(wigeon, y1, y2, kWingArea_m2);
  CHECK(area_ratio == Approx(0.115420).epsilon(5e-6));
  CHECK(area_ratio_effectiveness(area_ratio) == Approx(0.292169).epsilon(5e-6));
  // The design code's hard-coded pair lies on this curve to 6 digits (reference section 5.5).
  CHECK(tapered_aileron_area_ratio(wigeon, 0.470294 * kWingSpan_m / 2.0, y2, kWingArea_m2) ==
        Approx(0.115423).epsilon(5e-6));
}

TEST_CASE("Bad tapered-elevon geometry throws with its message", "[tail][aileron][input]") {
  using Catch::Contains;
  const TaperedElevon ok{.inner_edge_y_m = 0.5, .span_m = 4.0, .mean_chord_m = 0.3, .taper = 0.5};
  TaperedElevon bad = ok;
  bad.taper = 0.0;
  CHECK_THROWS_WITH(elevon_root_chord_m(bad), Contains("taper 0 is outside (0, 1]"));
  bad = ok;
  bad.mean_chord_m = -0.1;
  CHECK_THROWS_WITH(elevon_tip_chord_m(bad), Contains("mean chord -0.1 m") && Contains("> 0"));
  bad = ok;
  bad.span_m = 0.0;
  CHECK_THROWS_WITH(elevon_chord_at_m(bad, 0.5), Contains("span 0 m"));
  CHECK_THROWS_WITH(elevon_chord_at_m(ok, 0.4),
                    Contains("y = 0.4 m is off the elevon, which runs from 0.5 to 2.5 m"));
  CHECK_THROWS_WITH(elevon_chord_at_m(ok, 2.6), Contains("y = 2.6 m is off the elevon"));
  CHECK_THROWS_WITH(tapered_aileron_area_ratio(ok, 2.0, 1.5, 10.0),
                    Contains("outer edge y2 = 1.5 m is inboard of y1 = 2 m"));
  CHECK_THROWS_AS(tapered_aileron_area_ratio(ok, 0.3, 2.5, 10.0), std::invalid_argument);
}

TEST_CASE("Aileron at the intersection of Eq 38 and Eq 33 (paper Fig 12)", "[tail][aileron]") {
  // The default sizing: Eq 38 on the design code's tapered elevon (reference section 5.5).
  const Evaluated e = aileron({{"sizing", nullptr}, {"area_ratio", nullptr}});
  CHECK(e["aileron.area_ratio"] == e["aileron.max_area_ratio_in_elevon"]);
  CHECK(e["aileron.roll_rate_rad_s"] >= e["aileron.required_roll_rate_rad_s"]);
  CHECK(e["aileron.roll_rate_rad_s"] == Approx(std::numbers::pi / 3.0 / 1.3).epsilon(1e-12));
  // Issue 15: within 0.5 % of the paper's 0.1154 at 0.4703 b/2 (Fig 12, III.C.3).
  CHECK(e["aileron.area_ratio"] == Approx(0.1154).epsilon(5e-3));
  CHECK(e["aileron.inner_edge_fraction"] == Approx(0.4703).epsilon(5e-3));
  // Reference section 5.5's intersection, 0.115420 at 0.470306: ours is 1.6e-5 and 1.7e-5 above,
  // mostly from b_e = 0.99 b - 2 w_clear = 0.868187 b where the design code rounds to 0.868 b.
  CHECK(e["aileron.area_ratio"] == Approx(0.115420).epsilon(5e-5));
  CHECK(e["aileron.inner_edge_fraction"] == Approx(0.470306).epsilon(5e-5));
  CHECK(e["aileron.effectiveness"] == Approx(0.292169).epsilon(5e-5));
  CHECK(e["aileron.front_inner_edge_y_m"] == Approx(1.93044).epsilon(5e-5));
  CHECK(e["aileron.front_root_chord_m"] == Approx(0.33992).epsilon(1e-4));
  CHECK(e["aileron.front_tip_chord_m"] == Approx(0.19632).epsilon(3e-5));
  CHECK(e["aileron.front_span_m"] == Approx(2.13316).epsilon(5e-5));
  CHECK(e["aileron.rear_root_chord_m"] == e["aileron.front_root_chord_m"]);
  CHECK(e["aileron.cl_delta_a_per_rad"] == Approx(-0.098168).epsilon(5e-5));
  // Ours at full precision (this build, configs/eval/aileron.json's coupled values).
  CHECK(e["aileron.area_ratio"] == Approx(0.1154218111).epsilon(1e-8));
  CHECK(e["aileron.inner_edge_fraction"] == Approx(0.4703141355).epsilon(1e-8));
  CHECK(e.holds("aileron.roll_rate"));
  CHECK(e.holds("aileron.inside_elevon"));

  // The constant-chord strip (0.25 MAC at every y), kept as an option: S_a/S_i = 0.1262 at
  // b1 = 0.5083 b/2, +9.3 % / +8.1 % from the paper's point (reference section 5.5, the trap).
  const Evaluated strip =
      aileron({{"sizing", "constant_chord_intersection"}, {"area_ratio", nullptr}});
  CHECK(strip["aileron.area_ratio"] == strip["aileron.max_area_ratio_in_elevon"]);
  CHECK(strip["aileron.area_ratio"] == Approx(0.126213).epsilon(1e-5));
  CHECK(strip["aileron.inner_edge_fraction"] == Approx(0.508250).epsilon(1e-5));
  CHECK(strip["aileron.front_root_chord_m"] == 0.316287);
  CHECK(strip["aileron.cl_delta_a_per_rad"] == Approx(-0.09817).epsilon(1e-4));
  CHECK(strip.holds("aileron.roll_rate"));
  CHECK(strip.holds("aileron.inside_elevon"));
}

TEST_CASE("A larger aileron rolls faster (paper Fig 12)", "[tail][aileron]") {
  // At a fixed inner edge the roll rate grows with S_a/S_i through tau_a ...
  double previous = 0.0;
  for (const double ratio : {0.05, 0.1, 0.15, 0.2}) {
    const double tau = area_ratio_effectiveness(ratio);
    const double rate =
        steady_roll_rate_rad_s(48.0, kWingSpan_m,
                               wing_aileron_derivative_per_rad(kWing, tau, 0.47 * kWingSpan_m / 2.0,
                                                               0.99 * kWingSpan_m / 2.0),
                               -0.7462, 30.0 * kDeg);
    CHECK(rate > previous);
    previous = rate;
  }
  // ... so a larger given area ratio meets the requirement with a shorter aileron.
  double previous_edge = 0.0;
  for (const double ratio : {0.08, 0.1, 0.12, 0.14}) {
    const double edge = aileron({{"area_ratio", ratio}})["aileron.inner_edge_fraction"];
    CHECK(edge > previous_edge);
    previous_edge = edge;
  }
  // Roll damping of the whole front wing (Eq 35 as printed) needs a longer aileron.
  const Evaluated full = aileron({{"front_roll_damping", "full_span"}});
  CHECK(full["aileron.roll_damping_cl_p"] == Approx(-0.8146).epsilon(1e-4));
  CHECK(full["aileron.inner_edge_fraction"] < aileron()["aileron.inner_edge_fraction"]);
}

TEST_CASE("Aileron with a given inner edge: the Fig 12 plane", "[tail][aileron]") {
  const auto given = [](const nlohmann::json& changes) {
    return evaluate(kAileron, example(kGivenEdgePath, changes));
  };
  // The published aileron, both given (reference section 1): Eq 33-37 by hand roll at 0.805568
  // rad/s, 3e-5 rad/s above 60 deg in 1.3 s, and Eq 38's tapered elevon offers 0.1154275 by hand
  // (root chord 0.436258 (1 - 1.1 (1.930423 - 0.5) / 7.127202) = 0.339948 m, tip 0.196316 m,
  // 2.133210 m per side), 4.5e-6 more than the published 0.115423.
  const Evaluated published = given(nlohmann::json::object());
  CHECK(published["aileron.inner_edge_fraction"] == 0.470294);
  CHECK(published["aileron.area_ratio"] == 0.115423);
  CHECK(published["aileron.roll_rate_rad_s"] == Approx(0.805568).epsilon(1e-6));
  CHECK(published["aileron.max_area_ratio_in_elevon"] == Approx(0.1154275).epsilon(1e-6));
  CHECK(published.holds("aileron.roll_rate"));
  CHECK(published.holds("aileron.inside_elevon"));
  // The solved inner edge, given back, reproduces the solved aileron.
  const Evaluated solved = aileron();
  const Evaluated same = given({{"inner_edge_fraction", solved["aileron.inner_edge_fraction"]}});
  CHECK(same["aileron.roll_rate_rad_s"] == solved["aileron.roll_rate_rad_s"]);
  CHECK(same["aileron.max_area_ratio_in_elevon"] == solved["aileron.max_area_ratio_in_elevon"]);
  // Off the requirement: S_a/S_i = 0.15 from b1 = 0.6 b/2 rolls at 0.751222 rad/s (by hand,
  // tau_a = 0.35786, C_l_delta_a = -0.091545, C_l_p = -0.74616), too slow, and the tapered
  // elevon there offers only (0.196316 + 0.304101) x 1.600813 / S_i = 0.0808294 (Eq 38).
  const Evaluated off = given({{"area_ratio", 0.15}, {"inner_edge_fraction", 0.6}});
  CHECK(off["aileron.roll_rate_rad_s"] == Approx(0.751222).epsilon(1e-6));
  CHECK(off["aileron.cl_delta_a_per_rad"] == Approx(-0.0915449).epsilon(1e-5));
  CHECK(off["aileron.max_area_ratio_in_elevon"] == Approx(0.0808294).epsilon(1e-6));
  CHECK_FALSE(off.holds("aileron.roll_rate"));
  CHECK_FALSE(off.holds("aileron.inside_elevon"));
  // An intersection sizing with a given edge: the aileron is what Eq 38 offers at that edge, on the
  // tapered elevon, or on the constant-chord strip 2 x 0.316287 x 0.39 b/2 / S_i = 0.102176.
  const Evaluated tapered = given({{"sizing", "tapered_elevon_intersection"},
                                   {"area_ratio", nullptr},
                                   {"inner_edge_fraction", 0.6}});
  CHECK(tapered["aileron.area_ratio"] == tapered["aileron.max_area_ratio_in_elevon"]);
  CHECK(tapered["aileron.area_ratio"] == Approx(0.0808294).epsilon(1e-6));
  const Evaluated strip = given({{"sizing", "constant_chord_intersection"},
                                 {"area_ratio", nullptr},
                                 {"inner_edge_fraction", 0.6}});
  CHECK(strip["aileron.area_ratio"] == strip["aileron.max_area_ratio_in_elevon"]);
  CHECK(strip["aileron.area_ratio"] == Approx(0.102176).epsilon(1e-6));
  // An edge outside (0, 1) is bad input; one inside the fuselage clearance or beyond the
  // elevon's outer edge cannot be evaluated.
  CHECK_THAT(input_error(kAileron, example(kGivenEdgePath, {{"inner_edge_fraction", 1.0}})),
             Catch::Contains("/inner_edge_fraction") && Catch::Contains("(0, 1)"));
  CHECK_THROWS_AS(given({{"inner_edge_fraction", 0.1}}), AnalysisError);
  CHECK_THROWS_AS(given({{"inner_edge_fraction", 0.995}}), AnalysisError);
}

TEST_CASE("An unreachable roll requirement is a violated constraint", "[tail][aileron]") {
  const Evaluated e = aileron({{"bank_time_s", 0.3}});
  CHECK(e["aileron.inner_edge_fraction"] == Approx(2.0 * 0.5 / kWingSpan_m).epsilon(1e-15));
  CHECK(e["aileron.roll_rate_rad_s"] < e["aileron.required_roll_rate_rad_s"]);
  CHECK_FALSE(e.holds("aileron.roll_rate"));
  // A given area ratio larger than the elevon strip offers breaks Eq 38.
  const Evaluated big = aileron({{"area_ratio", 0.3}});
  CHECK_FALSE(big.holds("aileron.inside_elevon"));
  CHECK(big.holds("aileron.roll_rate"));
}

TEST_CASE("Bad aileron input names the key", "[tail][aileron][input]") {
  using Catch::Contains;
  CHECK_THAT(input_error(kAileron, example(kAileronPath, {{"area_ratio", 1.2}})),
             Contains("/area_ratio") && Contains("(0, 1)"));
  CHECK_THAT(input_error(kAileron, example(kAileronPath, {{"max_deflection_deg", 90.0}})),
             Contains("/max_deflection_deg") && Contains("(0, 90)"));
  CHECK_THAT(input_error(kAileron, example(kAileronPath, {{"bank_time_s", 0.0}})),
             Contains("/bank_time_s"));
  // The former name of the constant-chord intersection is refused, with the names that exist.
  CHECK_THAT(input_error(kAileron, example(kAileronPath, {{"sizing", "intersection"}})),
             Contains("/sizing") && Contains("tapered_elevon_intersection") &&
                 Contains("constant_chord_intersection") && Contains("given_area_ratio"));
  CHECK_THAT(input_error(kAileron, example(kAileronPath, {{"front_roll_damping", "half"}})),
             Contains("/front_roll_damping") && Contains("exposed_span"));
  CHECK_THAT(input_error(kAileron, example(kAileronPath, {{"front_airfoil_cd0", nullptr}})),
             Contains("/front_airfoil_cd0"));
  CHECK_THAT(input_error(kAileron, example(kAileronPath,
                                           {{"coupled", {{"elevon.outer_edge_fraction", 1.5}}}})),
             Contains("/coupled/elevon.outer_edge_fraction"));
  CHECK_THROWS_AS(aileron({{"coupled", {{"elevon.fuselage_clearance_m", 4.1}}}}), AnalysisError);
}

TEST_CASE("tandem eval elevon and aileron", "[tail][elevon][aileron][cli]") {
  for (const auto& [name, path] :
       {std::pair{"elevon", kElevonPath}, std::pair{"aileron", kGivenEdgePath}}) {
    const auto ok = testing::run_tandem(std::string("eval ") + name + " " + path);
    CHECK(ok.exit_code == 0);
    CHECK_THAT(ok.out, Catch::Contains(std::string("\"") + name + "."));
  }
  // The published S_a/S_i with the Eq 33 edge overfills the tapered elevon by 2.5e-6 (see
  // "Wigeon aileron: published S_a/S_i, inner edge from Eq 33"): a violated constraint.
  const auto published = testing::run_tandem("eval aileron " + kAileronPath);
  CHECK(published.exit_code == 4);
  CHECK_THAT(published.out, Catch::Contains("aileron.inside_elevon"));
  const auto bad = testing::run_tandem(
      "eval aileron " + testing::write_temp(example(kAileronPath, {{"area_ratio", -0.1}}).dump()));
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err + bad.out, Catch::Contains("area_ratio"));
  const auto violated = testing::run_tandem(
      "eval aileron " + testing::write_temp(example(kAileronPath, {{"bank_time_s", 0.3}}).dump()));
  CHECK(violated.exit_code == 4);
}
