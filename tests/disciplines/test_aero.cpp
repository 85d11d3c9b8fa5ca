// Shared aerodynamic relations: ISA, trapezoidal planform, lift slope (Eq 10), downwash (Eq 6-7),
// drag (Eq 8) and the tandem pitching-moment relations (Eq 1-5, 9). Wigeon values from
// shared/reference/wigeon.md section 1 (design code of the 2021 TU Delft exercise).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "disciplines/aero/atmosphere.hpp"
#include "disciplines/aero/downwash.hpp"
#include "disciplines/aero/drag.hpp"
#include "disciplines/aero/lift_slope.hpp"
#include "disciplines/aero/pitching_moment.hpp"
#include "disciplines/aero/planform.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem::aero;
using namespace tandem::testing::wigeon;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

double wigeon_lift_slope() {
  const double half_chord = sweep_at_rad(0.0, 0.25, 0.5, kWingAspectRatio, kWingTaper);
  return lift_slope_per_rad(kAirfoilLiftSlope_per_rad, kWingAspectRatio,
                            prandtl_glauert_beta(kCruiseMach), kLiftSlopeEfficiency, half_chord);
}

TandemGeometry wigeon_geometry() {
  const Planform p = trapezoidal_planform(kWingArea_m2, kWingAspectRatio, kWingTaper, 0.0);
  return {
      .front = {.area_m2 = kWingArea_m2,
                .mac_m = p.mac_m,
                .x_ac_m = kFrontXAc_m,
                .z_ac_m = kFrontZ_m},
      .rear = {.area_m2 = kWingArea_m2, .mac_m = p.mac_m, .x_ac_m = kRearXAc_m, .z_ac_m = kRearZ_m},
      .z_cg_m = kZCg_m,
      .rear_velocity_ratio = 1.0};
}

DownwashGradient wigeon_downwash(double mass_kg) {
  const Planform p = trapezoidal_planform(kWingArea_m2, kWingAspectRatio, kWingTaper, 0.0);
  const TandemSpacing s = tandem_spacing(kFrontXAc_m, kRearXAc_m, kFrontZ_m, kRearZ_m, p.span_m);
  const double wing = wing_downwash_gradient(wigeon_lift_slope(), kWingAspectRatio, s,
                                             downwash_sweep_factor(0.0, s.r), 0.5);
  const double propeller =
      propeller_downwash_gradient({.separation_angle_rad = wing_separation_angle_rad(s),
                                   .density_kg_m3 = kCruiseDensity_kg_m3,
                                   .shaft_power_per_engine_w = kShaftPowerPerEngine_w,
                                   .front_area_m2 = kWingArea_m2,
                                   .front_lift_coefficient = kCruiseLiftCoefficient,
                                   .wing_distance_m = kRearXAc_m - kFrontXAc_m,
                                   .weight_n = mass_kg * kGravity_m_s2});
  return total_downwash_gradient(wing, propeller);
}

}  // namespace

TEST_CASE("ISA troposphere", "[aero][atmosphere]") {
  SECTION("sea level is the ISA definition") {
    const IsaState s = isa(0.0);
    CHECK(s.temperature_k == Approx(288.15).epsilon(1e-12));
    CHECK(s.pressure_pa == Approx(101325.0).epsilon(1e-12));
    CHECK(s.density_kg_m3 == Approx(1.225).epsilon(1e-5));         // ICAO table: 1.2250
    CHECK(s.speed_of_sound_m_s == Approx(340.294).epsilon(1e-5));  // ICAO table: 340.294
  }
  SECTION("1000 m, the Wigeon cruise altitude") {
    const IsaState s = isa(1000.0);
    CHECK(s.temperature_k == Approx(281.65).epsilon(1e-12));  // reference section 1
    // Hand value with R = 287.05287, g0 = 9.80665: p = 101325 (281.65/288.15)^5.25588.
    CHECK(s.pressure_pa == Approx(89874.56).epsilon(1e-7));
    CHECK(s.density_kg_m3 == Approx(1.1116425).epsilon(1e-7));
    // wigeon.md section 1 prints 1.11162 (the design code used R = 287 and rho0 = 1.225): the
    // standard ISA differs by 2e-5, which moves Eq 7 (rho^(1/4)) by 5e-6.
    CHECK(s.density_kg_m3 == Approx(1.11162).epsilon(3e-5));
    CHECK(s.speed_of_sound_m_s == Approx(336.434).epsilon(1e-6));
  }
  SECTION("the tropopause") {
    const IsaState s = isa(11000.0);
    CHECK(s.temperature_k == Approx(216.65).epsilon(1e-12));
    CHECK(s.pressure_pa == Approx(22632.0).epsilon(1e-4));    // ICAO table: 22632
    CHECK(s.density_kg_m3 == Approx(0.36392).epsilon(1e-4));  // ICAO table: 0.36392
  }
  SECTION("density falls with altitude") {
    CHECK(isa(500.0).density_kg_m3 < isa(0.0).density_kg_m3);
    CHECK(isa(2000.0).density_kg_m3 < isa(1000.0).density_kg_m3);
  }
}

