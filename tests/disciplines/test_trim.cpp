// The cruise trim (issue 15) against the check values of shared/reference/wigeon.md section 5.4,
// printed to four or five digits (so 1e-3 relative covers the last printed digit), and its parts
// at hand-checked points.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/aero/profile_drag.hpp"
#include "disciplines/aero/tandem_polar.hpp"
#include "disciplines/trim/cruise_trim.hpp"
#include "disciplines/trim/trim_component.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Evaluated {
  Problem problem;
  std::vector<double> values;
  [[nodiscard]] double operator[](const std::string& name) const {
    return values[problem.model->variable(name).start];
  }
  [[nodiscard]] ConstraintResult constraint(const std::string& name) const {
    for (const auto& c : problem.model->evaluate_constraints(values)) {
      if (c.name == name) return c;
    }
    FAIL("no constraint " << name);
    return {};
  }
};

const DisciplineEntry kTrim = trim::discipline();

nlohmann::json eval_config(const nlohmann::json& changes = nlohmann::json::object()) {
  return testing::wigeon::eval_example("cruise_trim", changes);
}

Evaluated evaluate(const nlohmann::json& section) {
  Evaluated e{assemble_single(kTrim, ConfigDocument::from_json(section, "test")), {}};
  e.values = e.problem.start;
  e.problem.model->run(e.values);
  return e;
}

// The Wigeon's NACA 44017 polar near the cruise C_L (configs/wigeon.json).
aero::ProfileDragTable wigeon_profile() {
  return {{0.4810, 0.5043, 0.5284, 0.5533}, {0.00621, 0.00617, 0.00615, 0.00615}};
}

}  // namespace

TEST_CASE("Trimmed cruise at the Table 5 point: reference 5.4 check values", "[trim]") {
  const Evaluated e = evaluate(eval_config());
  CHECK(e["trim.front_cl"] == Approx(0.6002).epsilon(1e-3));
  CHECK(e["trim.rear_cl"] == Approx(0.3543).epsilon(1e-3));
  CHECK(e["trim.cd"] == Approx(0.03443).epsilon(1e-3));
  CHECK(e["trim.thrust_n"] == Approx(1976.7).epsilon(1e-3));
  CHECK(e["trim.lift_to_drag"] == Approx(13.86).epsilon(1e-3));
  // C_T per wing equals C_D with equal thrust on equal wings (reference section 5.4).
  CHECK(e["trim.front_thrust_coefficient"] == Approx(e["trim.cd"]).epsilon(1e-14));
  CHECK(e["trim.rear_thrust_coefficient"] == Approx(e["trim.cd"]).epsilon(1e-14));
  // "About 0.5 deg of differential elevon" (reference section 5.4): ours 0.467 deg.
  CHECK(e["trim.elevon_deg"] == Approx(0.466566).epsilon(1e-5));
  // The three equations hold.
  CHECK(e["trim.lift_residual"] <= 1e-14);
  CHECK(e["trim.cm_residual"] <= 1e-12);
  CHECK(e["trim.thrust_n"] ==
        Approx(e["trim.cd"] * 2896.27 * 2 * testing::wigeon::kWingArea_m2).epsilon(1e-14));
  // P = T V / eta_p per engine, 12 engines.
  CHECK(e["trim.shaft_power_per_engine_w"] ==
        Approx(e["trim.thrust_n"] / 12.0 * testing::wigeon::kCruiseSpeed_m_s / 0.8138)
            .epsilon(1e-14));
}

TEST_CASE("The trimmed state lies on both lift curves", "[trim]") {
  // C_L,f = a (alpha - alpha_0L) + C_L_de de, C_L,r = a (alpha (1 - deps) - alpha_0L - eps_0) -
  // C_L_de de with eps_0 = deps (i_f - alpha_0L) = 0.371621 x 3 deg.
  const Evaluated e = evaluate(eval_config({{"front_incidence_deg", 1.5}}));
  const double a = 4.416018, de = 1.7237, deps = 0.371621;
  const double alpha = e["trim.alpha_deg"] * kDeg, elevon = e["trim.elevon_deg"] * kDeg;
  const double eps0 = deps * (1.5 + 3.0) * kDeg;
  CHECK(e["trim.downwash_at_zero_alpha_deg"] == Approx(deps * 4.5).epsilon(1e-14));
  CHECK(e["trim.front_cl"] ==
        Approx(a * (alpha + 1.5 * kDeg + 3.0 * kDeg) + de * elevon).epsilon(1e-12));
  CHECK(e["trim.rear_cl"] ==
        Approx(a * (alpha * (1.0 - deps) + 3.0 * kDeg - eps0) - de * elevon).epsilon(1e-12));
  // The incidence moves alpha and the elevon, not the lift split that lift and moment fix.
  const Evaluated base = evaluate(eval_config());
  CHECK(e["trim.front_cl"] == Approx(base["trim.front_cl"]).epsilon(1e-12));
  CHECK(e["trim.alpha_deg"] < base["trim.alpha_deg"]);
}

TEST_CASE("The trim at each CG extreme with its own mass", "[trim]") {
  // A forward CG needs more nose-up elevon; an aft one less. The aft state's lighter mass
  // (2607 kg in the published Wigeon) lowers both C_L.
  const Evaluated e = evaluate(eval_config(
      {{"coupled", {{"cg.x_fwd_m", 2.54}, {"cg.x_aft_m", 2.61}, {"cg.mass_at_aft_kg", 2607.0}}}}));
  CHECK(e["trim.elevon_fwd_cg_deg"] > e["trim.elevon_deg"]);
  CHECK(e["trim.elevon_aft_cg_deg"] < e["trim.elevon_deg"]);
  CHECK(e["trim.elevon_travel_share"] == Approx(std::max(std::abs(e["trim.elevon_fwd_cg_deg"]),
                                                         std::abs(e["trim.elevon_aft_cg_deg"])) /
                                                10.0)
                                             .epsilon(1e-14));
  CHECK(e["trim.cm_residual"] <= 1e-12);
  CHECK(e["trim.lift_residual"] <= 1e-14);
  // Far forward, the trim needs more than half of the 10 deg travel: the constraint fails.
  const Evaluated far = evaluate(eval_config({{"coupled", {{"cg.x_fwd_m", 1.7}}}}));
  const ConstraintResult travel = far.constraint("trim.elevon_travel");
  CHECK_FALSE(travel.holds);
  CHECK(travel.value > 0.5);
}

