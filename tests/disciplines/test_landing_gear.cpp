// Landing-gear placement (paper VI, Eq 83-84, Fig 28): each criterion alone against hand
// calculations, the joint solve of Eq 83 and 84, the paper's track width and monotonicity, and
// skids (our extension) with a CG outside the skid contact. The component, `tandem eval`, bad
// input and the skid case checked by hand are in test_landing_gear_component.cpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "core/constraint.hpp"
#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/gear/gear_component.hpp"
#include "disciplines/gear/gear_constraints.hpp"
#include "disciplines/gear/gear_placement.hpp"
#include "tests/support/gear_fixtures.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::gear;
using tandem::testing::gear_fixtures::kDeg;

namespace {

// Solved placements are double-precision roots: compare them to hand closed forms at 1e-12.
constexpr double kSolved = 1e-12;

const WheelBase kWigeonWheels{.nose_x_m = 1.36, .main_x_m = 4.76, .nose_track_ratio = 1.0};

// A requirement set in which only the criteria a test switches on can be active: a rotor and
// the rotated-wing point high above the ground, a tail point far aft with a 1 deg minimum
// tip-back angle (so neither tail strike nor tip-back binds), a generous maximum track.
struct Case {
  std::vector<ClearanceBody> rotors;
  GearRequirements requirements;
};

Case quiet_case() {
  Case c;
  c.rotors = {rotor_disc(0.5, 1.0, 3.0, 0.0, 0.5, 5.0 * kDeg)};
  c.requirements = {
      .wheels = kWigeonWheels,
      .x_cg_fwd_m = 2.541,
      .x_cg_aft_m = 2.609,
      .z_cg_m = 0.6575,
      .max_turnover_angle_rad = 55.0 * kDeg,
      .min_nose_load_fraction = 0.08,
      .min_main_load_fraction = 0.08,
      .wing = {.x_m = 0.5, .y_m = 0.69, .z_m = 5.0, .radius_m = 0.0, .roll_angle_rad = 5.0 * kDeg},
      .rotors = {},
      .tail = {.x_m = 24.76, .z_m = 0.5},
      .min_tip_back_angle_rad = 1.0 * kDeg,
      .max_track_width_m = 100.0};
  return c;
}

Placement solve(Case& c) {
  c.requirements.rotors = c.rotors;
  return place_gear(c.requirements);
}

}  // namespace

TEST_CASE("Eq 83 alone gives the paper's track width at h = 0.9278 m", "[gear][paper]") {
  // Paper VI: h = 0.9278 m, track width 2.220 m, 0.8400 m wider than the 1.38 m fuselage, i.e.
  // 0.4200 m outboard. z_cg = 0.6575 m is what Eq 83 implies (wigeon.md section 2).
  const double half_track_m = turnover_required_distance_m(0.6575 + 0.9278, 55.0 * kDeg);
  // Printed to 3 decimals: half a unit of the last digit.
  CHECK(2.0 * half_track_m == Approx(2.220).margin(0.0005));
  // z_cg is itself rounded to 4 decimals (+-0.00005 m moves the half track by +-0.000035 m).
  CHECK(half_track_m - 0.69 == Approx(0.4200).margin(1e-4));
  CHECK(2.0 * half_track_m - 1.38 == Approx(0.8400).margin(1e-4));
  // Back to the angle: Eq 83 returns 55 deg.
  CHECK(turnover_angle_rad(0.6575 + 0.9278, half_track_m) == Approx(55.0 * kDeg).epsilon(1e-14));
}