TEST_CASE("Trapezoidal planform", "[aero][planform]") {
  SECTION("the Wigeon wing reproduces reference section 1") {
    const Planform p = trapezoidal_planform(kWingArea_m2, kWingAspectRatio, kWingTaper, 0.0);
    // Published to 7 digits: relative 1e-6.
    CHECK(p.span_m == Approx(kWingSpan_m).epsilon(1e-6));
    CHECK(p.root_chord_m == Approx(kWingRootChord_m).epsilon(1e-6));
    CHECK(p.mac_m == Approx(kWingMac_m).epsilon(1e-6));
    CHECK(p.tip_chord_m == Approx(0.45 * kWingRootChord_m).epsilon(1e-6));
    // Hand values: y_MAC = b/6 (1 + 2 l)/(1 + l); tan L_LE = 4/6.8 0.25 0.55/1.45.
    CHECK(p.y_mac_m == Approx(kWingSpan_m / 6.0 * 1.9 / 1.45).epsilon(1e-6));
    CHECK(p.x_lemac_m == Approx(p.y_mac_m * 4.0 / 6.8 * 0.25 * 0.55 / 1.45).epsilon(1e-12));
    CHECK(sweep_at_rad(0.0, 0.25, 0.5, kWingAspectRatio, kWingTaper) / kDeg ==
          Approx(-3.193).epsilon(1e-4));  // reference section 1, printed to 4 digits
  }
  SECTION("the chord at y_MAC is the MAC, and the area closes") {
    const Planform p = trapezoidal_planform(12.0, 5.0, 0.3, 20.0 * kDeg);
    const double chord_at_y_mac =
        p.root_chord_m - (p.root_chord_m - p.tip_chord_m) * p.y_mac_m / (p.span_m / 2.0);
    CHECK(chord_at_y_mac == Approx(p.mac_m).epsilon(1e-12));
    CHECK((p.root_chord_m + p.tip_chord_m) / 2.0 * p.span_m == Approx(12.0).epsilon(1e-12));
    // A swept quarter chord puts the LEMAC behind the root leading edge: tan L_LE from 20 deg.
    const double tan_le = std::tan(20.0 * kDeg) + 4.0 / 5.0 * 0.25 * 0.7 / 1.3;
    CHECK(p.x_lemac_m == Approx(p.y_mac_m * tan_le).epsilon(1e-12));
  }
  SECTION("a rectangular wing: chord = MAC, one sweep for every chord line") {
    const Planform p = trapezoidal_planform(10.0, 10.0, 1.0, 0.0);
    CHECK(p.mac_m == Approx(1.0).epsilon(1e-12));
    CHECK(p.root_chord_m == Approx(1.0).epsilon(1e-12));
    CHECK(p.y_mac_m == Approx(2.5).epsilon(1e-12));
    CHECK(sweep_at_rad(0.3, 0.25, 1.0, 10.0, 1.0) == Approx(0.3).epsilon(1e-12));
  }
  SECTION("sweep conversion round-trips") {
    const double le = sweep_at_rad(0.2, 0.25, 0.0, 4.0, 0.4);
    CHECK(sweep_at_rad(le, 0.0, 0.25, 4.0, 0.4) == Approx(0.2).epsilon(1e-12));
    CHECK(le > 0.2);  // a tapered wing's leading edge is swept more than its quarter chord
  }
}

