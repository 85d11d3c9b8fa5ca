// Open-loop cruise dynamics (paper III.E, Eq 66-78, Table 8, Appendix B).
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <span>
#include <vector>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/problem.hpp"
#include "disciplines/common/derivative_keys.hpp"
#include "disciplines/dynamics/dynamics_component.hpp"
#include "disciplines/dynamics/modes.hpp"
#include "disciplines/dynamics/response.hpp"
#include "disciplines/dynamics/state_space.hpp"
#include "disciplines/dynamics/zeros.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/run_cli.hpp"

using namespace tandem;
using namespace tandem::dynamics;

namespace {

nlohmann::json wigeon_input() {
  return nlohmann::json::parse(tandem::testing::read_file(
      tandem::testing::source_path("configs/eval/cruise_dynamics.json")));
}

// cruise_dynamics alone on a section, run once: what `tandem eval cruise_dynamics` computes.
struct Evaluated {
  Problem problem;
  std::vector<double> values;
  double operator[](const std::string& name) const {
    return values[problem.model->variable(name).start];
  }
  std::span<const double> vector(const std::string& name) const {
    const auto& v = problem.model->variable(name);
    return std::span<const double>(values).subspan(v.start, v.spec.size);
  }
};

Evaluated evaluate(const nlohmann::json& section) {
  Evaluated e{assemble_single(discipline(), ConfigDocument::from_json(section, "test")), {}};
  e.values = e.problem.start;
  e.problem.model->run(e.values);
  return e;
}

std::string error_of(const nlohmann::json& input) {
  return tandem::testing::error_of([&] { (void)evaluate(input); });
}

// The derivatives and reference quantities of a section (missing derivatives 0).
struct OpenLoop {
  SymmetricDerivatives s;
  AsymmetricDerivatives a;
  ReferenceQuantities r;
};
OpenLoop open_loop(const nlohmann::json& input) {
  OpenLoop o;
  for (const auto& k : kSymmetricKeys) o.s.*k.member = input.value(k.key, 0.0);
  for (const auto& k : kAsymmetricKeys) o.a.*k.member = input.value(k.key, 0.0);
  for (const auto& k : kReferenceKeys) o.r.*k.member = input.at(k.key).get<double>();
  return o;
}

// The modes of both motions of a section (paper Table 8).
struct Motions {
  std::vector<Mode> symmetric, asymmetric;
};
Motions motions_of(const nlohmann::json& input) {
  const OpenLoop o = open_loop(input);
  return {classify_modes(eigenvalues(symmetric_state_space(o.s, o.r).A), Motion::symmetric,
                         o.r.chord_m / o.r.V0_m_s),
          classify_modes(eigenvalues(asymmetric_state_space(o.a, o.r).A), Motion::asymmetric,
                         o.r.span_m / o.r.V0_m_s)};
}

const Mode& mode(const std::vector<Mode>& modes, const std::string& name) {
  for (const auto& m : modes) {
    if (m.name == name) return m;
  }
  FAIL("no mode " << name);
  return modes.front();
}

}  // namespace

