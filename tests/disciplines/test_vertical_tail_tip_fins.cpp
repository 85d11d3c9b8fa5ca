// A pair of canted tip fins on the rear wing, without a rudder (issue 16; the Vahana's winglets):
// the rear wing's tip, the fins' geometry from a root leading edge, the cos^2(cant) side-force
// slope, the sizing of both fins to the C_n_beta target (Eq 17-21) and the refusals. Our extension
// of paper III.C.1, docs/equations.md ("tip fins").
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "disciplines/tail/components.hpp"
#include "disciplines/tail/vertical_tail.hpp"
#include "tests/support/discipline_eval.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::tail;
using tandem::testing::Evaluated;
using tandem::testing::wigeon::eval_example;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A rectangular, unswept rear wing of 9.910671 m2 and 8.209297 m span (the Wigeon's, reference
// section 1) with its aerodynamic centre at x = 6 m, its root at z = 1 m and 0.05 rad of dihedral.
constexpr double kRearArea_m2 = 9.910671;
constexpr double kRearSpan_m = 8.209297;
constexpr double kRearXAc_m = 6.0;
constexpr double kRearZ_m = 1.0;
constexpr double kRearDihedral_rad = 0.05;
constexpr double kAftCg_m = 2.604;

// The Wigeon eval section turned into two tip fins canted `cant_deg`, with no rudder: the
// engine-out keys and the fuselage height go, the rear wing's planform comes in.
nlohmann::json tip_fins(double cant_deg) {
  nlohmann::json changes = {{"arrangement", "tip_fins"},
                            {"rudder", false},
                            {"cant_deg", cant_deg},
                            {"fuselage_height_m", nullptr},
                            {"coupled",
                             {{"wing.rear_x_ac_m", kRearXAc_m},
                              {"wing.rear_aspect_ratio", kRearSpan_m * kRearSpan_m / kRearArea_m2},
                              {"wing.rear_taper", 1.0},
                              {"wing.rear_sweep_quarter_chord_deg", 0.0},
                              {"wing.rear_z_m", kRearZ_m},
                              {"wing.rear_dihedral_rad", kRearDihedral_rad},
                              {"flight.density_kg_m3", nullptr},
                              {"flight.min_control_speed_m_s", nullptr}}}};
  for (const char* key :
       {"rudder_span_ratio", "rudder_chord_ratio", "max_rudder_deflection_deg", "failed_engine_y_m",
        "failed_engine_thrust_n", "failed_engine_wings", "engine_drag_moment_factor"}) {
    changes[key] = nullptr;
  }
  return eval_example("vertical_tail", changes);
}

Evaluated evaluate(const nlohmann::json& section) {
  return testing::evaluate(vertical_tail_discipline(), section);
}

std::string input_error(const nlohmann::json& section) {
  return testing::input_error(vertical_tail_discipline(), section);
}

}  // namespace

TEST_CASE("The side-force slope of a canted fin falls with cos^2 of the cant", "[tail][tip_fins]") {
  CHECK(canted_side_force_slope_per_rad(2.0, 0.0) == 2.0);  // the paper's fin, exactly
  CHECK(canted_side_force_slope_per_rad(2.0, 60.0 * kDeg) == Approx(0.5).epsilon(1e-15));
  CHECK(canted_side_force_slope_per_rad(2.0, 30.0 * kDeg) == Approx(1.5).epsilon(1e-15));
}

