// Stability and control derivatives of the tandem wing (paper III.D, Table 4, Table 5).
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/problem.hpp"
#include "disciplines/common/derivative_keys.hpp"
#include "disciplines/derivatives/derivatives_component.hpp"
#include "disciplines/derivatives/lateral_criteria.hpp"
#include "disciplines/derivatives/stability_axes.hpp"
#include "disciplines/derivatives/stability_derivatives.hpp"
#include "disciplines/dynamics/modes.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem::derivatives;
using namespace tandem::testing::wigeon;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The Wigeon design point of wigeon.md section 1 with the modelling choices of section 4
// (items 3-10), at x_cg = 2.604 m, z_cg = 0.70 m, W = 2793.79 kg (section 2).
Aircraft wigeon() {
  Wing wing{.area_m2 = kWingArea_m2,
            .span_m = kWingSpan_m,
            .mac_m = kWingMac_m,
            .root_chord_m = kWingRootChord_m,
            .taper = kWingTaper,
            .lift_slope_per_rad = kWingLiftSlope_per_rad,
            .lift_coefficient = kCruiseLiftCoefficient,
            .zero_lift_drag = kWingZeroLiftDrag,
            .oswald = kOswaldFactor,
            .airfoil_lift_slope_per_rad = kAirfoilLiftSlope_per_rad,
            .airfoil_zero_lift_drag = kAirfoilZeroLiftDrag};
  Aircraft a;
  a.front = wing;
  a.front.x_ac_m = kFrontXAc_m;
  a.front.z_m = kFrontZ_m;
  a.front.dihedral_rad = -0.5 * kDeg;
  a.front.wing_fuselage_height_m = kFrontZ_m - kFuselageHeight_m / 2.0;    // item 5
  a.front.roll_damping_span_share = 1.0 - kFuselageWidth_m / kWingSpan_m;  // item 3
  a.rear = wing;
  a.rear.x_ac_m = kRearXAc_m;
  a.rear.z_m = kRearZ_m;
  a.rear.dihedral_rad = -4.0 * kDeg;
  a.rear.wing_fuselage_height_m = kFuselageHeight_m / 2.0;
  a.tail = {.area_m2 = 1.61397,
            .span_m = 1.50318,
            .arm_m = 4.17703,
            .height_m = 1.6492,
            .lift_slope_per_rad = 1.86590,
            .dynamic_pressure_ratio = 0.95,
            .rudder_effectiveness = 0.45674,
            .rudder_span_ratio = 1.0};
  const WingControls controls{.elevon_effectiveness = kElevonEffectiveness,
                              .elevon_span_ratio = kElevonSpanRatio,
                              .aileron_effectiveness = kAileronEffectiveness,
                              .aileron_inner_y_m = kAileronInnerEdgeFraction * kWingSpan_m / 2.0,
                              .aileron_outer_y_m = 0.99 * kWingSpan_m / 2.0};
  a.controls = {controls, controls};
  a.fuselage = {
      .length_m = kFuselageLength_m, .width_m = kFuselageWidth_m, .height_m = kFuselageHeight_m};
  a.state = {.mach = kCruiseMach,
             .drag_coefficient = 0.054582,
             .x_cg_m = kTable5XCg_m,
             .z_cg_m = kZCg_m,
             .downwash_gradient = kDownwashGradient};
  return a;
}

}  // namespace

TEST_CASE("Table 5 symmetric derivatives of the Wigeon", "[derivatives][wigeon]") {
  // Paper Table 5, printed to 4-5 digits; tolerance 2e-3 relative (the inputs of wigeon.md are
  // given to 6-7 digits; x_cg = 2.604 m is rounded to 1 mm, 0.05 % of the 2.1 m arm).
  const auto d = symmetric_derivatives(wigeon());
  CHECK(d.CXu == Approx(-0.16374).epsilon(2e-3));
  CHECK(d.CZu == Approx(-0.024899).epsilon(2e-3));
  CHECK(d.Cmu == Approx(0.0061871).epsilon(2e-3));
  CHECK(d.CXa == Approx(0.2487).epsilon(2e-3));
  CHECK(d.CZa == Approx(-3.6501).epsilon(2e-3));
  CHECK(d.Cma == Approx(-0.1320).epsilon(2e-3));
  CHECK(d.CXadot == 0.0);
  CHECK(d.CZadot == Approx(-3.6320).epsilon(2e-3));
  CHECK(d.Cmadot == Approx(-10.0364).epsilon(2e-3));
  CHECK(d.CXq == 0.0);
  // Erratum 5: Eq 51 gives the printed -2.4294 (the design code used +2.4294).
  CHECK(d.CZq == Approx(-2.4294).epsilon(2e-3));
  CHECK(d.Cmq == Approx(-22.9669).epsilon(2e-3));
  CHECK(d.CXde == 0.0);
  CHECK(d.CZde == Approx(0.0).margin(1e-12));  // equal wings: the elevons' forces cancel
  CHECK(d.Cmde == Approx(-3.8147).epsilon(2e-3));
}