TEST_CASE("Table 8 eigenvalues of the Wigeon from the Table 5 derivatives", "[dynamics][wigeon]") {
  // Paper Table 8 (model eigenvalues, 1/s). wigeon.md sections 1-2: with the design-code inertias
  // and C_Zq = -2.4294 the Table 5 derivatives give Table 8 within about 0.5 % (symmetric) and a
  // few percent (asymmetric): the paper does not publish its exact mass and inertia inputs, so
  // Table 8 is a loose check. Tolerances: 0.6 % symmetric; asymmetric 0.6 % except the Dutch-roll
  // real part (-0.00736 against -0.00699, 5.3 %: it is the difference of nearly equal terms).
  const Motions r = motions_of(wigeon_input());
  const auto& sym = r.symmetric;
  const auto& asym = r.asymmetric;
  const auto re = [](const Mode& m) { return m.eigenvalue_per_s.real(); };
  const auto im = [](const Mode& m) { return m.eigenvalue_per_s.imag(); };
  CHECK(re(mode(sym, "short period (aperiodic 1)")) == Approx(-2.47).epsilon(0.006));
  CHECK(re(mode(sym, "short period (aperiodic 2)")) == Approx(-0.89).epsilon(0.006));
  CHECK(re(mode(sym, "phugoid")) == Approx(-0.0226).epsilon(0.006));
  CHECK(im(mode(sym, "phugoid")) == Approx(0.0361).epsilon(0.006));
  CHECK(re(mode(asym, "aperiodic roll")) == Approx(-2.52).epsilon(0.006));
  CHECK(re(mode(asym, "Dutch roll")) == Approx(-0.00699).epsilon(0.06));
  CHECK(im(mode(asym, "Dutch roll")) == Approx(0.97).epsilon(0.006));
  CHECK(re(mode(asym, "spiral")) == Approx(0.0125).epsilon(0.006));
  // The tandem's symmetric motion: two real roots and one pair (paper III.E); the spiral is the
  // only unstable mode.
  CHECK(sym.size() == 3);
  CHECK(mode(sym, "short period (aperiodic 1)").kind == ModeKind::short_period);
  CHECK(mode(sym, "short period (aperiodic 1)").aperiodic_root == 1);
  CHECK(mode(asym, "spiral").kind == ModeKind::spiral);
  CHECK_FALSE(mode(asym, "spiral").stable);
  CHECK(mode(asym, "Dutch roll").stable);
  // Pinned, ours (full precision), so that a change in the equations shows.
  CHECK(re(mode(sym, "short period (aperiodic 1)")) == Approx(-2.462541265).epsilon(1e-8));
  CHECK(im(mode(asym, "Dutch roll")) == Approx(0.9716949539).epsilon(1e-8));
  // The component's outputs are the same roots (one eigenvalue code).
  const Evaluated e = evaluate(wigeon_input());
  CHECK(e["dynamics.spiral_eigenvalue_per_s"] == re(mode(asym, "spiral")));
  CHECK(e["dynamics.roll_eigenvalue_per_s"] == re(mode(asym, "aperiodic roll")));
  CHECK(e["dynamics.dutch_roll_frequency_rad_s"] ==
        mode(asym, "Dutch roll").natural_frequency_rad_s);
  CHECK(e.vector("dynamics.symmetric_eigenvalues_re_per_s")[0] ==
        re(mode(sym, "short period (aperiodic 1)")));
}

TEST_CASE("Normalised eigenvalues (Appendix B) agree with the dimensional ones", "[dynamics]") {
  // Paper Table 8, numerical model column: lambda_c = lambda c/V0, lambda_b = lambda b/V0.
  const auto input = wigeon_input();
  const Motions r = motions_of(input);
  const double c_over_v = input["chord_m"].get<double>() / input["V0_m_s"].get<double>();
  const double b_over_v = input["span_m"].get<double>() / input["V0_m_s"].get<double>();
  for (const auto& m : r.symmetric) {
    CHECK(m.normalised.real() == Approx(m.eigenvalue_per_s.real() * c_over_v).epsilon(1e-12));
  }
  for (const auto& m : r.asymmetric) {
    CHECK(m.normalised.imag() == Approx(m.eigenvalue_per_s.imag() * b_over_v).epsilon(1e-12));
  }
  // Against the published normalised values (same loose tolerances as Table 8).
  CHECK(mode(r.symmetric, "short period (aperiodic 1)").normalised.real() ==
        Approx(-0.04332).epsilon(0.006));
  CHECK(mode(r.asymmetric, "spiral").normalised.real() == Approx(0.0014239).epsilon(0.006));
  CHECK(mode(r.asymmetric, "Dutch roll").normalised.imag() == Approx(0.1103).epsilon(0.006));
}