TEST_CASE("The tip of a swept, tapered wing, where a tip fin stands", "[tail][tip_fins]") {
  // By hand: S = 10 m2, A = 8, taper 0.5, 10 deg quarter-chord sweep: b = sqrt(80) = 8.94427 m,
  // c_r = 2 S / (b 1.5) = 1.49071 m, c_t = 0.745356 m, y_MAC = b/6 (1 + 1)/1.5 = 1.98762 m.
  // x_LE,tip = x_ac + (b/2 - y_MAC) tan 10 deg - c_t/4 = 5 + 2.48452 x 0.176327 - 0.186339
  // = 5.25175 m; z_tip = 1.2 + b/2 tan 0.1 = 1.2 + 0.448705 = 1.64870 m.
  const aero::Planform wing = aero::trapezoidal_planform(10.0, 8.0, 0.5, 10.0 * kDeg);
  const WingTip tip = wing_tip(wing, 5.0, 1.2, 0.1);
  CHECK(tip.y_m == Approx(4.47214).epsilon(1e-5));  // six printed digits
  CHECK(tip.leading_edge_x_m == Approx(5.25175).epsilon(1e-5));
  CHECK(tip.z_m == Approx(1.64870).epsilon(1e-5));
}

TEST_CASE("A fin rooted at its leading edge: Eq 12-16 from there, and its volume grows with area",
          "[tail][tip_fins]") {
  const VerticalTailShape shape{.aspect_ratio = 1.4,
                                .taper = 0.4,
                                .sweep_trailing_edge_rad = 25.0 * kDeg,
                                .sweep_conversion_taper = 0.4};
  const FinRoot root{.edge = RootEdge::leading, .x_m = 5.0};
  const VerticalTailGeometry g = vertical_tail_geometry(0.8, shape, root, ArmChord::mac);
  CHECK(g.x_ac_m == Approx(5.0 + g.x_lemac_m + 0.25 * g.mac_m).epsilon(1e-15));
  // The same fin with its trailing edge where this one's is: the same aerodynamic centre.
  const VerticalTailGeometry same = vertical_tail_geometry(
      0.8, shape, {.edge = RootEdge::trailing, .x_m = 5.0 + g.root_chord_m}, ArmChord::mac);
  CHECK(same.x_ac_m == Approx(g.x_ac_m).epsilon(1e-15));
  // Behind the leading edge the aerodynamic centre moves aft as the fin grows, so any volume is
  // met: no largest tail, as at the fuselage end.
  const TailPlacement placement{
      .shape = shape, .root = root, .x_cg_m = 2.5, .arm_chord = ArmChord::mac};
  const SizedTail sized = area_with_own_arm(40.0, placement);
  CHECK(sized.meets);
  CHECK(sized.volume_m3 >= 40.0);
  CHECK(sized.volume_m3 == Approx(40.0).epsilon(1e-12));
  CHECK(sized.arm_m > 2.5);
}