TEST_CASE("criterion 1: turn-over distance and track, one track and a tapering one", "[gear]") {
  SECTION("one track width: the CG sits half the track inboard at every x") {
    CHECK(cg_distance_to_tipping_line_m(kWigeonWheels, 1.1, 1.5, 4.5) == 1.1);
    CHECK(turnover_half_track_m(kWigeonWheels, 2.5, 2.6, 1.25) == 1.25);
    CHECK(distance_outboard_of_tipping_line_m(kWigeonWheels, 1.1, 0.5, 4.1) ==
          Approx(3.0).epsilon(1e-15));
  }
  SECTION("single nose wheel (tricycle): Torenbeek's distance to the nose-main line") {
    const WheelBase tricycle{.nose_x_m = 0.0, .main_x_m = 4.0, .nose_track_ratio = 0.0};
    // Line from (0, 0) to (4, 1); the CG at (1, 0): distance |1*1 - 0*4| / sqrt(17).
    CHECK(cg_distance_to_tipping_line_m(tricycle, 1.0, 1.0, 3.0) ==
          Approx(1.0 / std::sqrt(17.0)).epsilon(1e-14));
    // Required 0.2 m at x = 1 (a = 0.25): w = 0.2 / sqrt(0.25^2 - (0.2 / 4)^2).
    const double w = turnover_half_track_m(tricycle, 1.0, 3.0, 0.2);
    CHECK(w == Approx(0.2 / std::sqrt(0.0625 - 0.0025)).epsilon(1e-14));
    CHECK(cg_distance_to_tipping_line_m(tricycle, w, 1.0, 3.0) >= 0.2);
    // The distance tends to a * wheelbase = 1 m as the track grows: 1 m cannot be reached.
    CHECK(std::isinf(turnover_half_track_m(tricycle, 1.0, 3.0, 1.0)));
    // A CG ahead of the nose wheel is outside the tipping lines.
    CHECK(std::isinf(turnover_half_track_m(tricycle, -0.1, 3.0, 0.2)));
  }
  SECTION("a narrower nose track: the forward CG is critical and Eq 83 holds there") {
    Case c = quiet_case();
    c.requirements.wheels.nose_track_ratio = 0.8;
    const Placement p = solve(c);
    const GearAssessment a = assess(c.requirements, p);
    CHECK(a.feasible);
    CHECK(a.nose_track_width_m == Approx(0.8 * a.track_width_m).epsilon(1e-15));
    // Hand form at x_cg = 2.541 m: a = 0.8 + 0.2 (2.541 - 1.36) / 3.4, d = 0.6575 / tan 55 deg,
    // w = d / sqrt(a^2 - (0.2 d / 3.4)^2).
    const double a_fwd = 0.8 + 0.2 * (2.541 - 1.36) / 3.4;
    const double d = 0.6575 / std::tan(55.0 * kDeg);
    const double k = 0.2 * d / 3.4;
    CHECK(p.main_half_track_m == Approx(d / std::sqrt(a_fwd * a_fwd - k * k)).epsilon(1e-14));
    CHECK(a.turnover_angle_rad == Approx(55.0 * kDeg).epsilon(1e-14));
    const double at_aft_m = -distance_outboard_of_tipping_line_m(c.requirements.wheels,
                                                                 p.main_half_track_m, 2.609, 0.0);
    CHECK(at_aft_m > a.cg_distance_m);
  }
  SECTION("the turn-over angle at and beyond the tipping line") {
    CHECK(turnover_angle_rad(1.0, 1.0) == Approx(45.0 * kDeg).epsilon(1e-15));
    CHECK(turnover_angle_rad(1.0, -1.0) == Approx(135.0 * kDeg).epsilon(1e-15));
  }
}

TEST_CASE("criterion 2: load fractions", "[gear]") {
  // (4.76 - 2.609) / 3.4 and (4.76 - 2.541) / 3.4.
  CHECK(nose_load_fraction(kWigeonWheels, 2.609) == Approx(2.151 / 3.4).epsilon(1e-14));
  CHECK(nose_load_fraction(kWigeonWheels, 2.541) == Approx(2.219 / 3.4).epsilon(1e-14));
  CHECK(nose_load_fraction(kWigeonWheels, 1.36) == 1.0);
  CHECK(nose_load_fraction(kWigeonWheels, 4.76) == 0.0);
  Case c = quiet_case();
  c.requirements.x_cg_aft_m = 4.6;  // nose share (4.76 - 4.6) / 3.4 = 0.047 < 0.08
  const GearAssessment a = assess(c.requirements, solve(c));
  CHECK(a.nose_load_fraction_min.value() == Approx(0.16 / 3.4).epsilon(1e-12));
  CHECK_FALSE(a.feasible);
}

