// Elevon sizing (paper III.C.2, Eq 29-31 with Eq 37 and Eq 1): the Eq 37 fit at its published
// points, hand-computed Eq 1 at stall, the Wigeon's published elevon (reference section 1), the
// sizing trend and bad input. The aileron (III.C.3, Eq 32-38) and `tandem eval` are in
// test_aileron.cpp.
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

const StallWing kFrontStall{.max_lift_coefficient = kFrontMaxLiftCoefficient,
                            .zero_lift_drag = kWingZeroLiftDrag,
                            .aspect_ratio = kWingAspectRatio,
                            .oswald_factor = kOswaldFactor,
                            .moment_ac = kWingMomentCoefficientAc};
const StallWing kRearStall{.max_lift_coefficient = kRearMaxLiftCoefficient,
                           .zero_lift_drag = kWingZeroLiftDrag,
                           .aspect_ratio = kWingAspectRatio,
                           .oswald_factor = kOswaldFactor,
                           .moment_ac = kWingMomentCoefficientAc};
const aero::TandemGeometry kGeometry{.front = {.area_m2 = kWingArea_m2,
                                               .mac_m = kWingMac_m,
                                               .x_ac_m = kFrontXAc_m,
                                               .z_ac_m = kFrontZ_m},
                                     .rear = {.area_m2 = kWingArea_m2,
                                              .mac_m = kWingMac_m,
                                              .x_ac_m = kRearXAc_m,
                                              .z_ac_m = kRearZ_m},
                                     .z_cg_m = kZCg_m,
                                     .rear_velocity_ratio = 1.0};

const DisciplineEntry kElevon = elevon_discipline();

Evaluated elevon(const nlohmann::json& changes = nlohmann::json::object()) {
  return evaluate(kElevon, example(kElevonPath, changes));
}

}  // namespace

TEST_CASE("Eq 37 effectiveness at its published points", "[tail][elevon][aileron]") {
  // Reference section 1, printed to 6 digits.
  CHECK(area_ratio_effectiveness(0.227407) == Approx(0.449666).epsilon(2e-6));
  CHECK(area_ratio_effectiveness(0.115423) == Approx(0.292175).epsilon(2e-6));
  CHECK(area_ratio_effectiveness(0.0) == 0.004942);
  CHECK(area_ratio_effectiveness(1.0) == Approx(-6.624 + 12.07 - 8.292 + 3.295 + 0.004942));
  for (double x = 0.0; x < 0.6; x += 0.05) {
    CHECK(area_ratio_effectiveness(x + 0.05) > area_ratio_effectiveness(x));
  }
}

TEST_CASE("Elevon planform and Eq 30-31", "[tail][elevon]") {
  const ElevonLayout layout{.outer_edge_fraction = 0.99, .fuselage_clearance_m = 0.5};
  const double span_ratio = elevon_span_ratio(kWingSpan_m, layout);
  CHECK(span_ratio == Approx((0.99 * kWingSpan_m - 1.0) / kWingSpan_m).epsilon(1e-15));
  CHECK(span_ratio == Approx(0.868).epsilon(5e-4));  // paper III.C.2, 3 digits
  // Reference section 1: 0.25 x 0.868 x 1.265148 x 8.209297 / 9.910671 = 0.227407.
  CHECK(elevon_area_ratio(0.25 * kWingMac_m, 0.868, kWingSpan_m, kWingArea_m2) ==
        Approx(0.227407).epsilon(2e-6));
  const double derivative = elevon_lift_derivative_per_rad(0.449666, 0.868, kWingLiftSlope_per_rad);
  CHECK(derivative == Approx(0.449666 * 0.868 * kWingLiftSlope_per_rad).epsilon(1e-15));
  CHECK(elevon_lift_change(derivative, 10.0 * kDeg) ==
        Approx(derivative * 10.0 * kDeg).epsilon(1e-15));
}

