// Vertical tail and rudder sizing (paper III.C.1, Eq 11-28): the physics functions at hand-computed
// points, the three variants of reference section 4 item 7 at x_cg = 2.604 m, paper Fig 9, the
// Fig 8 trend, an unreachable requirement, bad input and `tandem eval`.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/tail/components.hpp"
#include "disciplines/tail/effectiveness.hpp"
#include "disciplines/tail/vertical_tail.hpp"
#include "tests/support/discipline_eval.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::tail;
using namespace tandem::testing::wigeon;
using tandem::testing::Evaluated;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const LateralReference kReference{.area_m2 = 2.0 * kWingArea_m2, .span_m = kWingSpan_m};
constexpr FinRoot kFuselageEnd{.edge = RootEdge::trailing, .x_m = kFuselageLength_m};
const VerticalTailShape kShape{.aspect_ratio = 1.4,
                               .taper = 0.4,
                               .sweep_trailing_edge_rad = 25.0 * kDeg,
                               .sweep_conversion_taper = 0.4};

const std::string kEvalPath = eval_path("vertical_tail");

// The eval example with `changes` merged in (null deletes a key).
nlohmann::json example(const nlohmann::json& changes = nlohmann::json::object()) {
  return eval_example("vertical_tail", changes);
}

Evaluated evaluate(const nlohmann::json& section) {
  return testing::evaluate(vertical_tail_discipline(), section);
}

std::string input_error_path(const nlohmann::json& section) {
  return testing::input_error(vertical_tail_discipline(), section);
}

}  // namespace

TEST_CASE("Eq 27 rudder effectiveness", "[tail][vertical_tail]") {
  // 1.129 * 0.24^0.4044 - 0.1772, by hand; reference section 1 prints tau_r = 0.45674.
  CHECK(rudder_effectiveness(0.24) == Approx(0.4567447).epsilon(1e-6));
  // Printed to 5 digits: within half a unit of the last.
  CHECK(rudder_effectiveness(0.24) == Approx(0.45674).epsilon(0.0).margin(5e-6));
  CHECK(rudder_effectiveness(1.0) == Approx(1.129 - 0.1772).epsilon(1e-12));
  for (double ratio = 0.15; ratio < 0.4; ratio += 0.05) {
    CHECK(rudder_effectiveness(ratio + 0.05) > rudder_effectiveness(ratio));
  }
}

TEST_CASE("The tail is a half wing (erratum 12)", "[tail][vertical_tail]") {
  // S_v = 1.61615 m2: b_v = sqrt(1.4 S_v), c_r = 2 S_v / (1.4 b_v), MAC of Eq 12, y_MAC =
  // b_v/3 (1.8/1.4); LE sweep tan = tan 25 + (2/1.4)(0.6/1.4) by hand.
  const double area = 1.61615;
  const auto g = vertical_tail_geometry(area, kShape, kFuselageEnd, ArmChord::mac);
  const double span = std::sqrt(1.4 * area);
  const double root = 2.0 * area / (1.4 * span);
  CHECK(g.span_m == Approx(span).epsilon(1e-14));
  CHECK(g.root_chord_m == Approx(root).epsilon(1e-14));
  CHECK(g.tip_chord_m == Approx(0.4 * root).epsilon(1e-14));
  CHECK(g.mac_m == Approx(2.0 / 3.0 * root * 1.56 / 1.4).epsilon(1e-14));
  CHECK(g.y_mac_m == Approx(span / 3.0 * 1.8 / 1.4).epsilon(1e-14));
  const double tan_le = std::tan(25.0 * kDeg) + 2.0 / 1.4 * 0.6 / 1.4;
  CHECK(std::tan(g.sweep_leading_edge_rad) == Approx(tan_le).epsilon(1e-13));
  CHECK(std::tan(g.sweep_half_chord_rad) ==
        Approx(std::tan(25.0 * kDeg) + 0.5 * 2.0 / 1.4 * 0.6 / 1.4).epsilon(1e-13));
  CHECK(g.x_lemac_m == Approx(g.y_mac_m * tan_le).epsilon(1e-13));
  // Eq 14 with erratum 11: x of the aerodynamic centre from the nose.
  CHECK(g.x_ac_m == Approx(kFuselageLength_m - root + g.x_lemac_m + 0.25 * g.mac_m).epsilon(1e-14));
  const auto mean = vertical_tail_geometry(area, kShape, kFuselageEnd, ArmChord::mean_chord);
  CHECK(mean.x_ac_m - g.x_ac_m == Approx(0.25 * (0.7 * root - g.mac_m)).epsilon(1e-10));
}