TEST_CASE("Lift slope, Eq 10 with erratum 1", "[aero][lift_slope]") {
  SECTION("the Wigeon: CL_alpha = 4.416021 /rad per wing (reference section 1)") {
    // The inputs are published to 5-7 digits (Mach 0.21458): relative 2e-6.
    CHECK(wigeon_lift_slope() == Approx(kWingLiftSlope_per_rad).epsilon(2e-6));
  }
  SECTION("Prandtl-Glauert") {
    CHECK(prandtl_glauert_beta(0.0) == 1.0);
    CHECK(prandtl_glauert_beta(0.6) == Approx(0.8).epsilon(1e-12));
  }
  SECTION("hand value: AR 4, Cl_alpha 2 pi, incompressible, eta 1, unswept") {
    // 2 pi 4 / (2 + sqrt(4 + 16)) = 8 pi / (2 + sqrt 20)
    CHECK(lift_slope_per_rad(2.0 * kPi, 4.0, 1.0, 1.0, 0.0) ==
          Approx(8.0 * kPi / (2.0 + std::sqrt(20.0))).epsilon(1e-12));
  }
  SECTION("a large aspect ratio tends to the 2-D slope eta Cl_alpha / beta") {
    CHECK(lift_slope_per_rad(kAirfoilLiftSlope_per_rad, 1e7, 1.0, 1.0, 0.0) ==
          Approx(kAirfoilLiftSlope_per_rad).epsilon(1e-6));
    const double beta = prandtl_glauert_beta(0.5);
    CHECK(lift_slope_per_rad(kAirfoilLiftSlope_per_rad, 1e7, beta, kLiftSlopeEfficiency, 0.0) ==
          Approx(kAirfoilLiftSlope_per_rad * kLiftSlopeEfficiency / beta).epsilon(1e-6));
  }
  SECTION("a small aspect ratio tends to Cl_alpha AR / 4 (slender wing)") {
    CHECK(lift_slope_per_rad(kAirfoilLiftSlope_per_rad, 1e-4, 1.0, 1.0, 0.0) ==
          Approx(kAirfoilLiftSlope_per_rad * 1e-4 / 4.0).epsilon(1e-6));
  }
  SECTION("monotonic: up with AR and Mach, down with sweep") {
    const double beta = prandtl_glauert_beta(kCruiseMach);
    CHECK(lift_slope_per_rad(kAirfoilLiftSlope_per_rad, 8.0, beta, kLiftSlopeEfficiency, 0.0) >
          lift_slope_per_rad(kAirfoilLiftSlope_per_rad, 6.0, beta, kLiftSlopeEfficiency, 0.0));
    CHECK(lift_slope_per_rad(kAirfoilLiftSlope_per_rad, 6.0, prandtl_glauert_beta(0.5),
                             kLiftSlopeEfficiency, 0.0) >
          lift_slope_per_rad(kAirfoilLiftSlope_per_rad, 6.0, beta, kLiftSlopeEfficiency, 0.0));
    CHECK(lift_slope_per_rad(kAirfoilLiftSlope_per_rad, 6.0, beta, kLiftSlopeEfficiency, 0.5) <
          lift_slope_per_rad(kAirfoilLiftSlope_per_rad, 6.0, beta, kLiftSlopeEfficiency, 0.0));
    // The sweep enters as tan^2: forward and aft sweep are alike.
    CHECK(
        lift_slope_per_rad(kAirfoilLiftSlope_per_rad, 6.0, beta, kLiftSlopeEfficiency, -0.3) ==
        Approx(lift_slope_per_rad(kAirfoilLiftSlope_per_rad, 6.0, beta, kLiftSlopeEfficiency, 0.3))
            .epsilon(1e-14));
  }
}