TEST_CASE("Eq 1 at stall with full elevon", "[tail][elevon]") {
  // By hand, Eq 1 without thrust on S = 2 S_i, c = MAC: front at CL_max + dCL, rear at
  // CL_max - dCL, drag of the polar at those C_L.
  const double dcl = 0.3;
  const double x_cg = 2.5;
  const double cl_f = kFrontMaxLiftCoefficient + dcl, cl_r = kRearMaxLiftCoefficient - dcl;
  const double k = 1.0 / (std::numbers::pi * 6.8 * 0.65);
  const double cd_f = kWingZeroLiftDrag + cl_f * cl_f * k,
               cd_r = kWingZeroLiftDrag + cl_r * cl_r * k;
  const double s = 0.5 / kWingMac_m;  // S_i / (S c)
  const double by_hand = -0.002867 * 0.5 - cd_f * 0.40 * s + cl_f * (x_cg - 0.5) * s +
                         cd_r * 1.005 * s - cl_r * (6.1 - x_cg) * s - 0.002867 * 0.5;
  CHECK(stall_pitch_moment(kGeometry, x_cg, kFrontStall, kRearStall, dcl, dcl) ==
        Approx(by_hand).epsilon(1e-12));
  // It vanishes at the wing placement's Eq 4 limit: the loop through wing.cg_limit_fwd_x_m closes.
  const auto coefficients = [&](const StallWing& w, double cl) {
    return aero::WingCoefficients{
        .lift = cl,
        .drag = aero::wing_drag_coefficient(w.zero_lift_drag, cl, w.aspect_ratio, w.oswald_factor),
        .moment_ac = w.moment_ac};
  };
  const double x_limit = aero::controllability_limit_x_m(kGeometry, coefficients(kFrontStall, cl_f),
                                                         coefficients(kRearStall, cl_r));
  CHECK(stall_pitch_moment(kGeometry, x_limit, kFrontStall, kRearStall, dcl, dcl) ==
        Approx(0.0).margin(1e-12));
  // Reference section 1: the limit is about 2.22 m with the Wigeon's full elevons (dCL = 0.30).
  CHECK(x_limit == Approx(2.22).epsilon(5e-3));
  // Further aft, more nose-up moment.
  CHECK(stall_pitch_moment(kGeometry, 2.6, kFrontStall, kRearStall, dcl, dcl) >
        stall_pitch_moment(kGeometry, 2.5, kFrontStall, kRearStall, dcl, dcl));
}

TEST_CASE("Wigeon elevon: c_e/c = 0.25 (paper III.C.2, reference section 1)",
          "[tail][elevon][wigeon]") {
  const Evaluated e = elevon();
  CHECK(e["elevon.chord_ratio"] == 0.25);
  CHECK(e["elevon.front_span_ratio"] == Approx(0.868).epsilon(5e-4));  // 3 digits printed
  // The design code rounds b_e/b to 0.868 (0.227407, 0.449666); from the 0.5 m clearance exactly
  // b_e/b = 0.868187, so S_e/S_i and tau_e differ from the published 4 digits by 2e-4 and 1e-4.
  CHECK(e["elevon.front_area_ratio"] == Approx(0.2274).epsilon(3e-4));
  CHECK(e["elevon.front_area_ratio"] == Approx(0.227407 * 0.8681869 / 0.868).epsilon(1e-6));
  CHECK(e["elevon.front_effectiveness"] == Approx(0.4497).epsilon(1e-4));
  CHECK(e["elevon.front_chord_m"] == Approx(0.25 * kWingMac_m).epsilon(1e-15));
  CHECK(e["elevon.front_span_m"] == Approx(0.99 * kWingSpan_m - 1.0).epsilon(1e-14));
  CHECK(e["elevon.front_delta_cl"] ==
        Approx(e["elevon.front_effectiveness"] * e["elevon.front_span_ratio"] *
               kWingLiftSlope_per_rad * 10.0 * kDeg)
            .epsilon(1e-14));
  CHECK(e["elevon.front_delta_cl"] == Approx(0.3009).epsilon(1e-3));
  CHECK(e["elevon.rear_delta_cl"] == e["elevon.front_delta_cl"]);  // identical wings
  // Eq 1 at stall with full elevons at the example's forward CG (ours, pinned: a closed form of
  // the inputs, so 1e-9 relative leaves room only for rounding).
  CHECK(e["elevon.stall_cm"] == Approx(0.4041710491868125).epsilon(1e-9));
  CHECK(e.holds("elevon.pitch_up_at_stall"));
}