TEST_CASE("Two tip fins sized to the C_n_beta target, canted 30 deg, without a rudder",
          "[tail][tip_fins]") {
  const Evaluated e = evaluate(tip_fins(30.0));
  // cos^2 30 deg = 3/4 of the fin's lift slope is side force.
  CHECK(e["tail.side_force_slope_per_rad"] ==
        Approx(0.75 * e["tail.lift_slope_per_rad"]).epsilon(1e-15));
  CHECK(e["tail.fin_cant_rad"] == Approx(30.0 * kDeg).epsilon(1e-15));
  // Sized exactly to the target (Eq 21), with both fins: C_n_beta,v = a cos^2 S_v l_v / (S b).
  CHECK(e["tail.cn_beta_per_rad"] == Approx(0.0571).epsilon(1e-13));
  const double s_b = 2.0 * kRearArea_m2 * kRearSpan_m;  // S b of the eval's equal wings
  CHECK(e["tail.cn_beta_tail_per_rad"] == Approx(e["tail.side_force_slope_per_rad"] *
                                                 e["tail.vertical_area_m2"] * e["tail.arm_m"] / s_b)
                                              .epsilon(1e-13));
  // Each fin is half of S_v, its root leading edge at the tip's: x = 6 - c/4, c = S / b.
  const double tip_leading_edge_m = kRearXAc_m - 0.25 * kRearArea_m2 / kRearSpan_m;
  const VerticalTailShape shape{.aspect_ratio = 1.4,
                                .taper = 0.4,
                                .sweep_trailing_edge_rad = 25.0 * kDeg,
                                .sweep_conversion_taper = 0.4};
  const VerticalTailGeometry fin =
      vertical_tail_geometry(e["tail.vertical_area_m2"] / 2.0, shape,
                             {.edge = RootEdge::leading, .x_m = tip_leading_edge_m}, ArmChord::mac);
  CHECK(e["tail.span_m"] == Approx(fin.span_m).epsilon(1e-14));
  CHECK(e["tail.x_ac_m"] == Approx(fin.x_ac_m).epsilon(1e-14));
  CHECK(e["tail.arm_m"] == Approx(fin.x_ac_m - kAftCg_m).epsilon(1e-14));
  // Height: the tip's rise b/2 tan(dihedral), then y_MAC = b_v/3 (1 + 2 l)/(1 + l) along the fin.
  CHECK(e["tail.z_mac_m"] == Approx(kRearZ_m + kRearSpan_m / 2.0 * std::tan(kRearDihedral_rad) +
                                    fin.span_m / 3.0 * 1.8 / 1.4 * std::cos(30.0 * kDeg))
                                 .epsilon(1e-14));
  CHECK(e["tail.projected_span_m"] == Approx(e["tail.span_m"] * std::cos(30.0 * kDeg)));
  // No rudder: its rows read 0, and the engine-out case is not a constraint.
  CHECK(e["tail.rudder_effectiveness"] == 0.0);
  CHECK(e["tail.rudder_span_ratio"] == 0.0);
  CHECK_FALSE(e.problem.model->find("tail.oei_yaw_moment_n_m"));
  const auto constraints = e.problem.model->evaluate_constraints(e.values);
  REQUIRE(constraints.size() == 1);
  CHECK(constraints[0].name == "tail.cn_beta_target");
  CHECK(constraints[0].holds);
}

TEST_CASE("The cant costs fin volume as 1/cos^2", "[tail][tip_fins]") {
  // The volume the fins must give is (target - wings - fuselage) / (a cos^2 ...): 4/3 of the
  // upright pair's at 30 deg. Each sized volume meets its requirement to the bisection's 1e-12.
  const Evaluated upright = evaluate(tip_fins(0.0));
  const Evaluated canted = evaluate(tip_fins(30.0));
  const auto volume = [](const Evaluated& e) {
    return e["tail.vertical_area_m2"] * e["tail.arm_m"];
  };
  CHECK(volume(canted) == Approx(4.0 / 3.0 * volume(upright)).epsilon(1e-9));
  CHECK(canted["tail.vertical_area_m2"] > upright["tail.vertical_area_m2"]);
}

TEST_CASE("Tip fins: refusals name the key, the value and the range", "[tail][tip_fins][input]") {
  using Catch::Contains;
  nlohmann::json with_rudder = tip_fins(15.0);
  with_rudder["rudder"] = true;
  CHECK(input_error(with_rudder) ==
        "/rudder: a rudder on tip fins is not modelled (Eq 25-28 size the rudder of a centreline "
        "fin); give \"rudder\": false, which leaves the engine-out case (Eq 22-28) unassessed");
  nlohmann::json vertical = tip_fins(90.0);
  CHECK_THAT(input_error(vertical),
             Contains("/cant_deg") && Contains("90") && Contains("deg") && Contains("[0, 90)"));
  nlohmann::json no_cant = tip_fins(15.0);
  no_cant.erase("cant_deg");
  CHECK_THAT(input_error(no_cant), Contains("/cant_deg"));
  nlohmann::json arrangement = tip_fins(15.0);
  arrangement["arrangement"] = "v_tail";
  CHECK_THAT(input_error(arrangement), Contains("/arrangement") && Contains("tip_fins"));
  // A CG behind the rear wing tip's leading edge leaves the fins no arm.
  nlohmann::json behind = tip_fins(15.0);
  behind["coupled"]["cg.x_aft_m"] = 6.5;
  CHECK_THROWS_WITH(evaluate(behind), Contains("behind the rear wing tip's leading edge"));
}