TEST_CASE("Table 5 asymmetric derivatives of the Wigeon", "[derivatives][wigeon]") {
  const auto d = asymmetric_derivatives(wigeon());
  CHECK(d.CYb == Approx(-0.1443).epsilon(2e-3));
  CHECK(d.Clb == Approx(-0.05192).epsilon(2e-3));
  CHECK(d.Cnb == Approx(0.05404).epsilon(2e-3));
  CHECK(d.CYbdot == 0.0);
  CHECK(d.Cnbdot == 0.0);
  CHECK(d.CYp == Approx(-0.02243).epsilon(2e-3));
  CHECK(d.Clp == Approx(-0.7462).epsilon(2e-3));
  CHECK(d.CYr == Approx(0.1469).epsilon(2e-3));
  CHECK(d.Clr == Approx(0.1585).epsilon(2e-3));
  CHECK(d.Cnr == Approx(-0.08167).epsilon(2e-3));
  CHECK(d.CYda == 0.0);
  CHECK(d.Clda == Approx(-0.09817).epsilon(2e-3));
  CHECK(d.Cnda == Approx(0.01013).epsilon(2e-3));
}

TEST_CASE("The four derivatives the design code got wrong: ours against the table",
          "[derivatives][wigeon]") {
  // wigeon.md section 4 items 1-2. Table 5 prints C_Y_dr = 0.8693, C_l_dr = 0.1746,
  // C_n_dr = -0.4423 (S_v/b_v in place of S_v/S, about 13x too large) and C_n_p = -0.02082 (rear
  // wing term dropped). Eq 60 and Table 4 as printed give these (pinned, ours):
  const auto d = asymmetric_derivatives(wigeon());
  CHECK(d.Cnp == Approx(-0.053065).epsilon(1e-3));   // reference: Eq 60 gives -0.0531
  CHECK(d.CYdr == Approx(0.065923).epsilon(1e-3));   // reference: about 0.07
  CHECK(d.Cndr == Approx(-0.033543).epsilon(1e-3));  // reference: about -0.034
  CHECK(d.Cldr == Approx(0.013244).epsilon(1e-3));
  // The table's values follow from our C_Y_dr times S / b_v (the slip), a check that the rest of
  // each formula matches: 0.065923 x 19.82134 / 1.50318 = 0.8693.
  CHECK(d.CYdr * 19.82134 / 1.50318 == Approx(0.8693).epsilon(2e-3));
  CHECK(d.Cndr * 19.82134 / 1.50318 == Approx(-0.4423).epsilon(2e-3));
  CHECK(d.Cldr * 19.82134 / 1.50318 == Approx(0.1746).epsilon(2e-3));
}

TEST_CASE("Dihedral moves C_l_beta as the paper reports", "[derivatives][wigeon]") {
  // wigeon.md section 2: C_l_beta = -0.05192 with dihedrals -0.5 / -4.0 deg, -0.08979 without.
  Aircraft a = wigeon();
  a.front.dihedral_rad = 0.0;
  a.rear.dihedral_rad = 0.0;
  CHECK(asymmetric_derivatives(a).Clb == Approx(-0.08979).epsilon(2e-3));
}

TEST_CASE("Appendix A unit tests: moving the CG", "[derivatives]") {
  // Paper Table 7 directions: moving the CG aft raises C_m_alpha (destabilising), leaves C_X_alpha
  // unchanged, and lowers C_n_beta and the magnitude of C_n_dr (shorter tail arm).
  Aircraft forward = wigeon();
  Aircraft aft = wigeon();
  aft.state.x_cg_m += 0.2;
  aft.tail.arm_m -= 0.2;
  aft.tail.height_m += 0.0;
  const auto sf = symmetric_derivatives(forward);
  const auto sa = symmetric_derivatives(aft);
  CHECK(sa.Cma > sf.Cma);
  CHECK(sa.CXa == Approx(sf.CXa).epsilon(1e-14));
  const auto af = asymmetric_derivatives(forward);
  const auto aa = asymmetric_derivatives(aft);
  CHECK(aa.Cnb < af.Cnb);
  CHECK(std::abs(aa.Cndr) < std::abs(af.Cndr));
  // C_m_q: the sum of the squared arms; with the CG between the wings, moving it towards the
  // middle (aft, here) makes it less negative, towards either wing more negative.
  Aircraft far_aft = wigeon();
  far_aft.state.x_cg_m = 5.0;
  CHECK(symmetric_derivatives(far_aft).Cmq < sa.Cmq);
}