TEST_CASE("Downwash, Eq 6 and Eq 7", "[aero][downwash]") {
  const Planform p = trapezoidal_planform(kWingArea_m2, kWingAspectRatio, kWingTaper, 0.0);
  const TandemSpacing s = tandem_spacing(kFrontXAc_m, kRearXAc_m, kFrontZ_m, kRearZ_m, p.span_m);
  SECTION("the Wigeon spacing (reference section 1)") {
    // Printed to 5 decimals: margin half a unit of the last digit.
    CHECK(s.r == Approx(1.36431).margin(5e-6));
    CHECK(s.m_tv == Approx(0.34229).margin(5e-6));
    CHECK(wing_separation_angle_rad(s) / kDeg == Approx(14.53).epsilon(1e-4));
  }
  SECTION("zero sweep gives the sweep factor 1 (erratum 7); sweep raises it") {
    CHECK(downwash_sweep_factor(0.0, s.r) == 1.0);
    CHECK(downwash_sweep_factor(0.0, 0.3) == 1.0);
    CHECK(downwash_sweep_factor(30.0 * kDeg, s.r) > 1.0);
    // Hand value at r = 1, L = 1 rad: (0.1124 + 0.1265 + 0.1766 + 2.1024) / 2.2148.
    CHECK(downwash_sweep_factor(1.0, 1.0) == Approx(2.5179 / 2.2148).epsilon(1e-12));
  }
  SECTION("the Wigeon at W = 2793.79 kg: 0.15016 + 0.22146 = 0.37162 (reference section 1, 2)") {
    // Table 5 used the design code's MTOM 2793.79 kg, not the paper's 2790.1 kg (section 2).
    const DownwashGradient d = wigeon_downwash(kTable5Mass_kg);
    // Printed to 5 decimals: margin half a unit of the last digit.
    CHECK(d.wing == Approx(0.15016).margin(5e-6));
    CHECK(d.propeller == Approx(0.22146).margin(5e-6));
    CHECK(d.total == Approx(kDownwashGradient).margin(5e-6));
    CHECK(d.total == d.wing + d.propeller);
  }
  SECTION("at the paper's 2790.1 kg the propeller term gives 0.37184 (reference section 2)") {
    CHECK(wigeon_downwash(kMtom_kg).total == Approx(0.37184).margin(5e-6));
  }
  SECTION("the wing term falls with distance and height; scales with eta_eps and CL_alpha") {
    const double base = wing_downwash_gradient(4.4, 6.8, s, 1.0, 0.5);
    CHECK(wing_downwash_gradient(4.4, 6.8, {.r = s.r * 1.5, .m_tv = s.m_tv}, 1.0, 0.5) < base);
    CHECK(wing_downwash_gradient(4.4, 6.8, {.r = s.r, .m_tv = s.m_tv * 1.5}, 1.0, 0.5) < base);
    CHECK(wing_downwash_gradient(4.4, 6.8, s, 1.0, 1.0) == Approx(2.0 * base).epsilon(1e-14));
    CHECK(wing_downwash_gradient(8.8, 6.8, s, 1.0, 0.5) == Approx(2.0 * base).epsilon(1e-14));
  }
  SECTION("hand value of Eq 6 with the rear wing in the front wing's plane (m_tv = 0)") {
    // eta = 1, CL_a / (pi AR) = 1/pi: {0.4876 / (r sqrt(r^2 + 0.6319)) + 1 + (r^2/(r^2 +
    // 0.7915))^0.3113} at r = 2.
    const double braces = 0.4876 / (2.0 * std::sqrt(4.6319)) + 1.0 + std::pow(4.0 / 4.7915, 0.3113);
    CHECK(wing_downwash_gradient(kPi, 1.0, {.r = 2.0, .m_tv = 0.0}, 1.0, 1.0) ==
          Approx(braces).epsilon(1e-12));
  }
  SECTION("the propeller term applies only for 0 < phi < 30 deg") {
    PropellerDownwashInput in{.separation_angle_rad = 15.0 * kDeg,
                              .density_kg_m3 = 1.2,
                              .shaft_power_per_engine_w = 1e4,
                              .front_area_m2 = 10.0,
                              .front_lift_coefficient = 0.5,
                              .wing_distance_m = 5.0,
                              .weight_n = 2e4};
    // sin(90 deg) = 1: 6.5 (1.2 1e8 1e3 0.125 / (625 8e12))^(1/4)
    CHECK(propeller_downwash_gradient(in) ==
          Approx(6.5 * std::pow(1.2e8 * 1e3 * 0.125 / (625.0 * 8e12), 0.25)).epsilon(1e-12));
    in.separation_angle_rad = 0.0;
    CHECK(propeller_downwash_gradient(in) == 0.0);
    in.separation_angle_rad = 30.0 * kDeg;
    CHECK(propeller_downwash_gradient(in) == 0.0);
    in.separation_angle_rad = 45.0 * kDeg;
    CHECK(propeller_downwash_gradient(in) == 0.0);
    in.separation_angle_rad = -5.0 * kDeg;
    CHECK(propeller_downwash_gradient(in) == 0.0);
  }
  SECTION("a vertical separation larger than the horizontal one gives phi = 90 deg") {
    CHECK(wing_separation_angle_rad({.r = 0.5, .m_tv = 0.8}) == Approx(kPi / 2.0).epsilon(1e-14));
  }
  SECTION("a rear wing below the front wing has the same spacing as one above") {
    const TandemSpacing below = tandem_spacing(0.5, 6.1, 1.705, 0.3, p.span_m);
    CHECK(below.m_tv == Approx(s.m_tv).epsilon(1e-14));
  }
}