TEST_CASE("Eq 10 tail lift slope and the C_n_beta parts", "[tail][vertical_tail]") {
  // Reference section 4 items 4 and 7: 1.86590 /rad with 2 pi, eta 0.95, cruise Mach 0.21458.
  const double slope =
      vertical_tail_lift_slope_per_rad(kShape, 2.0 * std::numbers::pi, kCruiseMach, 0.95);
  CHECK(slope == Approx(1.86590).epsilon(1e-5));  // printed to 6 digits
  // Erratum 2: nu = pi w^2 l / 24, C_n_beta,fus = -0.02252 (reference section 3).
  const double nu = fuselage_effective_volume_m3(kFuselageLength_m, 1.38);
  CHECK(nu == Approx(std::numbers::pi * 1.38 * 1.38 * kFuselageLength_m / 24.0).epsilon(1e-15));
  CHECK(fuselage_yaw_stiffness_per_rad(nu, kReference) == Approx(-0.02252).epsilon(2e-4));
  // Eq 17 by hand: CL^2 / (4 pi AR) S_w b_w / (S b) with AR = b^2/S = 6.8 and S_w/S = 1/2.
  const double ar = kWingSpan_m * kWingSpan_m / kWingArea_m2;
  CHECK(
      wing_yaw_stiffness_per_rad(kCruiseLiftCoefficient, kWingArea_m2, kWingSpan_m, kReference) ==
      Approx(kCruiseLiftCoefficient * kCruiseLiftCoefficient / (4.0 * std::numbers::pi * ar) * 0.5)
          .epsilon(1e-14));
  // Eq 21 inverts Eq 20.
  const double per_volume = tail_yaw_stiffness_per_volume(slope, {0.0, 1.0}, kReference);
  const double volume = stability_tail_volume_m3(0.0571, -0.01, per_volume);
  CHECK(-0.01 + per_volume * volume == Approx(0.0571).epsilon(1e-14));
  CHECK(tail_yaw_stiffness_per_volume(slope, {0.2, 0.9}, kReference) ==
        Approx(per_volume * 0.8 * 0.81).epsilon(1e-14));
}

TEST_CASE("Eq 22-24 and 28: engine-out yaw moment and control volume", "[tail][vertical_tail]") {
  const std::vector<double> y = {4.1046485, 2.7987885, 1.4929285};
  const double engine = engine_out_yaw_moment_n_m(y, 153.634, 2.0);
  CHECK(engine == Approx(2.0 * 153.634 * (4.1046485 + 2.7987885 + 1.4929285)).epsilon(1e-14));
  CHECK(asymmetric_yaw_moment_n_m(engine, 0.25) == Approx(1.25 * engine).epsilon(1e-15));
  const RudderDesign rudder{
      .span_ratio = 0.8, .chord_ratio = 0.24, .max_deflection_rad = 25.0 * kDeg};
  CHECK(rudder_yaw_moment_per_volume(1000.0, 1.8, 0.45, rudder) ==
        Approx(1000.0 * 1.8 * 0.45 * 0.8 * 25.0 * kDeg).epsilon(1e-14));
  CHECK(rudder_control_derivative_per_rad(1.8, 6.0, 0.45, 0.8, kReference) ==
        Approx(-1.8 * 6.0 / (2.0 * kWingArea_m2 * kWingSpan_m) * 0.45 * 0.8).epsilon(1e-14));
  CHECK(class_one_area_m2(0.04, kReference, 4.0) ==
        Approx(0.04 * 2.0 * kWingArea_m2 * kWingSpan_m / 4.0).epsilon(1e-15));
}

