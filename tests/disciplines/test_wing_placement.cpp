// Flight condition and wing placement and sizing (paper III.A-B, Eq 1-10, Fig 5-6). Wigeon
// values from shared/reference/wigeon.md (section 1: design point of the 2021 design code;
// section 2: what reproduces) and the paper's Table 5.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/aero/pitching_moment.hpp"
#include "disciplines/wing/flight_condition_component.hpp"
#include "disciplines/wing/wing_placement.hpp"
#include "disciplines/wing/wing_placement_component.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::wing;
using namespace tandem::testing::wigeon;
using nlohmann::json;

namespace {

const DisciplineEntry kWingEntry = wing_placement_discipline();
const DisciplineEntry kFlightEntry = flight_condition_discipline();

// One discipline evaluated on its own, as `tandem eval` does.
struct Evaluated {
  Problem problem;
  std::vector<double> values;
  double operator[](const char* name) const { return values[problem.model->variable(name).start]; }
  [[nodiscard]] std::vector<ConstraintResult> constraints() const {
    return problem.model->evaluate_constraints(values);
  }
};

Evaluated evaluate(const DisciplineEntry& entry, const json& section) {
  Problem problem = assemble_single(entry, ConfigDocument::from_json(section, "test"));
  std::vector<double> values = problem.start;
  problem.model->run(values);
  return {std::move(problem), std::move(values)};
}

json wigeon_section() { return eval_example("wing_placement"); }

json flight_section() { return eval_example("flight_condition"); }

// The message of the InputError that building or binding `section` throws ("" if none).
std::string input_error(const DisciplineEntry& entry, const json& section) {
  try {
    static_cast<void>(assemble_single(entry, ConfigDocument::from_json(section, "test")));
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// The Wigeon design point as the physics sees it (reference section 1, W = 2793.79 kg).
WingPlacementInput wigeon_input() {
  const WingSpec wing{.aspect_ratio = kWingAspectRatio,
                      .taper = kWingTaper,
                      .sweep_quarter_chord_rad = 0.0,
                      .airfoil_lift_slope_per_rad = kAirfoilLiftSlope_per_rad,
                      .moment_coefficient_ac = kWingMomentCoefficientAc,
                      .zero_lift_drag_coefficient = kWingZeroLiftDrag,
                      .oswald_factor = kOswaldFactor,
                      .x_ac_m = kFrontXAc_m,
                      .z_ac_m = kFrontZ_m,
                      .cruise_lift_coefficient = kCruiseLiftCoefficient,
                      .max_lift_coefficient = kFrontMaxLiftCoefficient,
                      .elevon_delta_cl = 0.300828,
                      .cruise_thrust_coefficient = 0.0};
  WingSpec rear = wing;
  rear.x_ac_m = kRearXAc_m;
  rear.z_ac_m = kRearZ_m;
  rear.max_lift_coefficient = kRearMaxLiftCoefficient;
  return {.total_area_m2 = kTotalWingArea_m2,
          .area_ratio = 1.0,
          .front = wing,
          .rear = rear,
          .lift_slope_efficiency = kLiftSlopeEfficiency,
          .downwash_correction_factor = 0.5,
          .rear_velocity_ratio = 1.0,
          .shaft_power_per_engine_w = kShaftPowerPerEngine_w,
          .density_kg_m3 = kCruiseDensity_kg_m3,
          .mach = kCruiseMach,
          .weight_n = kTable5Mass_kg * kGravity_m_s2,
          .z_cg_m = kZCg_m,
          .x_cg_aft_m = kTable5XCg_m};
}

}  // namespace

TEST_CASE("Flight condition of the Wigeon", "[flight_condition][wigeon]") {
  const Evaluated e = evaluate(kFlightEntry, flight_section());
  CHECK(e["flight.temperature_k"] == Approx(281.65).epsilon(1e-12));  // reference section 1
  // Standard ISA (R = 287.05287): 1.111642; the design code printed 1.11162 (aero tests).
  CHECK(e["flight.density_kg_m3"] == Approx(1.1116425).epsilon(1e-7));
  CHECK(e["flight.speed_of_sound_m_s"] == Approx(336.434).epsilon(1e-6));
  // Reference section 1 prints Mach 0.21458 (the design code's a = sqrt(1.4 287 T)); the
  // standard gas constant gives 0.214564: relative 1e-4.
  CHECK(e["flight.mach"] == Approx(kCruiseMach).epsilon(1e-4));
  CHECK(e["flight.mach"] == Approx(72.18676 / 336.43397).epsilon(1e-7));
  CHECK(e["flight.cruise_dynamic_pressure_pa"] ==
        Approx(0.5 * 1.1116425 * 72.18676 * 72.18676).epsilon(1e-7));
  CHECK(e["flight.min_control_speed_m_s"] == Approx(48.0).epsilon(1e-12));  // paper Table 2
  CHECK(e["flight.gravity_m_s2"] == 9.80665);
}

TEST_CASE("Flight condition: defaults and bad input", "[flight_condition][bad_input]") {
  json section = {{"altitude_m", 0.0}, {"cruise_speed_m_s", 50.0}, {"stall_speed_m_s", 30.0}};
  const Evaluated e = evaluate(kFlightEntry, section);
  CHECK(e["flight.min_control_speed_m_s"] == Approx(36.0).epsilon(1e-12));  // default 1.2
  CHECK(e["flight.gravity_m_s2"] == 9.80665);
  CHECK(e["flight.density_kg_m3"] == Approx(1.225).epsilon(1e-5));

  json slow = section;
  slow["stall_speed_m_s"] = 60.0;
  CHECK_THAT(input_error(kFlightEntry, slow),
             Catch::Contains("/cruise_speed_m_s") && Catch::Contains("stall_speed_m_s = 60"));
  json high = section;
  high["altitude_m"] = 12000.0;
  CHECK_THAT(input_error(kFlightEntry, high),
             Catch::Contains("/altitude_m") && Catch::Contains("12000"));
  json ratio = section;
  ratio["min_control_speed_ratio"] = 0.9;
  CHECK_THAT(input_error(kFlightEntry, ratio), Catch::Contains("/min_control_speed_ratio"));
  json missing = section;
  missing.erase("cruise_speed_m_s");
  CHECK_THAT(input_error(kFlightEntry, missing), Catch::Contains("cruise_speed_m_s"));
}

TEST_CASE("Wing sizing relations by hand", "[wing_placement]") {
  const WingAreas a = split_area(20.0, 1.5);
  CHECK(a.front_m2 == Approx(8.0).epsilon(1e-14));
  CHECK(a.rear_m2 == Approx(12.0).epsilon(1e-14));
  CHECK(equal_lift_coefficient(10000.0, 2000.0, 10.0) == Approx(0.5).epsilon(1e-14));
  // Reference section 1: 311.99 kg per 9.910671 m2 wing.
  CHECK(wing_mass_kg(kWingArea_m2, 311.99 / kWingArea_m2) == Approx(311.99).epsilon(1e-12));
}

TEST_CASE("Wigeon wing placement reproduces the published values", "[wing_placement][wigeon]") {
  const Evaluated e = evaluate(kWingEntry, wigeon_section());
  // Geometry, reference section 1 (7 digits: relative 1e-6).
  CHECK(e["wing.front_area_m2"] == Approx(kWingArea_m2).epsilon(1e-6));
  CHECK(e["wing.rear_area_m2"] == Approx(kWingArea_m2).epsilon(1e-6));
  CHECK(e["wing.front_span_m"] == Approx(kWingSpan_m).epsilon(1e-6));
  CHECK(e["wing.rear_span_m"] == Approx(kWingSpan_m).epsilon(1e-6));
  CHECK(e["wing.front_root_chord_m"] == Approx(kWingRootChord_m).epsilon(1e-6));
  CHECK(e["wing.front_tip_chord_m"] == Approx(0.45 * kWingRootChord_m).epsilon(1e-6));
  CHECK(e["wing.front_mac_m"] == Approx(kWingMac_m).epsilon(1e-6));
  CHECK(e["wing.mac_m"] == Approx(1.26515).epsilon(1e-5));  // c-bar, Eq 3
  // Eq 10: CL_alpha = 4.416021 /rad per wing (reference section 1; inputs to 5-7 digits).
  CHECK(e["wing.front_cl_alpha_per_rad"] == Approx(kWingLiftSlope_per_rad).epsilon(2e-6));
  CHECK(e["wing.rear_cl_alpha_per_rad"] == Approx(kWingLiftSlope_per_rad).epsilon(2e-6));
  // Eq 6 + Eq 7 at W = 2793.79 kg (reference section 2): printed to 5 decimals.
  CHECK(e["wing.downwash_gradient_wing"] == Approx(0.15016).margin(5e-6));
  CHECK(e["wing.downwash_gradient_propeller"] == Approx(0.22146).margin(5e-6));
  CHECK(e["wing.downwash_gradient"] == Approx(kDownwashGradient).margin(5e-6));
  // Eq 5 at x_cg = 2.604 m: C_m_alpha = -0.1320 (paper Table 5, 4 digits: relative 5e-4).
  CHECK(e["wing.cm_alpha_aft_cg_per_rad"] == Approx(-0.1320).epsilon(5e-4));
  // Eq 8 hand value: 2 CL_alpha CL / (pi AR e).
  CHECK(e["wing.front_cd_alpha_per_rad"] ==
        Approx(2.0 * kWingLiftSlope_per_rad * kCruiseLiftCoefficient / (M_PI * 6.8 * 0.65))
            .epsilon(2e-6));
  // Static margin definition: (x_np - x_cg,aft) / c-bar.
  CHECK(e["wing.static_margin"] ==
        Approx((e["wing.neutral_point_x_m"] - kTable5XCg_m) / e["wing.mac_m"]).epsilon(1e-12));
  // dC_m_alpha/dx_cg = (CL_a,f S_f + CL_a,r (1 - eps') S_r) / (S c-bar), so the neutral point
  // lies -C_m_alpha / that behind 2.604 m: 2.6504 m (hand value from the published numbers).
  const double per_m = kWingLiftSlope_per_rad * (2.0 - kDownwashGradient) / 2.0 / kWingMac_m;
  CHECK(e["wing.neutral_point_x_m"] == Approx(kTable5XCg_m + 0.1320 / per_m).margin(1e-3));
  // Eq 4 at stall with full elevons: about 2.22 m (reference section 1).
  CHECK(e["wing.cg_limit_fwd_x_m"] == Approx(2.22).margin(0.005));
  CHECK(e["wing.front_stall_cl"] == Approx(kFrontMaxLiftCoefficient + 0.300828).epsilon(1e-12));
  CHECK(e["wing.rear_stall_cl"] == Approx(kRearMaxLiftCoefficient - 0.300828).epsilon(1e-12));
  // Wing masses: the areal mass of 311.99 kg per 9.910671 m2 (reference section 1).
  CHECK(e["wing.front_mass_kg"] == Approx(311.99).epsilon(1e-6));
  CHECK(e["wing.rear_mass_kg"] == Approx(311.99).epsilon(1e-6));
  CHECK(e["wing.front_dihedral_rad"] == Approx(-0.5 * M_PI / 180.0).epsilon(1e-12));
  CHECK(e["wing.rear_dihedral_rad"] == Approx(-4.0 * M_PI / 180.0).epsilon(1e-12));
  // Induced drag of the equal wings: CL^2 / (pi AR e) each.
  CHECK(
      e["wing.cruise_induced_drag_coefficient"] ==
      Approx(kCruiseLiftCoefficient * kCruiseLiftCoefficient / (M_PI * 6.8 * 0.65)).epsilon(1e-12));
  CHECK(e["wing.cruise_drag_coefficient"] ==
        Approx(kWingZeroLiftDrag +
               kCruiseLiftCoefficient * kCruiseLiftCoefficient / (M_PI * 6.8 * 0.65))
            .epsilon(1e-12));
  // Both constraints hold at the calibrated envelope's forward end 2.541 m.
  for (const auto& c : e.constraints()) {
    INFO(c.name);
    CHECK(c.holds);
  }
}

TEST_CASE("Neutral point and controllability limit are consistent with Eq 1 and 5",
          "[wing_placement]") {
  json section = wigeon_section();
  const Evaluated base = evaluate(kWingEntry, section);
  SECTION("C_m_alpha vanishes with the aft CG at the neutral point") {
    section["coupled"]["cg.x_aft_m"] = base["wing.neutral_point_x_m"];
    const Evaluated at_np = evaluate(kWingEntry, section);
    CHECK(at_np["wing.cm_alpha_aft_cg_per_rad"] == Approx(0.0).margin(1e-12));
    CHECK(at_np["wing.static_margin"] == Approx(0.0).margin(1e-12));
    // The neutral point does not depend on where the CG is.
    CHECK(at_np["wing.neutral_point_x_m"] == Approx(base["wing.neutral_point_x_m"]).epsilon(1e-14));
  }
  SECTION("C_m at the Eq 4 limit, stall coefficients, is 0") {
    const WingPlacementInput in = wigeon_input();
    const WingPlacementResult r = analyse_wing_placement(in);
    const aero::TandemGeometry g{.front = {.area_m2 = r.front.planform.area_m2,
                                           .mac_m = r.front.planform.mac_m,
                                           .x_ac_m = 0.5,
                                           .z_ac_m = 0.3},
                                 .rear = {.area_m2 = r.rear.planform.area_m2,
                                          .mac_m = r.rear.planform.mac_m,
                                          .x_ac_m = 6.1,
                                          .z_ac_m = 1.705},
                                 .z_cg_m = 0.70,
                                 .rear_velocity_ratio = 1.0};
    const double cm = aero::pitching_moment_coefficient(g, r.cg_limit_fwd_x_m,
                                                        {.lift = r.front.stall_lift_coefficient,
                                                         .drag = r.front.stall_drag_coefficient,
                                                         .moment_ac = -0.002867},
                                                        {.lift = r.rear.stall_lift_coefficient,
                                                         .drag = r.rear.stall_drag_coefficient,
                                                         .moment_ac = -0.002867});
    CHECK(cm == Approx(0.0).margin(1e-14));
    CHECK(r.cg_limit_fwd_x_m == Approx(base["wing.cg_limit_fwd_x_m"]).epsilon(1e-6));
  }
}

TEST_CASE("Neutral point moves aft with S_rear/S_fwd and with a lower AR_fwd (Fig 5, 6)",
          "[wing_placement]") {
  const WingPlacementInput base = wigeon_input();
  const WingPlacementResult r0 = analyse_wing_placement(base);
  SECTION("a larger rear wing at constant total area") {
    WingPlacementInput in = base;
    double previous = r0.neutral_point_x_m, previous_limit = r0.cg_limit_fwd_x_m;
    for (const double ratio : {1.1, 1.3, 1.6}) {
      in.area_ratio = ratio;
      const WingPlacementResult r = analyse_wing_placement(in);
      CHECK(r.neutral_point_x_m > previous);
      CHECK(r.cg_limit_fwd_x_m > previous_limit);  // controllability gets harder too
      CHECK(r.front.planform.area_m2 + r.rear.planform.area_m2 == Approx(kTotalWingArea_m2));
      previous = r.neutral_point_x_m;
      previous_limit = r.cg_limit_fwd_x_m;
    }
  }
  SECTION("a lower front aspect ratio") {
    WingPlacementInput in = base;
    double previous = r0.neutral_point_x_m;
    for (const double ar : {6.0, 5.0, 4.0}) {
      in.front.aspect_ratio = ar;
      const WingPlacementResult r = analyse_wing_placement(in);
      CHECK(r.neutral_point_x_m > previous);
      previous = r.neutral_point_x_m;
    }
  }
  SECTION("the static margin grows as the aft CG moves forward") {
    WingPlacementInput in = base;
    in.x_cg_aft_m = 2.5;
    CHECK(analyse_wing_placement(in).static_margin_aft_cg > r0.static_margin_aft_cg);
    CHECK(analyse_wing_placement(in).cm_alpha_aft_cg_per_rad < r0.cm_alpha_aft_cg_per_rad);
  }
  SECTION("more elevon authority moves the controllability limit forward") {
    WingPlacementInput in = base;
    in.front.elevon_delta_cl = 0.0;
    in.rear.elevon_delta_cl = 0.0;
    CHECK(analyse_wing_placement(in).cg_limit_fwd_x_m > r0.cg_limit_fwd_x_m + 0.3);
  }
  SECTION("without the propeller term the downwash is the wing part only") {
    WingPlacementInput in = base;
    in.shaft_power_per_engine_w = 0.0;
    const WingPlacementResult r = analyse_wing_placement(in);
    CHECK(r.downwash.propeller == 0.0);
    CHECK(r.downwash.total == Approx(0.15016).margin(5e-6));
    CHECK(r.neutral_point_x_m > r0.neutral_point_x_m);  // less downwash: rear wing stronger
  }
}

TEST_CASE("Cruise lift from the weight", "[wing_placement]") {
  json section = wigeon_section();
  section["cruise_lift"] = "from_weight";
  section.erase("front_cruise_cl");
  section.erase("rear_cruise_cl");
  section["coupled"]["flight.cruise_dynamic_pressure_pa"] = 2896.286;
  const Evaluated e = evaluate(kWingEntry, section);
  const double cl = kTable5Mass_kg * kGravity_m_s2 / (2896.286 * kTotalWingArea_m2);  // 0.4772
  CHECK(e["wing.front_cruise_cl"] == Approx(cl).epsilon(1e-12));
  CHECK(e["wing.rear_cruise_cl"] == Approx(cl).epsilon(1e-12));
  // A smaller C_L than the design code's 0.515839 gives a smaller propeller downwash (C_L^(3/4)).
  CHECK(e["wing.downwash_gradient_propeller"] ==
        Approx(0.221457 * std::pow(cl / kCruiseLiftCoefficient, 0.75)).epsilon(1e-5));
  SECTION("a weight the wings cannot carry below CL_max is an analysis failure") {
    section["coupled"]["flight.cruise_dynamic_pressure_pa"] = 500.0;  // CL = 2.76 > 1.90
    Problem problem = assemble_single(kWingEntry, ConfigDocument::from_json(section, "test"));
    std::vector<double> values = problem.start;
    CHECK_THROWS_WITH(problem.model->run(values),
                      Catch::Contains("wing.front_cl_max") && Catch::Contains("cruise lift"));
  }
}

TEST_CASE("Thrust terms enter only C_m at the CG", "[wing_placement]") {
  WingPlacementInput in = wigeon_input();
  const WingPlacementResult without = analyse_wing_placement(in);
  in.front.cruise_thrust_coefficient = 0.032114;
  in.rear.cruise_thrust_coefficient = 0.032114;
  const WingPlacementResult with = analyse_wing_placement(in);
  // Eq 1: + C_T,f z_cg,f S_f / (S c) - C_T,r z_cg,r S_r / (S c) with z 0.4 and 1.005 m.
  CHECK(with.cruise_cm_aft_cg - without.cruise_cm_aft_cg ==
        Approx(0.032114 * (0.4 - 1.005) / 2.0 / with.reference.mac_m).epsilon(1e-9));
  CHECK(with.cg_limit_fwd_x_m == without.cg_limit_fwd_x_m);
  CHECK(with.neutral_point_x_m == without.neutral_point_x_m);
}

TEST_CASE("Bad wing input is rejected with the key named", "[wing_placement][bad_input]") {
  const auto with = [](const char* key, json value) {
    json section = wigeon_section();
    section[key] = std::move(value);
    return input_error(kWingEntry, section);
  };
  CHECK(input_error(kWingEntry, wigeon_section()).empty());
  CHECK_THAT(with("total_area_m2", 0.0), Catch::Contains("/total_area_m2") &&
                                             Catch::Contains("m2") && Catch::Contains("(0, inf)"));
  CHECK_THAT(with("total_area_m2", -19.8), Catch::Contains("/total_area_m2"));
  CHECK_THAT(with("area_ratio", 0.0), Catch::Contains("/area_ratio"));
  CHECK_THAT(with("area_ratio", -1.0), Catch::Contains("/area_ratio"));
  CHECK_THAT(with("front_aspect_ratio", 0.0), Catch::Contains("/front_aspect_ratio"));
  CHECK_THAT(with("rear_aspect_ratio", -6.8), Catch::Contains("/rear_aspect_ratio"));
  CHECK_THAT(with("front_taper", 0.0), Catch::Contains("/front_taper"));
  CHECK_THAT(with("rear_taper", 1.2), Catch::Contains("/rear_taper"));
  CHECK_THAT(with("front_oswald_factor", 1.5), Catch::Contains("/front_oswald_factor"));
  CHECK_THAT(with("front_sweep_quarter_chord_deg", 90.0),
             Catch::Contains("/front_sweep_quarter_chord_deg"));
  CHECK_THAT(with("areal_mass_kg_m2", "heavy"), Catch::Contains("/areal_mass_kg_m2"));
  CHECK_THAT(with("cruise_lift", "guess"),
             Catch::Contains("/cruise_lift") && Catch::Contains("from_weight"));
  // A front wing behind the rear wing.
  CHECK_THAT(with("front_x_ac_m", 6.5),
             Catch::Contains("/rear_x_ac_m") && Catch::Contains("front_x_ac_m = 6.5"));
  // A stall lift below the cruise lift.
  CHECK_THAT(with("rear_cl_max", 0.4),
             Catch::Contains("/rear_cl_max") && Catch::Contains("rear_cruise_cl = 0.515839"));
  // A required key missing.
  json missing = wigeon_section();
  missing.erase("front_x_ac_m");
  CHECK_THAT(input_error(kWingEntry, missing), Catch::Contains("front_x_ac_m"));
  // A coupled input out of range.
  json supersonic = wigeon_section();
  supersonic["coupled"]["flight.mach"] = 1.2;
  CHECK_THAT(input_error(kWingEntry, supersonic), Catch::Contains("/coupled/flight.mach"));
  // A misspelt key is unknown.
  CHECK_THAT(with("front_aspect_ration", 6.8), Catch::Contains("front_aspect_ration"));
}

TEST_CASE("A sweep moving the front wing behind the rear one fails the point, not the run",
          "[wing_placement]") {
  Problem problem = assemble_single(kWingEntry, ConfigDocument::from_json(wigeon_section(), "t"));
  std::vector<double> values = problem.start;
  set_parameter(problem, values, "wing.front_x_ac_m", 7.0);
  CHECK_THROWS_AS(problem.model->run(values), AnalysisError);
  values = problem.start;
  set_parameter(problem, values, "elevon.rear_delta_cl", 5.0);
  CHECK_THROWS_WITH(problem.model->run(values), Catch::Contains("elevon.rear_delta_cl"));
}

TEST_CASE("tandem eval wing_placement and flight_condition from the command line",
          "[wing_placement][cli]") {
  using tandem::testing::run_tandem;
  const auto wing = run_tandem("eval wing_placement " + eval_path("wing_placement"));
  REQUIRE(wing.exit_code == 0);
  const json result = json::parse(wing.out);
  CHECK(result["outputs"]["wing.downwash_gradient"].get<double>() ==
        Approx(kDownwashGradient).margin(5e-6));
  CHECK(result["outputs"]["wing.cm_alpha_aft_cg_per_rad"].get<double>() ==
        Approx(-0.1320).epsilon(5e-4));
  CHECK(result["constraints"].size() == 2);

  const auto flight = run_tandem("eval flight_condition " + eval_path("flight_condition"));
  REQUIRE(flight.exit_code == 0);
  CHECK(json::parse(flight.out)["outputs"]["flight.min_control_speed_m_s"].get<double>() ==
        Approx(48.0));

  json bad = wigeon_section();
  bad["rear_x_ac_m"] = 0.2;
  const auto rejected =
      run_tandem("eval wing_placement " + tandem::testing::write_temp(bad.dump()));
  CHECK(rejected.exit_code == 2);
  CHECK_THAT(rejected.err, Catch::Contains("/rear_x_ac_m"));

  json unstable = wigeon_section();
  unstable["coupled"]["cg.x_aft_m"] = 2.7;  // behind the neutral point 2.650 m
  const auto violated =
      run_tandem("eval wing_placement " + tandem::testing::write_temp(unstable.dump()));
  CHECK(violated.exit_code == 4);
}