TEST_CASE("Eigenvalues of A are the roots of its characteristic polynomial", "[dynamics]") {
  const auto input = wigeon_input();
  SymmetricDerivatives s{.CXu = -0.16374,
                         .CXa = 0.2487,
                         .CZu = -0.024899,
                         .CZa = -3.6501,
                         .CZadot = -3.6320,
                         .CZq = -2.4294,
                         .CZ0 = -0.47724344,
                         .Cmu = 0.0061871,
                         .Cma = -0.1320,
                         .Cmadot = -10.0364,
                         .Cmq = -22.9669,
                         .Cmde = -3.8147};
  ReferenceQuantities ref{.muc = 100.22184,
                          .mub = 15.445368,
                          .KX2 = 0.043676362,
                          .KY2 = 3.9915779,
                          .KZ2 = 0.17361904,
                          .KXZ = 0.006137376,
                          .CL = 0.515839,
                          .V0_m_s = 72.18676,
                          .chord_m = 1.26515,
                          .span_m = 8.2093};
  const auto ss = symmetric_state_space(s, ref);
  const auto coefficients = characteristic_polynomial(ss.A);
  for (const auto& root : eigenvalues(ss.A)) {
    std::complex<double> p = 0.0;
    for (const double c : coefficients) p = p * root + c;
    // |p(root)| relative to the size of the terms: the polynomial's coefficients span 1 to ~0.01.
    CHECK(std::abs(p) < 1e-10);
  }
  CHECK(coefficients.size() == 5);
  CHECK(coefficients[1] == Approx(-ss.A.trace()));
  CHECK(coefficients[4] == Approx(ss.A.determinant()));
}

TEST_CASE("Mode properties by hand", "[dynamics]") {
  // lambda = -1 +- 2j: omega_n = sqrt 5, zeta = 1/sqrt 5, period pi, half time ln 2.
  const auto modes =
      classify_modes({{-1.0, 2.0}, {-1.0, -2.0}, {-5.0, 0.0}, {0.1, 0.0}}, Motion::asymmetric, 0.1);
  REQUIRE(modes.size() == 3);
  CHECK(modes[0].name == "aperiodic roll");
  CHECK(modes[0].eigenvalue_per_s.real() == -5.0);
  CHECK(modes[1].name == "Dutch roll");
  CHECK(modes[1].natural_frequency_rad_s == Approx(std::sqrt(5.0)));
  CHECK(modes[1].damping_ratio == Approx(1.0 / std::sqrt(5.0)));
  CHECK(modes[1].period_s == Approx(std::numbers::pi));
  CHECK(modes[1].half_or_double_time_s == Approx(std::log(2.0)));
  CHECK(modes[2].name == "spiral");
  CHECK(modes[2].kind == ModeKind::spiral);
  CHECK(mode_name(ModeKind::dutch_roll, 2) == "Dutch roll (aperiodic 2)");
  CHECK_FALSE(modes[2].stable);
  CHECK(modes[2].half_or_double_time_s == Approx(std::log(2.0) / 0.1));
  // A conventional symmetric case: two pairs, the faster is the short period.
  const auto sym =
      classify_modes({{-2, 3}, {-2, -3}, {-0.01, 0.1}, {-0.01, -0.1}}, Motion::symmetric, 1.0);
  CHECK(sym[0].name == "short period");
  CHECK(sym[1].name == "phugoid");
}