TEST_CASE("Drag polar and Eq 8", "[aero][drag]") {
  const double e = kOswaldFactor;
  SECTION("hand values") {
    CHECK(induced_drag_coefficient(0.5, 8.0, 0.8) == Approx(0.25 / (kPi * 6.4)).epsilon(1e-14));
    CHECK(wing_drag_coefficient(0.01, 0.5, 8.0, 0.8) ==
          Approx(0.01 + 0.25 / (kPi * 6.4)).epsilon(1e-14));
    CHECK(drag_slope_per_rad(4.0, 0.5, 8.0, 0.8) == Approx(4.0 / (kPi * 6.4)).epsilon(1e-14));
  }
  SECTION("Eq 8 is the derivative of the polar along the lift curve") {
    const double slope = kWingLiftSlope_per_rad, alpha = 0.02, h = 1e-6;
    const auto cd = [&](double a) {
      return wing_drag_coefficient(kWingZeroLiftDrag, 0.3 + slope * a, kWingAspectRatio, e);
    };
    const double numeric = (cd(alpha + h) - cd(alpha - h)) / (2.0 * h);
    CHECK(drag_slope_per_rad(slope, 0.3 + slope * alpha, kWingAspectRatio, e) ==
          Approx(numeric).epsilon(1e-7));  // central difference, error O(h^2)
  }
}