TEST_CASE("Elevon sized to the smallest chord ratio", "[tail][elevon]") {
  // The wing-box limit is the Wigeon's 0.25 (paper III.C.2); it has no default.
  const nlohmann::json smallest = {
      {"sizing", "smallest_chord_ratio"}, {"chord_ratio", nullptr}, {"max_chord_ratio", 0.25}};
  const Evaluated e = elevon(smallest);
  const double ratio = e["elevon.chord_ratio"];
  // Ours, pinned: the example's forward CG needs 0.0603 of the chord, well inside the 0.25 the
  // paper selects (the search ends on the last double, checked below; 1e-9 relative leaves room
  // for rounding in Eq 1).
  CHECK(ratio == Approx(0.06033768481496392).epsilon(1e-9));
  CHECK(e["elevon.stall_cm"] >= 0.0);  // exactly, at the trim limit
  CHECK(e["elevon.stall_cm"] == Approx(0.0).margin(1e-12));
  CHECK(e.holds("elevon.pitch_up_at_stall"));
  // The next smaller ratio cannot pitch up.
  const auto stall_cm_at = [&](double chord_ratio) {
    return elevon({{"chord_ratio", chord_ratio}})["elevon.stall_cm"];
  };
  CHECK(stall_cm_at(std::nextafter(ratio, 0.0)) < 0.0);
  // A C_m margin needs more elevon.
  nlohmann::json margin = smallest;
  margin["required_stall_cm"] = 0.1;
  const Evaluated m = elevon(margin);
  CHECK(m["elevon.chord_ratio"] > ratio);
  CHECK(m["elevon.stall_cm"] >= 0.1);
  // A forward CG no elevon within the wing box can reach: the limit, with the constraint violated.
  nlohmann::json far_forward = smallest;
  far_forward["coupled"] = {{"cg.x_fwd_m", 1.8}};
  const Evaluated f = elevon(far_forward);
  CHECK(f["elevon.chord_ratio"] == 0.25);
  CHECK(f["elevon.stall_cm"] < 0.0);
  CHECK_FALSE(f.holds("elevon.pitch_up_at_stall"));
  // A forward CG aft enough needs no elevon at all.
  nlohmann::json aft = smallest;
  aft["coupled"] = {{"cg.x_fwd_m", 2.9}};
  CHECK(elevon(aft)["elevon.chord_ratio"] == 0.0);
}

TEST_CASE("More elevon chord, more lift change and more nose-up moment", "[tail][elevon]") {
  double previous_dcl = 0.0, previous_cm = -INFINITY;
  for (const double ratio : {0.05, 0.1, 0.15, 0.2, 0.25, 0.3}) {
    const Evaluated e = elevon({{"chord_ratio", ratio}});
    CHECK(e["elevon.front_delta_cl"] > previous_dcl);
    CHECK(e["elevon.stall_cm"] > previous_cm);
    previous_dcl = e["elevon.front_delta_cl"];
    previous_cm = e["elevon.stall_cm"];
  }
}

TEST_CASE("Bad elevon input names the key", "[tail][elevon][input]") {
  using Catch::Contains;
  CHECK_THAT(input_error(kElevon, example(kElevonPath, {{"chord_ratio", 1.0}})),
             Contains("/chord_ratio") && Contains("(0, 1)"));
  CHECK_THAT(input_error(kElevon, example(kElevonPath, {{"max_deflection_deg", 0.0}})),
             Contains("/max_deflection_deg") && Contains("(0, 90)"));
  CHECK_THAT(input_error(kElevon, example(kElevonPath, {{"max_deflection_deg", 120.0}})),
             Contains("/max_deflection_deg"));
  CHECK_THAT(input_error(kElevon, example(kElevonPath, {{"outer_edge_fraction", 1.2}})),
             Contains("/outer_edge_fraction"));
  CHECK_THAT(input_error(kElevon, example(kElevonPath, {{"sizing", "largest"}})),
             Contains("/sizing") && Contains("smallest_chord_ratio"));
  CHECK_THAT(input_error(kElevon, example(kElevonPath, {{"chord_ratio", nullptr}})),
             Contains("/chord_ratio"));
  // max_chord_ratio belongs to the sizing, not to a fixed ratio: an unknown key there.
  CHECK_THAT(input_error(kElevon, example(kElevonPath, {{"max_chord_ratio", 0.3}})),
             Contains("max_chord_ratio"));
  CHECK_THAT(input_error(kElevon, example(kElevonPath, {{"coupled", {{"cg.z_m", nullptr}}}})),
             Contains("/coupled/cg.z_m"));
  CHECK_THROWS_AS(elevon({{"fuselage_clearance_m", 5.0}}), AnalysisError);
}