TEST_CASE("The arm solved with the sized tail is a fixed point of Eq 14 and 21",
          "[tail][vertical_tail]") {
  const TailPlacement placement{
      .shape = kShape, .root = kFuselageEnd, .x_cg_m = kTable5XCg_m, .arm_chord = ArmChord::mac};
  const double required = 6.8;
  const SizedTail sized = area_with_own_arm(required, placement);
  REQUIRE(sized.meets);
  const double arm =
      vertical_tail_geometry(sized.area_m2, kShape, kFuselageEnd, ArmChord::mac).x_ac_m -
      kTable5XCg_m;
  CHECK(sized.arm_m == arm);
  CHECK(sized.volume_m3 == sized.area_m2 * arm);
  CHECK(sized.volume_m3 >= required);  // exactly, not within rounding
  // The smallest such area: one double less misses the requirement.
  const double smaller = std::nextafter(sized.area_m2, 0.0);
  const double smaller_arm =
      vertical_tail_geometry(smaller, kShape, kFuselageEnd, ArmChord::mac).x_ac_m - kTable5XCg_m;
  CHECK(smaller * smaller_arm < required);
  // No tail needed.
  CHECK(area_with_own_arm(-1.0, placement).area_m2 == 0.0);
  CHECK(area_at_fixed_arm(-1.0, 4.0).area_m2 == 0.0);
  const SizedTail fixed = area_at_fixed_arm(required, 4.19);
  CHECK(fixed.volume_m3 >= required);
  CHECK(fixed.area_m2 == Approx(required / 4.19).epsilon(1e-15));
}

TEST_CASE("A requirement beyond the largest tail at the fuselage end", "[tail][vertical_tail]") {
  // With x_cg 1 m ahead of the fuselage end the tail volume peaks at a finite area.
  const TailPlacement placement{.shape = kShape,
                                .root = kFuselageEnd,
                                .x_cg_m = kFuselageLength_m - 1.0,
                                .arm_chord = ArmChord::mac};
  const SizedTail largest = area_with_own_arm(100.0, placement);
  CHECK_FALSE(largest.meets);
  CHECK(largest.volume_m3 < 100.0);
  for (const double factor : {0.9, 1.1}) {
    const double area = factor * largest.area_m2;
    const double arm =
        vertical_tail_geometry(area, kShape, kFuselageEnd, ArmChord::mac).x_ac_m - placement.x_cg_m;
    CHECK(area * arm < largest.volume_m3);  // it is the peak
  }
}