TEST_CASE("Tandem pitching moment, Eq 1, 4, 5, 9", "[aero][pitching_moment]") {
  const TandemGeometry g = wigeon_geometry();
  const double cla = wigeon_lift_slope();
  const double cda =
      drag_slope_per_rad(cla, kCruiseLiftCoefficient, kWingAspectRatio, kOswaldFactor);
  const WingSlopes slopes{.lift_per_rad = cla, .drag_per_rad = cda};
  const double downwash = wigeon_downwash(kTable5Mass_kg).total;

  SECTION("reference area and c-bar, Eq 2-3") {
    const ReferenceGeometry ref = tandem_reference(g.front, g.rear);
    CHECK(ref.area_m2 == Approx(19.82134).epsilon(1e-6));
    CHECK(ref.mac_m == Approx(1.26515).epsilon(1e-5));
    const ReferenceGeometry mixed =
        tandem_reference({.area_m2 = 1.0, .mac_m = 1.0, .x_ac_m = 0.0, .z_ac_m = 0.0},
                         {.area_m2 = 3.0, .mac_m = 2.0, .x_ac_m = 4.0, .z_ac_m = 0.0});
    CHECK(mixed.mac_m == Approx(1.75).epsilon(1e-14));
    CHECK(front_vertical_arm_m(g) == Approx(0.40).epsilon(1e-12));  // reference section 1
    CHECK(rear_vertical_arm_m(g) == Approx(1.005).epsilon(1e-12));
  }
  SECTION("C_m_alpha = -0.1320 at x_cg = 2.604 m (paper Table 5, W = 2793.79 kg)") {
    // Table 5 prints 4 digits: relative 5e-4.
    CHECK(pitching_moment_slope_per_rad(g, kTable5XCg_m, slopes, slopes, downwash) ==
          Approx(-0.1320).epsilon(5e-4));
  }
  SECTION("at the paper's 2790.1 kg C_m_alpha is -0.1307 (reference section 2)") {
    CHECK(pitching_moment_slope_per_rad(g, kTable5XCg_m, slopes, slopes,
                                        wigeon_downwash(kMtom_kg).total) ==
          Approx(-0.1307).epsilon(5e-4));
  }
  SECTION("the neutral point is where C_m_alpha = 0, also with unequal wings") {
    CHECK(pitching_moment_slope_per_rad(g, neutral_point_x_m(g, slopes, slopes, downwash), slopes,
                                        slopes, downwash) == Approx(0.0).margin(1e-14));
    TandemGeometry u = g;
    u.rear.area_m2 = 14.0;
    u.rear.mac_m = 1.6;
    u.rear_velocity_ratio = 0.9;
    const WingSlopes rear{.lift_per_rad = 4.9, .drag_per_rad = 0.12};
    const double x_np = neutral_point_x_m(u, slopes, rear, 0.3);
    CHECK(pitching_moment_slope_per_rad(u, x_np, slopes, rear, 0.3) == Approx(0.0).margin(1e-14));
    // The print of Eq 9 leaves S_rear/S_fwd off the rear drag term (erratum 8); with unequal
    // wings that point is not neutral.
    const double sigma = 14.0 / kWingArea_m2, k = 0.81 * 0.7;
    const double printed =
        (cla * 0.5 + cda * 0.4 + (4.9 * 6.1 * sigma - 0.12 * 1.005) * k) / (cla + 4.9 * sigma * k);
    CHECK(std::abs(printed - x_np) > 1e-3);
  }
  SECTION("Eq 5 is the alpha-derivative of Eq 1 (polar drag, downwash at the rear wing)") {
    TandemGeometry u = g;
    u.rear.area_m2 = 12.0;
    u.rear.mac_m = 1.4;
    u.rear_velocity_ratio = 0.95;
    const double cl0_f = 0.5, cl0_r = 0.45, cla_r = 4.7, ar_r = 8.0, eps = 0.35;
    const auto coefficients = [&](double alpha) {
      const double cl_f = cl0_f + cla * alpha;
      const double cl_r = cl0_r + cla_r * (1.0 - eps) * alpha;
      return std::pair{
          WingCoefficients{
              .lift = cl_f,
              .drag = wing_drag_coefficient(0.008, cl_f, kWingAspectRatio, kOswaldFactor),
              .moment_ac = kWingMomentCoefficientAc,
              .thrust = 0.02},
          WingCoefficients{.lift = cl_r,
                           .drag = wing_drag_coefficient(0.008, cl_r, ar_r, kOswaldFactor),
                           .moment_ac = -0.01,
                           .thrust = 0.03}};
    };
    const double x_cg = 2.7, h = 1e-6;
    const auto [fp, rp] = coefficients(h);
    const auto [fm, rm] = coefficients(-h);
    const double numeric = (pitching_moment_coefficient(u, x_cg, fp, rp) -
                            pitching_moment_coefficient(u, x_cg, fm, rm)) /
                           (2.0 * h);
    const WingSlopes front{
        .lift_per_rad = cla,
        .drag_per_rad = drag_slope_per_rad(cla, cl0_f, kWingAspectRatio, kOswaldFactor)};
    const WingSlopes rear{.lift_per_rad = cla_r,
                          .drag_per_rad = drag_slope_per_rad(cla_r, cl0_r, ar_r, kOswaldFactor)};
    // Central difference of a quadratic in alpha: exact up to rounding.
    CHECK(pitching_moment_slope_per_rad(u, x_cg, front, rear, eps) ==
          Approx(numeric).epsilon(1e-7));
  }
  SECTION("hand value of Eq 1: only the front lift, 1 m ahead of the CG") {
    const TandemGeometry h{.front = {.area_m2 = 2.0, .mac_m = 1.0, .x_ac_m = 1.0, .z_ac_m = 0.0},
                           .rear = {.area_m2 = 2.0, .mac_m = 1.0, .x_ac_m = 5.0, .z_ac_m = 0.0},
                           .z_cg_m = 0.0,
                           .rear_velocity_ratio = 1.0};
    const WingCoefficients none{.lift = 0.0, .drag = 0.0, .moment_ac = 0.0};
    // C_L,f (x_cg - x_f) S_f / (S c) = 1 * 1 * 2 / (4 * 1) = 0.5, nose up.
    CHECK(pitching_moment_coefficient(h, 2.0, {.lift = 1.0, .drag = 0.0, .moment_ac = 0.0}, none) ==
          Approx(0.5).epsilon(1e-14));
    // Rear lift 3 m behind the CG: -1 * 3 * 2 / 4 = -1.5, nose down.
    CHECK(pitching_moment_coefficient(h, 2.0, none, {.lift = 1.0, .drag = 0.0, .moment_ac = 0.0}) ==
          Approx(-1.5).epsilon(1e-14));
    // Drag of a front wing 0.5 m below the CG pitches nose down; of a rear wing above, nose up.
    TandemGeometry z = h;
    z.z_cg_m = 0.5;
    z.rear.z_ac_m = 1.0;
    CHECK(pitching_moment_coefficient(z, 2.0, {.lift = 0.0, .drag = 0.1, .moment_ac = 0.0}, none) ==
          Approx(-0.1 * 0.5 * 2.0 / 4.0).epsilon(1e-14));
    CHECK(pitching_moment_coefficient(z, 2.0, none, {.lift = 0.0, .drag = 0.1, .moment_ac = 0.0}) ==
          Approx(0.1 * 0.5 * 2.0 / 4.0).epsilon(1e-14));
    // Thrust terms have the opposite sign of the drag terms.
    CHECK(pitching_moment_coefficient(z, 2.0,
                                      {.lift = 0.0, .drag = 0.1, .moment_ac = 0.0, .thrust = 0.1},
                                      none) == Approx(0.0).margin(1e-15));
    // The rear wing's moment scales with (V_r/V)^2.
    TandemGeometry slow = h;
    slow.rear_velocity_ratio = 0.5;
    CHECK(pitching_moment_coefficient(slow, 2.0, none,
                                      {.lift = 1.0, .drag = 0.0, .moment_ac = 0.0}) ==
          Approx(-1.5 * 0.25).epsilon(1e-14));
  }
  SECTION("C_m at the Eq 4 limit is 0 (with C_m_ac and thrust on both wings, unequal wings)") {
    TandemGeometry u = g;
    u.rear.area_m2 = 13.0;
    u.rear.mac_m = 1.5;
    u.rear_velocity_ratio = 0.9;
    const WingCoefficients front{.lift = 2.2, .drag = 0.36, .moment_ac = -0.05, .thrust = 0.04};
    const WingCoefficients rear{.lift = 0.95, .drag = 0.07, .moment_ac = -0.08, .thrust = 0.02};
    const double x_lim = controllability_limit_x_m(u, front, rear);
    CHECK(pitching_moment_coefficient(u, x_lim, front, rear) == Approx(0.0).margin(1e-14));
    // Behind the limit the aircraft can pitch up (C_m > 0), ahead of it not.
    CHECK(pitching_moment_coefficient(u, x_lim + 0.01, front, rear) > 0.0);
    CHECK(pitching_moment_coefficient(u, x_lim - 0.01, front, rear) < 0.0);
    // The printed sign of the rear C_m_ac term (erratum 9) misses that point by
    // 2 k sigma Cm_r c_r / (CL_f + CL_r sigma k).
    const double sigma_k = 13.0 / kWingArea_m2 * 0.81;
    const double shift = 2.0 * sigma_k * rear.moment_ac * 1.5 / (front.lift + rear.lift * sigma_k);
    CHECK(std::abs(shift) > 1e-3);
  }
  SECTION("the Wigeon at stall with full elevons: limit about 2.22 m (reference section 1)") {
    // CL_max 1.90449 / 1.25697, Delta CL = tau_e b_e/b CL_alpha delta_e (Eq 30-31) =
    // 0.449666 * 0.868 * 4.416021 * 10 deg = 0.300828 up on the front wing, down on the rear.
    const double delta = 0.449666 * 0.868 * kWingLiftSlope_per_rad * 10.0 * kDeg;
    const double cl_f = kFrontMaxLiftCoefficient + delta, cl_r = kRearMaxLiftCoefficient - delta;
    const WingCoefficients front{
        .lift = cl_f,
        .drag = wing_drag_coefficient(kWingZeroLiftDrag, cl_f, kWingAspectRatio, kOswaldFactor),
        .moment_ac = kWingMomentCoefficientAc};
    const WingCoefficients rear{
        .lift = cl_r,
        .drag = wing_drag_coefficient(kWingZeroLiftDrag, cl_r, kWingAspectRatio, kOswaldFactor),
        .moment_ac = kWingMomentCoefficientAc};
    CHECK(controllability_limit_x_m(g, front, rear) == Approx(2.22).margin(0.005));
  }
  SECTION("static margin") {
    CHECK(static_margin(2.65, 2.60, 1.25) == Approx(0.04).epsilon(1e-12));
    CHECK(static_margin(2.60, 2.65, 1.25) < 0.0);
  }
}