TEST_CASE("Channel zeros of a system with known transfer functions", "[dynamics]") {
  // x1' = x2, x2' = -2 x1 - 3 x2 + u: y = x1 gives 1/(s^2 + 3 s + 2), no zero; y = x2 gives
  // s/(s^2 + 3 s + 2), a zero at 0. Both realisations are minimal.
  Eigen::MatrixXd a(2, 2);
  a << 0, 1, -2, -3;
  Eigen::VectorXd b(2);
  b << 0, 1;
  CHECK(channel_zeros(a, b, 0).empty());
  const auto zeros = channel_zeros(a, b, 1);
  REQUIRE(zeros.size() == 1);
  CHECK(std::abs(zeros[0]) < 1e-12);
  // A mode the output cannot see appears as an invariant (decoupling) zero on top of its pole:
  // x1' = -x1 + u, x2' = -2 x2 + u, y = x1 gives 1/(s + 1) and the invariant zero -2.
  Eigen::MatrixXd diagonal(2, 2);
  diagonal << -1, 0, 0, -2;
  Eigen::VectorXd ones(2);
  ones << 1, 1;
  const auto decoupling = channel_zeros(diagonal, ones, 0);
  REQUIRE(decoupling.size() == 1);
  CHECK(decoupling[0].real() == Approx(-2.0));
  // An input that does not act (a rudder the aircraft lacks, b = 0) has no transfer function:
  // no zeros, rather than the noise of a pencil that is singular for every s.
  CHECK(channel_zeros(a, Eigen::VectorXd::Zero(2), 0).empty());
  CHECK(channel_zeros(a, Eigen::VectorXd::Zero(2), 1).empty());
}

TEST_CASE("Step response by exact discretisation matches the analytic first-order answer",
          "[dynamics]") {
  Eigen::MatrixXd a(1, 1);
  a << -2.0;
  Eigen::MatrixXd b(1, 1);
  b << 4.0;
  const auto x = simulate(a, b, {0, 1.0, -1.0}, 0.1, 20);
  // x(t) = 2 (1 - e^-2t) for a unit step; exact at every sample with a zero-order hold.
  CHECK(x(10, 0) == Approx(2.0 * (1.0 - std::exp(-2.0))).epsilon(1e-12));
  CHECK(x(20, 0) == Approx(2.0 * (1.0 - std::exp(-4.0))).epsilon(1e-12));
  // A pulse of 0.5 s: after it the state decays from its value at 0.5 s.
  const auto p = simulate(a, b, {0, 1.0, 0.5}, 0.1, 20);
  CHECK(p(10, 0) == Approx(2.0 * (1.0 - std::exp(-1.0)) * std::exp(-1.0)).epsilon(1e-12));
}

TEST_CASE("Responses are written in physical units when asked for", "[dynamics]") {
  auto input = wigeon_input();
  input["responses"] = {{"dt_s", 0.1}, {"duration_s", 10.0}};
  const Evaluated e = evaluate(input);
  REQUIRE(e.vector("dynamics.response.time_s").size() == 101);
  CHECK(e.vector("dynamics.response.elevator_step.V_m_s")[0] == Approx(72.18676));
  // Fig 17: a nose-down (negative) step elevator input pitches the nose up in this sign convention
  // (C_m_de < 0): theta rises.
  CHECK(e.vector("dynamics.response.elevator_step.theta_rad")[100] > 0.0);
  CHECK(e.vector("dynamics.response.rudder_pulse.r_rad_s").size() == 101);
  // Without dt_s and duration_s: the component's one set of defaults, 0.1 s for 60 s.
  input["responses"] = nlohmann::json::object();
  const Evaluated defaults = evaluate(input);  // alive while `time` views its values
  const auto time = defaults.vector("dynamics.response.time_s");
  REQUIRE(time.size() == 601);
  CHECK(time[600] == Approx(60.0).epsilon(1e-12));
  // The one limit: 10^5 steps.
  input["responses"] = {{"dt_s", 1e-4}, {"duration_s", 10.0 + 1e-3}};
  CHECK_THAT(error_of(input), Catch::Contains("/responses") && Catch::Contains("100000 steps"));
}