TEST_CASE("Wigeon tail, printed equations with the arm solved (reference section 4 item 7)",
          "[tail][vertical_tail][wigeon]") {
  const Evaluated e = evaluate(example());
  // Published to 6 significant digits: relative 1e-5 covers the rounding.
  CHECK(e["tail.stability_area_m2"] == Approx(1.59046).epsilon(1e-5));
  CHECK(e["tail.control_area_m2"] == Approx(1.61615).epsilon(1e-5));
  CHECK(e["tail.vertical_area_m2"] == e["tail.control_area_m2"]);
  CHECK(e["tail.sizing_requirement"] == 1.0);
  CHECK(e["tail.span_m"] == Approx(1.50420).epsilon(1e-5));
  CHECK(e["tail.root_chord_m"] == Approx(1.53490).epsilon(1e-5));
  CHECK(e["tail.tip_chord_m"] == Approx(0.61396).epsilon(1e-5));
  CHECK(e["tail.lift_slope_per_rad"] == Approx(1.86590).epsilon(1e-5));
  CHECK(e["tail.rudder_effectiveness"] == Approx(0.45674).epsilon(0.0).margin(5e-6));
  CHECK(e["tail.cn_beta_fuselage_per_rad"] == Approx(-0.02252).epsilon(2e-4));
  // Paper Fig 9 (3 digits): every variant within 0.5 % (reference section 4 item 7).
  CHECK(e["tail.span_m"] == Approx(1.503).epsilon(5e-3));
  CHECK(e["tail.root_chord_m"] == Approx(1.534).epsilon(5e-3));
  CHECK(e["tail.tip_chord_m"] == Approx(0.613).epsilon(5e-3));
  // The solved arm is the sized tail's own: x_ac - x_cg.
  CHECK(e["tail.arm_m"] == Approx(e["tail.x_ac_m"] - kTable5XCg_m).epsilon(1e-14));
  // Rudder over the whole span, chord 0.24 of the MAC.
  CHECK(e["tail.rudder_span_m"] == e["tail.span_m"]);
  CHECK(e["tail.rudder_chord_m"] == Approx(0.24 * e["tail.mac_m"]).epsilon(1e-15));
  CHECK(e["tail.z_mac_m"] == Approx(1.705 + e["tail.span_m"] / 3.0 * 1.8 / 1.4).epsilon(1e-14));
  // Roskam's tail law at the design code's 3024.80 kg: reference 5.2 gives 13.97 kg for S_v 1.61397
  // m2, root chord 1.53386 m and the tail's own taper; m ~ S_v^1.249 t_r^-0.747 carries it to
  // this tail (the reference prints 4 digits).
  CHECK(e["tail.mass_kg"] == Approx(13.97 * std::pow(e["tail.vertical_area_m2"] / 1.61397, 1.249) *
                                    std::pow(e["tail.root_chord_m"] / 1.53386, -0.747))
                                 .epsilon(1e-3));
  // Control sizes the tail: the rudder holds N_a exactly, and C_n_beta exceeds its target.
  CHECK(e["tail.oei_yaw_moment_n_m"] == Approx(1.25 * 2.0 * 153.634 * 8.3963655).epsilon(1e-12));
  CHECK(e["tail.rudder_yaw_moment_n_m"] == Approx(e["tail.oei_yaw_moment_n_m"]).epsilon(1e-12));
  CHECK(e["tail.cn_beta_per_rad"] > 0.0571 * 1.01);
  CHECK(e["tail.cn_beta_per_rad"] ==
        Approx(e["tail.cn_beta_wings_per_rad"] + e["tail.cn_beta_fuselage_per_rad"] +
               e["tail.cn_beta_tail_per_rad"])
            .epsilon(1e-13));
  CHECK(e["tail.cn_delta_r_per_rad"] < 0.0);
  for (const auto& c : e.constraints()) {
    INFO(c.name);
    CHECK(c.holds);
  }
}

TEST_CASE("Wigeon tail, class-I arm and the design code's choices (reference section 4 item 7)",
          "[tail][vertical_tail][wigeon]") {
  SECTION("printed equations, class-I arm") {
    const Evaluated e = evaluate(example({{"arm", "class_one"}}));
    CHECK(e["tail.stability_area_m2"] == Approx(1.57572).epsilon(1e-5));
    CHECK(e["tail.control_area_m2"] == Approx(1.59949).epsilon(1e-5));
    CHECK(e["tail.span_m"] == Approx(1.49642).epsilon(1e-5));
    CHECK(e["tail.root_chord_m"] == Approx(1.52696).epsilon(1e-5));
    CHECK(e["tail.tip_chord_m"] == Approx(0.61079).epsilon(1e-5));
    CHECK(e["tail.span_m"] == Approx(1.503).epsilon(5e-3));  // paper Fig 9
    // Eq 11 with x_v = l_fus.
    CHECK(e["tail.class_one_area_m2"] ==
          Approx(0.04 * 2.0 * kWingArea_m2 * kWingSpan_m / (kFuselageLength_m - kTable5XCg_m))
              .epsilon(1e-14));
  }
  SECTION("the 2021 design code: class-I arm, mean chord in Eq 14, the wing's taper in the sweep") {
    const Evaluated e = evaluate(example(
        {{"arm", "class_one"}, {"arm_chord", "mean_chord"}, {"sweep_conversion_taper", 0.45}}));
    CHECK(e["tail.stability_area_m2"] == Approx(1.58998).epsilon(1e-5));
    CHECK(e["tail.control_area_m2"] == Approx(1.61396).epsilon(1e-5));
    CHECK(e["tail.span_m"] == Approx(1.50318).epsilon(1e-5));
    CHECK(e["tail.root_chord_m"] == Approx(1.53385).epsilon(1e-5));
    CHECK(e["tail.tip_chord_m"] == Approx(0.61354).epsilon(1e-5));
    // Reference section 1: l_v = 4.17703 m (x_ac 6.78103 m of the class-I tail) and the MAC height
    // above the CG z_v = h_fus + y_MAC - z_cg = 1.6492 m with z_cg = 0.70 m.
    CHECK(e["tail.arm_m"] == Approx(4.17703).epsilon(1e-5));
    CHECK(kTable5XCg_m + e["tail.arm_m"] == Approx(6.78103).epsilon(1e-6));
    CHECK(e["tail.z_mac_m"] - 0.70 == Approx(1.6492).epsilon(1e-4));
  }
}