TEST_CASE("criterion 3: Eq 84 with the full r_rot, outboard and inboard", "[gear]") {
  const RotatedWing wing{.pivot_x_m = 0.5,
                         .pivot_y_m = 2.0,
                         .root_z_m = 0.3,
                         .dihedral_rad = -0.5 * kDeg,
                         .chord_behind_pivot_m = 1.2,
                         .extra_clearance_m = 0.1,
                         .clearance_angle_rad = 5.0 * kDeg};
  const ClearanceBody point = rotated_wing_lowest_point(wing);
  // z = z_f - 0.1 + y tan(Gamma) - r_rot (erratum 10: the whole length behind the pivot)
  CHECK(point.z_m == Approx(0.2 + 2.0 * std::tan(-0.5 * kDeg) - 1.2).epsilon(1e-15));

  SECTION("point outboard of the wheels: Eq 83 and 84 solved together") {
    Case c = quiet_case();
    c.requirements.wing = point;
    const Placement p = solve(c);
    const double tan_phi = std::tan(5.0 * kDeg), tan_psi = std::tan(55.0 * kDeg);
    const double tan_gamma = std::tan(-0.5 * kDeg);
    const double z_f = 0.3 - 0.1, r_rot = 1.2, y = 2.0, z_cg = 0.6575;
    // Eliminating tw/2 = (z_cg + h) / tan(psi) from Eq 84:
    const double h = (y * (tan_phi - tan_gamma) - z_cg * tan_phi / tan_psi - z_f + r_rot) /
                     (1.0 + tan_phi / tan_psi);
    CHECK(p.height_m == Approx(h).epsilon(kSolved));
    CHECK(2.0 * p.main_half_track_m == Approx(2.0 * (z_cg + h) / tan_psi).epsilon(kSolved));
    // Eq 84 as printed, with r_rot in full, holds at the solution.
    const double tw = 2.0 * p.main_half_track_m;
    CHECK((tan_gamma * y + p.height_m + z_f - r_rot) / (y - tw / 2.0) ==
          Approx(tan_phi).epsilon(1e-10));
    CHECK(p.height_driver == HeightDriver::wing_clearance);
    CHECK(p.track_driver == TrackDriver::turnover);
    const GearAssessment a = assess(c.requirements, p);
    CHECK(a.feasible);
    CHECK(a.wing_point_distance_outboard_m > 0.0);
  }
  SECTION("point inboard of the wheels: only its height counts") {
    RotatedWing inboard = wing;
    inboard.pivot_y_m = 0.69;
    Case c = quiet_case();
    c.requirements.wing = rotated_wing_lowest_point(inboard);
    const Placement p = solve(c);
    CHECK(p.height_m == Approx(1.2 + 0.1 - 0.3 - 0.69 * std::tan(-0.5 * kDeg)).epsilon(kSolved));
    const GearAssessment a = assess(c.requirements, p);
    CHECK(a.wing_point_distance_outboard_m < 0.0);
    CHECK(a.feasible);
  }
}

TEST_CASE("criterion 4: rotor disc clearance", "[gear]") {
  const ClearanceBody disc = rotor_disc(0.5, 4.1, 0.3, -0.5 * kDeg, 0.50293, 5.0 * kDeg);
  CHECK(disc.z_m == Approx(0.3 - 4.1 * std::tan(0.5 * kDeg)).epsilon(1e-15));
  SECTION("outboard disc: tangent to the ground rolled by the clearance angle") {
    const double dy = 2.99;
    const double h = clearance_height_m(disc, dy);
    const double phi = 5.0 * kDeg;
    CHECK(h == Approx((0.50293 + dy * std::sin(phi)) / std::cos(phi) - disc.z_m).epsilon(1e-15));
    // Rolled by phi about the wheel contact, the hub stands exactly one radius off the ground.
    const double hub_m = h + disc.z_m;
    CHECK(hub_m * std::cos(phi) - dy * std::sin(phi) == Approx(0.50293).epsilon(1e-14));
  }
  SECTION("inboard disc: one radius above the ground at the level attitude") {
    CHECK(clearance_height_m(disc, -0.3) == Approx(0.50293 - disc.z_m).epsilon(1e-15));
  }
  SECTION("rotor clearance alone sets the height, jointly with Eq 83") {
    Case c = quiet_case();
    c.rotors = {disc};
    const Placement p = solve(c);
    CHECK(p.height_driver == HeightDriver::rotor_clearance);
    // h = (R + (y - (z_cg + h)/tan psi) sin phi) / cos phi - z, linear in h:
    const double s = std::sin(5.0 * kDeg), co = std::cos(5.0 * kDeg), t = std::tan(55.0 * kDeg);
    const double h = ((0.50293 + (4.1 - 0.6575 / t) * s) / co - disc.z_m) / (1.0 + s / (co * t));
    CHECK(p.height_m == Approx(h).epsilon(kSolved));
    CHECK(assess(c.requirements, p).feasible);
  }
}