TEST_CASE("Bad dynamics input names the key", "[dynamics][bad_input]") {
  auto input = wigeon_input();
  input["muc"] = 0.0;
  CHECK_THAT(error_of(input), Catch::Contains("/muc") && Catch::Contains("(0, inf)"));
  input = wigeon_input();
  input["KX2"] = 0.01;
  input["KZ2"] = 0.01;
  input["KXZ"] = 0.01;  // KX2 KZ2 = KXZ^2: the asymmetric C1 is singular
  CHECK_THROWS_AS(evaluate(input), AnalysisError);
  CHECK_THROWS_WITH(evaluate(input), Catch::Contains("asymmetric C1 matrix (Eq 70) is singular"));
  input = wigeon_input();
  input["Cma"] = "NaN";
  CHECK_THAT(error_of(input), Catch::Contains("/Cma") && Catch::Contains("not a finite number"));
  input = wigeon_input();
  input["Cmqq"] = 1.0;
  CHECK_THAT(error_of(input), Catch::Contains("unknown key \"Cmqq\"; did you mean \"Cmq\"?"));
  input = wigeon_input();
  input.erase("span_m");
  CHECK_THAT(error_of(input), Catch::Contains("/span_m: missing required key"));
}

TEST_CASE("tandem eval cruise_dynamics prints the component's outputs", "[dynamics][cli]") {
  const auto run = tandem::testing::run_tandem(
      "eval cruise_dynamics " + tandem::testing::source_path("configs/eval/cruise_dynamics.json"));
  REQUIRE(run.exit_code == 0);
  const auto json = nlohmann::json::parse(run.out);
  CHECK(json["status"] == "evaluated");
  CHECK(json["outputs"]["dynamics.symmetric_eigenvalues_re_per_s"].size() == 4);
  CHECK(json["outputs"]["dynamics.asymmetric_eigenvalues_im_per_s"].size() == 4);
  CHECK(json["outputs"]["dynamics.zeros.rudder.r.count"].get<double>() >= 1.0);
  CHECK(json["constraints"].size() == 3);
  const auto bad = tandem::testing::run_tandem("eval cruise_dynamics " +
                                               tandem::testing::write_temp(R"({"muc": -1})"));
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("/muc"));
}

TEST_CASE("The cruise_dynamics component gives the handling constraints", "[dynamics]") {
  const auto problem =
      assemble_single(discipline(), ConfigDocument::from_json(wigeon_input(), "test"));
  auto values = problem.start;
  problem.model->run(values);
  const auto value = [&](const char* name) { return values[problem.model->variable(name).start]; };
  CHECK(value("dynamics.spiral_eigenvalue_per_s") == Approx(0.0125).epsilon(0.006));
  CHECK(value("dynamics.dutch_roll_damping") == Approx(0.00699 / 0.97).epsilon(0.06));
  CHECK(value("dynamics.roll_eigenvalue_per_s") == Approx(-2.52).epsilon(0.006));
  const auto constraints = problem.model->evaluate_constraints(values);
  REQUIRE(constraints.size() == 3);
  for (const auto& c : constraints) CHECK(c.holds);
  // Spiral time to double ln 2 / 0.01253 = 55 s against the default minimum of 20 s.
  CHECK(constraints[1].margin == Approx(std::log(2.0) / 20.0 - 0.01253).epsilon(0.01));
}

TEST_CASE("Responses of Fig 17-19 as outputs of a converge run", "[dynamics]") {
  auto input = wigeon_input();
  input["responses"] = {{"dt_s", 0.5}, {"duration_s", 10.0}};
  const auto problem = assemble_single(discipline(), ConfigDocument::from_json(input, "test"));
  auto values = problem.start;
  problem.model->run(values);
  const auto& time = problem.model->variable("dynamics.response.time_s");
  REQUIRE(time.spec.size == 21);
  CHECK(values[time.start + 20] == Approx(10.0));
  // The simulation of response.hpp in physical units: theta as it is, r scaled by 2 V0 / b.
  const OpenLoop o = open_loop(input);
  const auto sym = symmetric_state_space(o.s, o.r);
  const auto asym = asymmetric_state_space(o.a, o.r);
  const Eigen::MatrixXd step = simulate(sym.A, sym.B, {0, -0.005, -1.0}, 0.5, 20);
  const Eigen::MatrixXd pulse = simulate(asym.A, asym.B, {1, 0.025, 1.0}, 0.5, 20);
  const auto& theta = problem.model->variable("dynamics.response.elevator_step.theta_rad");
  CHECK(values[theta.start + 20] == Approx(step(20, 2)).epsilon(1e-12));
  const auto& r = problem.model->variable("dynamics.response.rudder_pulse.r_rad_s");
  CHECK(r.spec.unit == "rad/s");
  CHECK(values[r.start + 4] == Approx(pulse(4, 3) * 2.0 * o.r.V0_m_s / o.r.span_m).epsilon(1e-12));
}