TEST_CASE("A larger rudder chord ratio needs less tail (paper Fig 8)", "[tail][vertical_tail]") {
  double previous = INFINITY;
  for (const double ratio : {0.15, 0.2, 0.25, 0.3, 0.35, 0.4}) {
    const double area = evaluate(example({{"rudder_chord_ratio", ratio}}))["tail.control_area_m2"];
    CHECK(area < previous);
    previous = area;
  }
  // A shorter rudder span needs more.
  CHECK(evaluate(example({{"rudder_span_ratio", 0.7}}))["tail.control_area_m2"] >
        evaluate(example())["tail.control_area_m2"]);
}

TEST_CASE("Stability sizes the tail when the engine-out case is mild", "[tail][vertical_tail]") {
  const Evaluated e = evaluate(example({{"failed_engine_thrust_n", 100.0}}));
  CHECK(e["tail.sizing_requirement"] == 0.0);
  CHECK(e["tail.vertical_area_m2"] == e["tail.stability_area_m2"]);
  CHECK(e["tail.stability_area_m2"] == Approx(1.59046).epsilon(1e-5));
  CHECK(e["tail.cn_beta_per_rad"] >= 0.0571);  // exactly at the target, not a rounding below
  CHECK(e["tail.cn_beta_per_rad"] == Approx(0.0571).epsilon(1e-13));
  CHECK(e["tail.rudder_yaw_moment_n_m"] > e["tail.oei_yaw_moment_n_m"]);
  for (const auto& c : e.constraints()) CHECK(c.holds);
}

TEST_CASE("An unreachable C_n_beta target is a violated constraint", "[tail][vertical_tail]") {
  // A CG 2.5 m ahead of the fuselage end: no tail at the fuselage end reaches C_n_beta = 0.3; the
  // largest one is reported, with the requirement as a violated constraint.
  const Evaluated e =
      evaluate(example({{"cn_beta_target_per_rad", 0.3}, {"coupled", {{"cg.x_aft_m", 4.85}}}}));
  CHECK(e["tail.cn_beta_per_rad"] < 0.3);
  CHECK(e["tail.vertical_area_m2"] > 0.0);
  for (const auto& c : e.constraints()) {
    INFO(c.name);
    CHECK(c.holds == (c.name != "tail.cn_beta_target"));
  }
}