TEST_CASE("criterion 5: tip-back", "[gear]") {
  const TailPoint tail{.x_m = 7.348879, .z_m = 0.0};
  CHECK(tip_back_angle_rad(0.9278, 4.76, tail) ==
        Approx(std::atan(0.9278 / 2.588879)).epsilon(1e-15));
  CHECK(tail_strike_height_m(4.76, tail, 15.0 * kDeg) ==
        Approx(2.588879 * std::tan(15.0 * kDeg)).epsilon(1e-15));
  CHECK(cg_angle_from_vertical_rad(0.9278, 4.76, 2.609, 0.6575) ==
        Approx(std::atan(2.151 / 1.5853)).epsilon(1e-15));

  SECTION("the tail-strike angle sets the height") {
    Case c = quiet_case();
    c.requirements.tail = tail;
    c.requirements.min_tip_back_angle_rad = 15.0 * kDeg;
    const Placement p = solve(c);
    CHECK(p.height_driver == HeightDriver::tail_strike);
    CHECK(p.height_m == Approx(2.588879 * std::tan(15.0 * kDeg)).epsilon(kSolved));
    CHECK(tip_back_angle_rad(p.height_m, 4.76, tail) == Approx(15.0 * kDeg).epsilon(1e-12));
    CHECK(assess(c.requirements, p).feasible);
  }
  SECTION("a CG close to the main wheels: widen the track so a lower gear keeps it ahead") {
    Case c = quiet_case();
    c.requirements.x_cg_fwd_m = 2.0;
    c.requirements.x_cg_aft_m = 4.4;  // nose share 0.106 still >= 0.08
    c.requirements.tail = tail;
    c.requirements.min_tip_back_angle_rad = 10.0 * kDeg;
    // The CG angle atan(0.36 / (0.6575 + h)) is at least the tip-back angle atan(h / 2.588879)
    // for h <= 0.691 m. A wing point outboard of the wheels asks for 0.763 m of gear at the
    // turn-over track; widened to about 3.63 m the track lets the gear drop to 0.691 m.
    c.requirements.wing = {.x_m = 0.5, .y_m = 4.0, .z_m = -0.5, .roll_angle_rad = 5.0 * kDeg};
    c.requirements.max_track_width_m = 8.0;
    const Placement p = solve(c);
    CHECK(p.track_driver == TrackDriver::tip_back);
    const GearAssessment a = assess(c.requirements, p);
    CHECK(a.feasible);
    // On the boundary: the CG angle equals the required angle (to the bisection's resolution).
    CHECK(a.cg_angle_from_vertical_rad == Approx(a.required_cg_angle_rad).epsilon(1e-9));
    CHECK(a.cg_distance_m > a.turnover_required_distance_m);
    const double h_up = (-0.6575 + std::sqrt(0.6575 * 0.6575 + 4.0 * 0.36 * 2.588879)) / 2.0;
    CHECK(p.height_m == Approx(h_up).epsilon(1e-9));
    CHECK(p.main_half_track_m == Approx(4.0 - (h_up - 0.5) / std::tan(5.0 * kDeg)).epsilon(1e-9));
    SECTION("and no placement when the maximum track does not allow it") {
      c.requirements.max_track_width_m = 3.0;
      const Placement q = solve(c);
      CHECK(q.track_driver == TrackDriver::turnover);
      const GearAssessment b = assess(c.requirements, q);
      CHECK_FALSE(b.feasible);
      CHECK(b.cg_angle_from_vertical_rad < b.required_cg_angle_rad);
    }
  }
}

TEST_CASE("a required track beyond the maximum: no placement, flagged", "[gear]") {
  Case c = quiet_case();
  c.requirements.wing = {.x_m = 0.5, .y_m = 2.0, .z_m = -1.0, .roll_angle_rad = 5.0 * kDeg};
  c.requirements.max_track_width_m = 2.0;
  const Placement p = solve(c);
  CHECK(p.track_driver == TrackDriver::max_track_width);
  CHECK(2.0 * p.main_half_track_m == 2.0);
  const GearAssessment a = assess(c.requirements, p);
  CHECK_FALSE(a.feasible);
  CHECK(a.cg_distance_m < a.turnover_required_distance_m);
  // The height is the one the wing needs at the maximum track (it meets its own criterion).
  CHECK(p.height_m >= a.wing_clearance_height_m);
  CHECK(p.height_m == Approx(1.0 + (2.0 - 1.0) * std::tan(5.0 * kDeg)).epsilon(kSolved));
}