TEST_CASE("Zeros of every input-state channel as outputs (Fig 16)", "[dynamics]") {
  const auto problem =
      assemble_single(discipline(), ConfigDocument::from_json(wigeon_input(), "test"));
  auto values = problem.start;
  problem.model->run(values);
  const auto zeros = [&](const std::string& channel) {
    const auto& re = problem.model->variable("dynamics.zeros." + channel + ".re_per_s");
    const auto& im = problem.model->variable("dynamics.zeros." + channel + ".im_per_s");
    const auto count =
        values[problem.model->variable("dynamics.zeros." + channel + ".count").start];
    REQUIRE(re.spec.size == 3);
    std::vector<std::complex<double>> list;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::complex<double> z(values[re.start + k], values[im.start + k]);
      if (static_cast<double>(k) < count)
        list.push_back(z);
      else
        CHECK(z == std::complex<double>(0.0, 0.0));  // slots past the count hold 0
    }
    return list;
  };
  // Each zero makes its transfer function e_j' (sI - A)^-1 b_i vanish (Table 5 derivatives).
  const auto check_zeros_of = [&](const StateSpace& ss, Eigen::Index input, Eigen::Index state,
                                  const std::vector<std::complex<double>>& list) {
    const auto gain = [&](std::complex<double> s) {
      const Eigen::Matrix4cd m =
          s * Eigen::Matrix4cd::Identity() - ss.A.cast<std::complex<double>>();
      const Eigen::Vector4cd x =
          m.partialPivLu().solve(ss.B.col(input).cast<std::complex<double>>());
      return std::abs(x(state));
    };
    const double scale = gain({0.0, 0.5});
    for (const auto& z : list) CHECK(gain(z) < 1e-8 * scale);
  };
  const OpenLoop o = open_loop(wigeon_input());
  const auto sym = symmetric_state_space(o.s, o.r);
  const auto asym = asymmetric_state_space(o.a, o.r);
  // The A-only function (for Eq 65 along the Fig 15 boundaries) is the same matrix.
  CHECK(asymmetric_system_matrix(o.a, o.r).isApprox(asym.A, 1e-15));
  // Elevator -> V: C_X_de = 0 makes the channel of relative degree 2; the rounding of its
  // infinite zeros (near +-3e8 1/s) is dropped, one finite zero stays.
  const auto speed = zeros("elevator.V");
  REQUIRE(speed.size() == 1);
  check_zeros_of(sym, 0, 0, speed);
  const auto theta = zeros("elevator.theta");
  REQUIRE(theta.size() == 2);
  check_zeros_of(sym, 0, 2, theta);
  // q = theta': the zeros of theta and one at the origin.
  const auto q = zeros("elevator.q");
  REQUIRE(q.size() == 3);
  CHECK(std::abs(q[2]) < 1e-9);
  // Aileron -> phi: the complex pair near the Dutch roll of a conventional aircraft.
  const auto phi = zeros("aileron.phi");
  REQUIRE(phi.size() == 2);
  CHECK(phi[0].imag() == Approx(-phi[1].imag()));
  CHECK(std::abs(phi[0].imag()) > 0.5);
  check_zeros_of(asym, 0, 1, phi);
  const auto rudder_r = zeros("rudder.r");
  check_zeros_of(asym, 1, 3, rudder_r);
}