TEST_CASE("The tandem polar of the sizing code: L/D 16.06 at C_L 0.515839", "[trim][aero]") {
  // Reference section 5.4: k_wl = (1 + 0.5/8.2093)^2 = 1.12552, A_eff = 3.4 x k_wl = 3.8268,
  // e_t = 0.997 / (0.5 + (1 - 0.66 r)/(2.1 + 7.4 r)) = 1.3050 at r = 1.4 / 8.2093.
  const double span_m = 8.2093;
  const double k_wl = aero::winglet_aspect_ratio_factor(0.5, span_m, 2.0);
  CHECK(k_wl == Approx(1.12552).epsilon(1e-5));
  const double aspect = aero::tandem_effective_aspect_ratio(0.5, 6.8, 6.8, k_wl);
  CHECK(aspect == Approx(3.8268).epsilon(1e-4));
  const double e_t = aero::tandem_span_efficiency(0.997, 1.4 / span_m);
  CHECK(e_t == Approx(1.3050).epsilon(1e-4));
  const aero::ProfileDragTable profile = wigeon_profile();
  const trim::DragPolar polar{.form = trim::DragPolar::Form::tandem,
                              .other_zero_lift_drag_coefficient = 0.0083822,
                              .tandem = {.effective_aspect_ratio = aspect,
                                         .span_efficiency = e_t,
                                         .profile_interference = 1.1,
                                         .front_leading_edge_sweep_rad = 0.0,
                                         .rear_leading_edge_sweep_rad = 0.0,
                                         .profile = &profile}};
  const trim::PairLift lift{.front_area_share = 0.5,
                            .rear_area_share = 0.5,
                            .rear_dynamic_pressure_ratio = 1.0,
                            .front_lift_coefficient = 0.515839,
                            .rear_lift_coefficient = 0.515839};
  const double cd = trim::aircraft_drag_coefficient(polar, lift);
  // 0.0083822 + 1.1 x 0.00616 + 0.016960 = 0.032118 (the code's thrust gives 0.032114).
  CHECK(cd == Approx(0.032114).epsilon(5e-4));
  CHECK(0.515839 / cd == Approx(16.06).epsilon(1e-3));
  // The paper prints 16.3: 1.5 % above, which no variant of the code gives (reference 5.4).
  CHECK(0.515839 / cd < 16.3 * (1.0 - 0.014));
  // Outside the measured polar: an error naming the section C_L, never an extrapolation.
  trim::PairLift high = lift;
  high.front_lift_coefficient = high.rear_lift_coefficient = 0.7;
  CHECK_THROWS_WITH(trim::aircraft_drag_coefficient(polar, high),
                    Catch::Contains("lies outside the profile drag table's [0.481, 0.5533]"));
}

TEST_CASE("Profile drag table: linear interpolation, refused when malformed", "[trim][aero]") {
  const aero::ProfileDragTable profile = wigeon_profile();
  // Half way between 0.5043 (0.00617) and 0.5284 (0.00615).
  CHECK(profile.drag_coefficient(0.51635) == Approx(0.00616).epsilon(1e-12));
  CHECK(profile.drag_coefficient(0.4810) == 0.00621);
  CHECK(profile.drag_coefficient(0.5533) == 0.00615);
  CHECK_FALSE(profile.covers(0.56));
  CHECK_THROWS_WITH(aero::ProfileDragTable({0.1, 0.1}, {0.01, 0.01}),
                    Catch::Contains("must increase"));
  CHECK_THROWS_WITH(aero::ProfileDragTable({0.1}, {0.01}), Catch::Contains("two or more"));
}

TEST_CASE("Cruise trim: bad input and impossible trims", "[trim][errors]") {
  CHECK(testing::error_of([] {
          evaluate(eval_config({{"propeller_efficiency", 1.2}}));
        }) == "/propeller_efficiency: value 1.2 is outside the allowed range (0, 1)");
  CHECK_THAT(testing::error_of([] {
               evaluate(eval_config({{"engine_count", 0}}));
             }),
             Catch::Contains("/engine_count"));
  CHECK_THAT(
      testing::error_of([] {
        evaluate(eval_config({{"polar", "tandem"},
                              {"planar_span_efficiency", 0.997},
                              {"profile_drag", {{"cl", {0.5, 0.4}}, {"cd", {0.006, 0.006}}}}}));
      }),
      Catch::Contains("/profile_drag: the lift coefficients of a profile drag table must "
                      "increase"));
  CHECK_THAT(testing::error_of([] {
               evaluate(eval_config({{"polar", "biplane"}}));
             }),
             Catch::Contains("/polar"));
  // No elevon at all: no trim, and the message says why.
  try {
    evaluate(eval_config(
        {{"coupled",
          {{"elevon.front_cl_delta_per_rad", 0.0}, {"elevon.rear_cl_delta_per_rad", 0.0}}}}));
    FAIL("no error");
  } catch (const AnalysisError& error) {
    CHECK_THAT(error.what(), Catch::Contains("cruise trim at MTOM: the elevons give no pitch "
                                             "control"));
  }
}