TEST_CASE("Bad vertical tail input names the key", "[tail][vertical_tail][input]") {
  using Catch::Contains;
  CHECK_THAT(input_error_path(example({{"rudder_chord_ratio", 1.2}})),
             Contains("/rudder_chord_ratio") && Contains("(0, 1)"));
  CHECK_THAT(input_error_path(example({{"rudder_span_ratio", 0.0}})),
             Contains("/rudder_span_ratio"));
  CHECK_THAT(input_error_path(example({{"max_rudder_deflection_deg", 95.0}})),
             Contains("/max_rudder_deflection_deg") && Contains("(0, 90)"));
  CHECK_THAT(input_error_path(example({{"coupled", {{"flight.min_control_speed_m_s", -48.0}}}})),
             Contains("/coupled/flight.min_control_speed_m_s") && Contains("(0, inf)"));
  CHECK_THAT(input_error_path(example({{"taper", 1.5}})), Contains("/taper"));
  // Without given arms the engine-out case reads the rotor layout, which an eval does not have.
  CHECK_THAT(input_error_path(example({{"failed_engine_y_m", nullptr}})),
             Contains("hover.rotor_y_m") && Contains("no discipline of the model produces it"));
  CHECK_THAT(input_error_path(example({{"failed_engine_y_m", {1.0, -2.0, 3.0}}})),
             Contains("/failed_engine_y_m/1"));
  CHECK_THAT(input_error_path(example({{"arm", "iterated"}})),
             Contains("/arm") && Contains("class_one"));
  CHECK_THAT(input_error_path(example({{"coupled", {{"flight.mach", nullptr}}}})),
             Contains("/coupled/flight.mach"));
}

TEST_CASE("Eq 23 on a rotor layout: every starboard rotor out", "[tail][vertical_tail]") {
  // Hand check: rotors at y = -4, -1, 0, 1, 2.5, 4 m: the starboard arms add to 7.5 m.
  const std::vector<double> y_m = {-4.0, -1.0, 0.0, 1.0, 2.5, 4.0};
  CHECK(one_side_out_yaw_moment_n_m(y_m, 150.0) == Approx(150.0 * 7.5).epsilon(1e-15));
  // The Wigeon layout (|y| = 1.0, 2.55, 4.1 m on both wings) at 153.634 N per engine.
  const std::vector<double> wigeon = {-4.1, -2.55, -1.0, 1.0, 2.55, 4.1,
                                      -4.1, -2.55, -1.0, 1.0, 2.55, 4.1};
  CHECK(one_side_out_yaw_moment_n_m(wigeon, 153.634) ==
        Approx(engine_out_yaw_moment_n_m(std::vector<double>{1.0, 2.55, 4.1}, 153.634, 2.0))
            .epsilon(1e-15));
}

TEST_CASE("A config that restates the rotor arms beside the layout is refused",
          "[tail][vertical_tail]") {
  // In a full model the layout of hover_controllability owns the arms: a failed_engine_y_m key
  // next to it is refused, naming the owner.
  const auto refused =
      testing::run_tandem("converge " + testing::write_temp([] {
                            auto config = tandem::testing::wigeon::config();
                            config["vertical_tail"]["failed_engine_y_m"] = {4.1, 2.55, 1.0};
                            return config.dump();
                          }()));
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err + refused.out, Catch::Contains("/vertical_tail/failed_engine_y_m") &&
                                            Catch::Contains("hover.rotor_y_m") &&
                                            Catch::Contains("hover_controllability"));
}

TEST_CASE("An aft CG behind the fuselage end cannot be evaluated", "[tail][vertical_tail]") {
  CHECK_THROWS_AS(evaluate(example({{"coupled", {{"cg.x_aft_m", 7.5}}}})), AnalysisError);
}

TEST_CASE("tandem eval vertical_tail", "[tail][vertical_tail][cli]") {
  const auto ok = testing::run_tandem("eval vertical_tail " + kEvalPath);
  CHECK(ok.exit_code == 0);
  CHECK_THAT(ok.out, Catch::Contains("tail.vertical_area_m2"));
  CHECK_THAT(ok.out, Catch::Contains("tail.oei_yaw_trim"));
  const auto bad = testing::run_tandem(
      "eval vertical_tail " + testing::write_temp(example({{"rudder_chord_ratio", 1.5}}).dump()));
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err + bad.out, Catch::Contains("rudder_chord_ratio"));
}