TEST_CASE("Limits: no downwash, no dihedral, no tail", "[derivatives]") {
  Aircraft a = wigeon();
  a.state.downwash_gradient = 0.0;
  const auto s = symmetric_derivatives(a);
  CHECK(s.CZadot == 0.0);
  CHECK(s.Cmadot == 0.0);
  // Without downwash the aircraft lift slope is the area-weighted mean of the wings'.
  CHECK(aircraft_lift_slope_per_rad(a) == Approx(kWingLiftSlope_per_rad));
  a.tail.area_m2 = 0.0;
  const auto l = asymmetric_derivatives(a);
  CHECK(l.CYb == 0.0);
  CHECK(l.CYr == 0.0);
  CHECK(l.Cndr == 0.0);
  // Wings and fuselage alone are directionally unstable (paper III.C: a tandem needs a tail).
  CHECK(l.Cnb < 0.0);
}

namespace {

tandem::Problem derivatives_problem(nlohmann::json input) {
  return tandem::assemble_single(discipline(),
                                 tandem::ConfigDocument::from_json(std::move(input), "test"));
}

nlohmann::json wigeon_eval_input() { return eval_example("stability_derivatives"); }

// The Wigeon's asymmetric derivatives and reference quantities, as the component computes them.
struct LateralCase {
  tandem::dynamics::AsymmetricDerivatives d;
  tandem::dynamics::ReferenceQuantities r;
};
LateralCase wigeon_lateral_case() {
  const auto problem = derivatives_problem(wigeon_eval_input());
  auto values = problem.start;
  problem.model->run(values);
  const auto value = [&](const std::string& name) {
    return values[problem.model->variable(name).start];
  };
  LateralCase c;
  for (const auto& k : tandem::dynamics::kAsymmetricKeys)
    c.d.*k.member = value(std::string("derivatives.") + k.key);
  for (const auto& k : tandem::dynamics::kReferenceKeys)
    c.r.*k.member = value(std::string("dynamics.") + k.key);
  return c;
}

}  // namespace

TEST_CASE("The stability_derivatives component reproduces Table 5 from coupled inputs",
          "[derivatives][wigeon]") {
  const auto problem = derivatives_problem(wigeon_eval_input());
  auto values = problem.start;
  problem.model->run(values);
  const auto value = [&](const char* name) { return values[problem.model->variable(name).start]; };
  // Paper Table 5 (tolerance as above).
  CHECK(value("derivatives.Cma") == Approx(-0.1320).epsilon(2e-3));
  CHECK(value("derivatives.Cmq") == Approx(-22.9669).epsilon(2e-3));
  CHECK(value("derivatives.Clb") == Approx(-0.05192).epsilon(2e-3));
  CHECK(value("derivatives.Cnb") == Approx(0.05404).epsilon(2e-3));
  CHECK(value("derivatives.Clp") == Approx(-0.7462).epsilon(2e-3));
  // Eq 76 at W = 2793.79 kg, q = 2896.3 Pa, S = 19.82134 m2.
  CHECK(value("derivatives.CZ0") == Approx(-0.477243).epsilon(1e-4));
  // Eq 77: mu_c = m / (rho S c).
  CHECK(value("dynamics.muc") ==
        Approx(kTable5Mass_kg / (kCruiseDensity_kg_m3 * kTotalWingArea_m2 * kWingMac_m))
            .epsilon(1e-6));
  // Eq 64: the Wigeon's spiral is unstable (E < 0); Eq 65: its Dutch roll converges (R > 0) with
  // the dihedrals -0.5 / -4 deg (paper III.D.10).
  CHECK(value("derivatives.spiral_criterion") < 0.0);
  CHECK(value("derivatives.routh_discriminant") > 0.0);
}