TEST_CASE("nothing needs a gear: the fuselage stands on the ground", "[gear]") {
  Case c = quiet_case();
  const Placement p = solve(c);
  CHECK(p.height_m == 0.0);
  CHECK(p.height_driver == HeightDriver::none);
  CHECK(2.0 * p.main_half_track_m == Approx(2.0 * 0.6575 / std::tan(55.0 * kDeg)).epsilon(1e-15));
}

TEST_CASE("monotonicity: higher CG, wider track; larger clearance angle, taller gear", "[gear]") {
  Case c = quiet_case();
  c.requirements.wing = rotated_wing_lowest_point({.pivot_x_m = 0.5,
                                                   .pivot_y_m = 2.0,
                                                   .root_z_m = 0.3,
                                                   .dihedral_rad = -0.5 * kDeg,
                                                   .chord_behind_pivot_m = 1.2,
                                                   .extra_clearance_m = 0.1,
                                                   .clearance_angle_rad = 5.0 * kDeg});
  double previous_track_m = 0.0;
  for (const double z_cg : {0.4, 0.6, 0.8, 1.0, 1.2}) {
    c.requirements.z_cg_m = z_cg;
    const double track_m = 2.0 * solve(c).main_half_track_m;
    CHECK(track_m > previous_track_m);
    previous_track_m = track_m;
  }
  c.requirements.z_cg_m = 0.6575;
  double previous_height_m = 0.0;
  for (const double phi_deg : {2.0, 5.0, 10.0, 20.0}) {
    c.requirements.wing.roll_angle_rad = phi_deg * kDeg;
    const double height_m = solve(c).height_m;
    CHECK(height_m > previous_height_m);
    previous_height_m = height_m;
  }
  // With the wing point inboard of the wheels the angle no longer matters (Wigeon case).
  c.requirements.wing.y_m = 0.69;
  c.requirements.wing.roll_angle_rad = 2.0 * kDeg;
  const double low_angle_m = solve(c).height_m;
  c.requirements.wing.roll_angle_rad = 20.0 * kDeg;
  CHECK(solve(c).height_m == low_angle_m);
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Skids whose only possible height requirement is none (everything high above the ground, the
// tail far aft with a 1 deg tip-back angle): the gear height is 0, so angles follow by hand.
GearRequirements quiet_skids(double x_cg_fwd_m, double x_cg_aft_m) {
  return {
      .wheels = {.nose_x_m = 1.0, .main_x_m = 4.0, .nose_track_ratio = 1.0},
      .x_cg_fwd_m = x_cg_fwd_m,
      .x_cg_aft_m = x_cg_aft_m,
      .z_cg_m = 0.6,
      .max_turnover_angle_rad = 55.0 * kDeg,
      .min_nose_load_fraction = 0.0,
      .min_main_load_fraction = 0.0,
      .wing = {.x_m = 0.5, .y_m = 0.5, .z_m = 5.0, .radius_m = 0.0, .roll_angle_rad = 5.0 * kDeg},
      .rotors = {},
      .tail = {.x_m = 24.0, .z_m = 0.5},
      .min_tip_back_angle_rad = 1.0 * kDeg,
      .max_track_width_m = 100.0,
      .type = GearType::skids,
      .min_tip_forward_angle_rad = 15.0 * kDeg};
}

GearAssessment assess_skids(double x_cg_fwd_m, double x_cg_aft_m) {
  const GearRequirements r = quiet_skids(x_cg_fwd_m, x_cg_aft_m);
  return assess(r, place_gear(r));
}

// A skid constraint's margin at an assessed value and lower bound.
double skid_margin(const std::string& name, double value, double lower) {
  for (ConstraintSpec& spec : gear_constraints(GearType::skids)) {
    if (spec.name == name) return evaluate_constraint(spec, "rad", value, lower, kInfinity).margin;
  }
  FAIL("no skid constraint " << name);
  return 0.0;
}

}  // namespace

TEST_CASE("skids: a CG outside the skid contact violates tip-forward or tip-back",
          "[gear][skids]") {
  // h = 0 (no height requirement is positive), z_cg 0.6 m, contact from x 1 to 4 m. Hand values
  // to 10 significant digits, hence 1e-9 relative.
  const double min_forward_rad = 15.0 * kDeg;
  SECTION("inside: both hold, and criterion 2 is not computed") {
    const GearAssessment a = assess_skids(2.0, 2.5);
    CHECK(a.feasible);
    CHECK_FALSE(a.nose_load_fraction_min.has_value());
    CHECK_FALSE(a.main_load_fraction_min.has_value());
    CHECK(a.front_cg_angle_from_vertical_rad.has_value());
  }
  SECTION("forward CG ahead of the front end") {
    // atan2(0.8 - 1.0, 0.6) = -0.3217505544 rad; margin against 15 deg (0.2617993878 rad):
    // -0.5835499422 rad, negative: violated.
    REQUIRE(place_gear(quiet_skids(0.8, 2.5)).height_m == 0.0);
    const GearAssessment a = assess_skids(0.8, 2.5);
    CHECK_FALSE(a.feasible);
    const double margin = skid_margin("gear.tip_forward",
                                      a.front_cg_angle_from_vertical_rad.value(), min_forward_rad);
    CHECK(margin == Approx(-0.5835499422).epsilon(1e-9));
    CHECK(a.cg_angle_from_vertical_rad >= a.required_cg_angle_rad);  // the aft CG is inside
  }
  SECTION("aft CG behind the rear end") {
    // atan2(4.0 - 4.3, 0.6) = -0.4636476090 rad against the tip-back angle of the tail (x 24,
    // z 0.5), atan(0.5 / 20) = 0.02499479361 rad (above the 1 deg minimum): -0.4886424026 rad.
    const GearAssessment a = assess_skids(2.0, 4.3);
    CHECK_FALSE(a.feasible);
    CHECK(a.required_cg_angle_rad == Approx(0.02499479361).epsilon(1e-9));
    CHECK(skid_margin("gear.tip_back", a.cg_angle_from_vertical_rad, a.required_cg_angle_rad) ==
          Approx(-0.4886424026).epsilon(1e-9));
    CHECK(a.front_cg_angle_from_vertical_rad.value() >= min_forward_rad);
  }
  SECTION("the angle criterion keeps the CG inside by more than the contact's end") {
    // The edge: 15 deg behind the front end, x = 1 + 0.6 tan 15 deg = 1.160769 m.
    const double edge_m = 1.0 + 0.6 * std::tan(min_forward_rad);
    CHECK(assess_skids(edge_m + 1e-3, 2.5).feasible);
    CHECK_FALSE(assess_skids(edge_m - 1e-3, 2.5).feasible);
  }
}

TEST_CASE("skids: tip-forward widens the track so that a lower gear keeps the CG behind the front",
          "[gear][skids]") {
  // A rotor disc (hub y 3 m, z 0.3 m, R 0.6 m, 5 deg roll) sets h = 0.4975 m at the turn-over
  // track; the forward CG 0.27 m behind the front end then sits 13.8 deg from the vertical, short
  // of 15 deg. Tip-forward allows h <= 0.27 / tan 15 deg - 0.6 = 0.4076537180 m, which the disc
  // allows from (0.6 + (3 - w) sin 5 deg) / cos 5 deg - 0.3 = h: w = 1.795708938 m, track
  // 3.591417876 m (hand values to 10 digits).
  GearRequirements r = quiet_skids(1.27, 2.5);
  const std::vector<ClearanceBody> rotors = {rotor_disc(0.5, 3.0, 0.3, 0.0, 0.6, 5.0 * kDeg)};
  r.rotors = rotors;
  const Placement p = place_gear(r);
  CHECK(p.track_driver == TrackDriver::tip_back);
  CHECK(p.height_m == Approx(0.4076537180).epsilon(1e-9));
  CHECK(2.0 * p.main_half_track_m == Approx(3.591417876).epsilon(1e-9));
  const GearAssessment a = assess(r, p);
  CHECK(a.feasible);
  CHECK(a.front_cg_angle_from_vertical_rad.value() == Approx(15.0 * kDeg).epsilon(1e-9));
}