TEST_CASE("Without the negative dihedral the Dutch roll diverges (paper III.D.10, Fig 15)",
          "[derivatives][wigeon]") {
  auto input = wigeon_eval_input();
  input["coupled"]["wing.front_dihedral_rad"] = 0.0;
  input["coupled"]["wing.rear_dihedral_rad"] = 0.0;
  const auto problem = derivatives_problem(input);
  auto values = problem.start;
  problem.model->run(values);
  CHECK(values[problem.model->variable("derivatives.routh_discriminant").start] < 0.0);
}

TEST_CASE("Bad stability_derivatives input names the key", "[derivatives][bad_input]") {
  auto input = wigeon_eval_input();
  input.erase("x_cg_m");
  CHECK_THROWS_WITH(derivatives_problem(input), Catch::Contains("/x_cg_m: missing required key"));
  input = wigeon_eval_input();
  input["cg"] = "middle";
  CHECK_THROWS_WITH(derivatives_problem(input), Catch::Contains("/cg") && Catch::Contains("mtom"));
  input = wigeon_eval_input();
  input["tail_dynamic_pressure_ratio"] = 0.0;
  CHECK_THROWS_WITH(derivatives_problem(input),
                    Catch::Contains("/tail_dynamic_pressure_ratio") && Catch::Contains("(0, 1.5]"));
}

TEST_CASE("The dihedral search finds the pair that makes the Dutch roll converge",
          "[derivatives][wigeon]") {
  // Paper III.D.10 chose the limits -0.5 / -4 deg by hand for a convergent Dutch roll "with a
  // sufficient margin". With the printed Eq 60 (C_n_p with both wings) the Dutch roll just
  // converges at 90 % of those limits (pinned, ours).
  const auto problem = derivatives_problem(wigeon_eval_input());
  auto values = problem.start;
  problem.model->run(values);
  const auto value = [&](const char* name) { return values[problem.model->variable(name).start]; };
  CHECK(value("derivatives.dihedral_feasible") == 1.0);
  CHECK(value("derivatives.dihedral_front_deg") == Approx(-0.4516214).epsilon(1e-5));
  CHECK(value("derivatives.dihedral_rear_deg") == Approx(-3.6129710).epsilon(1e-5));
  // The pair lies on the line to the limits, where the damping crosses the required 0.
  CHECK(value("derivatives.dihedral_rear_deg") / value("derivatives.dihedral_front_deg") ==
        Approx(8.0));
  CHECK(value("derivatives.dihedral_dutch_roll_damping") == Approx(0.0).margin(1e-9));
  // Asking for more damping than the limits give is a violated constraint, not an error.
  auto demanding = wigeon_eval_input();
  demanding["dihedral_min_dutch_roll_damping"] = 0.05;
  const auto strict = derivatives_problem(demanding);
  auto strict_values = strict.start;
  strict.model->run(strict_values);
  CHECK(strict_values[strict.model->variable("derivatives.dihedral_feasible").start] == 0.0);
  const auto constraints = strict.model->evaluate_constraints(strict_values);
  REQUIRE(constraints.size() == 1);
  CHECK_FALSE(constraints[0].holds);
}

TEST_CASE("Table 7 directions: the CG shifted by a factor of 2 and of 0.5", "[derivatives]") {
  // Paper Table 7 (Appendix A.1): x_cg doubled destabilises (C_m_alpha up), makes C_m_q more
  // negative, leaves C_X_alpha alone and lowers C_n_beta and |C_n_dr|; x_cg halved does the
  // opposite for C_m_alpha, C_n_beta and |C_n_dr| and also makes C_m_q more negative (the CG moves
  // away from the middle between the wings). The published deltas came from an earlier design
  // (wigeon.md section 2): only their directions are checked.
  const Aircraft base = wigeon();
  const auto shifted = [&](double factor) {
    Aircraft a = base;
    a.state.x_cg_m = factor * base.state.x_cg_m;
    a.tail.arm_m = base.tail.arm_m + base.state.x_cg_m - a.state.x_cg_m;
    return a;
  };
  const auto s0 = symmetric_derivatives(base);
  const auto l0 = asymmetric_derivatives(base);
  for (const double factor : {2.0, 0.5}) {
    INFO("factor " << factor);
    const auto s = symmetric_derivatives(shifted(factor));
    const auto l = asymmetric_derivatives(shifted(factor));
    CHECK(s.CXa == Approx(s0.CXa).epsilon(1e-14));
    CHECK(s.Cmq < s0.Cmq);
    if (factor > 1.0) {
      CHECK(s.Cma > s0.Cma);
      CHECK(l.Cnb < l0.Cnb);
      CHECK(std::abs(l.Cndr) < std::abs(l0.Cndr));
    } else {
      CHECK(s.Cma < s0.Cma);
      CHECK(l.Cnb > l0.Cnb);
      CHECK(std::abs(l.Cndr) > std::abs(l0.Cndr));
    }
  }
}

TEST_CASE("Fig 15 boundaries: the Wigeon lies between the spiral and Dutch-roll lines",
          "[derivatives][wigeon]") {
  // Paper Fig 15: with its dihedrals the Wigeon has a convergent Dutch roll and an unstable
  // spiral, so in the (-C_l_beta, C_n_beta) plane it sits above the spiral line E = 0 and on the
  // stable side of the Dutch-roll boundary R = 0.
  auto input = wigeon_eval_input();
  input["fig15"] = {{"points", 11}, {"max_minus_clb", 0.2}, {"max_cnb", 0.2}};
  const auto problem = derivatives_problem(input);
  auto values = problem.start;
  problem.model->run(values);
  const auto at = [&](const char* name, std::size_t i) {
    return values[problem.model->variable(name).start + i];
  };
  const double clb = at("derivatives.Clb", 0), cnb = at("derivatives.Cnb", 0);
  const double cnr = at("derivatives.Cnr", 0), clr = at("derivatives.Clr", 0);
  // The spiral line is straight: C_n_beta = C_l_beta C_n_r / C_l_r (Eq 64 = 0).
  CHECK(at("derivatives.fig15.spiral_cnb", 5) ==
        Approx(-at("derivatives.fig15.minus_clb", 5) * cnr / clr).epsilon(1e-12));
  CHECK(cnb > clb * cnr / clr);
  // The Dutch-roll boundary is found on both sides of the Wigeon's -C_l_beta = 0.0519 (points 2
  // and 3: 0.04 and 0.06), and the Wigeon lies above the line between them.
  REQUIRE(at("derivatives.fig15.dutch_roll_found", 2) == 1.0);
  REQUIRE(at("derivatives.fig15.dutch_roll_found", 3) == 1.0);
  const double t = (-clb - 0.04) / 0.02;
  const double boundary = (1 - t) * at("derivatives.fig15.dutch_roll_cnb", 2) +
                          t * at("derivatives.fig15.dutch_roll_cnb", 3);
  CHECK(cnb > boundary);
}

TEST_CASE("Fig 15 Dutch-roll boundary: Eq 65 on the full matrices changes sign there",
          "[derivatives]") {
  // stability_boundary evaluates Eq 65 from two characteristic polynomials (its coefficients are
  // affine in C_n_beta); lateral_criteria builds A afresh at each C_n_beta. They must agree.
  LateralCase wigeon = wigeon_lateral_case();
  auto& d = wigeon.d;
  const auto& r = wigeon.r;
  const StabilityBoundary b = stability_boundary(d, r, 0.05, 0.2);
  REQUIRE(b.dutch_roll_found);
  d.Clb = -0.05;
  const auto routh = [&](double cnb) {
    d.Cnb = cnb;
    return lateral_criteria(d, r).routh_discriminant;
  };
  const double step = 1e-9;
  CHECK((routh(b.dutch_roll_cnb - step) > 0.0) != (routh(b.dutch_roll_cnb + step) > 0.0));
}

namespace {

// The Fig 15 Dutch-roll boundary as stability_boundary computed it before it skipped the grid
// points whose sign the cubic proves (issue 19): every one of the 200 grid points evaluated.
StabilityBoundary full_scan_boundary(tandem::dynamics::AsymmetricDerivatives d,
                                     const tandem::dynamics::ReferenceQuantities& r,
                                     double minus_clb, double max_cnb) {
  using tandem::dynamics::asymmetric_system_matrix;
  using tandem::dynamics::characteristic_polynomial;
  StabilityBoundary boundary;
  d.Clb = -minus_clb;
  boundary.spiral_cnb = d.Clb * d.Cnr / d.Clr;
  d.Cnb = 0.0;
  const auto at_zero = characteristic_polynomial(asymmetric_system_matrix(d, r));
  d.Cnb = 1.0;
  const auto at_one = characteristic_polynomial(asymmetric_system_matrix(d, r));
  const auto routh_at = [&](double cnb) {
    std::array<double, 5> p;
    for (std::size_t k = 0; k < p.size(); ++k) p[k] = at_zero[k] + cnb * (at_one[k] - at_zero[k]);
    return p[1] * p[2] * p[3] - p[0] * p[3] * p[3] - p[1] * p[1] * p[4];  // Eq 65
  };
  constexpr int kScan = 200;
  double low = max_cnb / kScan, r_low = routh_at(low);
  boundary.dutch_roll_cnb = max_cnb;
  for (int i = 2; i <= kScan; ++i) {
    const double high = max_cnb * i / kScan;
    const double r_high = routh_at(high);
    if ((r_low > 0.0) != (r_high > 0.0)) {
      double a = low, b = high;
      for (int k = 0; k < 60 && b - a > 1e-14; ++k) {
        const double mid = 0.5 * (a + b);
        ((routh_at(mid) > 0.0) == (r_low > 0.0) ? a : b) = mid;
      }
      boundary.dutch_roll_cnb = 0.5 * (a + b);
      boundary.dutch_roll_found = true;
      return boundary;
    }
    low = high;
    r_low = r_high;
  }
  return boundary;
}

}  // namespace

TEST_CASE("Fig 15 Dutch-roll boundary: skipping the grid points the cubic decides changes no bit",
          "[derivatives]") {
  // The Wigeon's derivatives, then 400 random variations of every one of them by up to a factor
  // of 3 either way (sign kept), at -C_l_beta across Fig 15 and three ranges of C_n_beta: found
  // and not found, boundaries at the first and the last grid cells.
  const LateralCase wigeon = wigeon_lateral_case();
  const auto& base = wigeon.d;
  const auto& r = wigeon.r;
  std::uint64_t state = 19;
  const auto uniform = [&] {  // in [0, 1), splitmix64
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  std::size_t found = 0, not_found = 0;
  for (int trial = 0; trial < 400; ++trial) {
    auto d = base;
    if (trial > 0) {
      for (const auto& k : tandem::dynamics::kAsymmetricKeys) {
        d.*k.member *= std::pow(3.0, 2.0 * uniform() - 1.0);
      }
    }
    for (const double max_cnb : {0.02, 0.2, 2.0}) {
      const double minus_clb = 0.2 * uniform();
      const StabilityBoundary fast = stability_boundary(d, r, minus_clb, max_cnb);
      const StabilityBoundary full = full_scan_boundary(d, r, minus_clb, max_cnb);
      INFO("trial " << trial << ", max_cnb " << max_cnb << ", -C_l_beta " << minus_clb);
      REQUIRE(fast.dutch_roll_found == full.dutch_roll_found);
      REQUIRE(fast.dutch_roll_cnb == full.dutch_roll_cnb);  // bit for bit
      REQUIRE(fast.spiral_cnb == full.spiral_cnb);
      (full.dutch_roll_found ? found : not_found) += 1;
    }
  }
  // Both outcomes are exercised.
  CHECK(found > 100);
  CHECK(not_found > 100);
}

namespace {
constexpr double kInertiaDeg = std::numbers::pi / 180.0;
}  // namespace

TEST_CASE("Inertia in stability axes: the rotation by the trim alpha", "[trim][derivatives]") {
  const tandem::derivatives::PlaneInertia body{
      .ixx_kg_m2 = 5000.0, .izz_kg_m2 = 13000.0, .ixz_kg_m2 = 1200.0};
  // A quarter turn swaps the axes and flips the product.
  const auto quarter = tandem::derivatives::stability_axis_inertia(body, std::numbers::pi / 2.0);
  CHECK(quarter.ixx_kg_m2 == Approx(13000.0).epsilon(1e-14));
  CHECK(quarter.izz_kg_m2 == Approx(5000.0).epsilon(1e-14));
  CHECK(quarter.ixz_kg_m2 == Approx(-1200.0).epsilon(1e-12));
  // 3 deg: Ixz_s = (5000 - 13000) sin(6 deg) / 2 + 1200 cos(6 deg) = 775.313 kg m2 (by hand);
  // the trace Ixx + Izz keeps.
  const auto small = tandem::derivatives::stability_axis_inertia(body, 3.0 * kInertiaDeg);
  CHECK(small.ixz_kg_m2 ==
        Approx(-4000.0 * std::sin(6.0 * kInertiaDeg) + 1200.0 * std::cos(6.0 * kInertiaDeg))
            .epsilon(1e-14));
  CHECK(small.ixz_kg_m2 == Approx(775.313).epsilon(1e-6));
  CHECK(small.ixx_kg_m2 + small.izz_kg_m2 == Approx(18000.0).epsilon(1e-15));
}
