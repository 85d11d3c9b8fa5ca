// Cruise flight control (paper III.F, Fig 20-25): margins, realisations, frequency responses,
// loops, step figures and integral action on known systems. The tuned Wigeon, the component and
// `tandem eval` are in test_cruise_control_wigeon.cpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <random>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/problem.hpp"
#include "core/registry.hpp"
#include "disciplines/common/derivative_keys.hpp"
#include "disciplines/control/analysis.hpp"
#include "disciplines/control/control_component.hpp"
#include "disciplines/control/design.hpp"
#include "disciplines/control/linear_system.hpp"
#include "disciplines/control/loops.hpp"
#include "disciplines/control/margins.hpp"
#include "disciplines/control/tuning.hpp"
#include "disciplines/dynamics/dynamics_component.hpp"
#include "disciplines/dynamics/state_space.hpp"
#include "disciplines/dynamics/zeros.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/run_cli.hpp"

using namespace tandem;
using namespace tandem::control;
using Complex = std::complex<double>;

namespace {

Complex poly(const std::vector<double>& c, Complex s) {
  Complex v = 0.0;
  for (double a : c) v = v * s + a;
  return v;
}

// A toy symmetric plant: u' = -u, alpha' = -alpha, theta' = q, q' = b elevon.
Plant double_integrator(double b) {
  Plant p{Eigen::Matrix4d::Zero(), Eigen::MatrixXd::Zero(4, 1)};
  p.A(0, 0) = -1.0;
  p.A(1, 1) = -1.0;
  p.A(2, 3) = 1.0;
  p.B(3, 0) = b;
  return p;
}

// A random system with poles in the left half-plane, entries uniform in [-1, 1].
LinearSystem random_stable(Eigen::Index states, Eigen::Index inputs, Eigen::Index outputs) {
  std::mt19937 generator(20220117);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const auto random = [&](Eigen::Index rows, Eigen::Index cols) {
    return Eigen::MatrixXd(
        Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return uniform(generator); }));
  };
  LinearSystem system{random(states, states), random(states, inputs), random(outputs, states),
                      random(outputs, inputs)};
  system.A.diagonal().array() -= max_real_part(poles(system.A)) + 0.5;
  return system;
}

// G(j omega) of every channel by a dense LU of j omega I - A, as a reference.
Eigen::MatrixXcd dense_response(const LinearSystem& system, double omega_rad_s) {
  Eigen::MatrixXcd resolvent = -system.A.cast<Complex>();
  resolvent.diagonal().array() += Complex(0.0, omega_rad_s);
  return system.C.cast<Complex>() * resolvent.partialPivLu().solve(system.B.cast<Complex>()) +
         system.D.cast<Complex>();
}

// Every channel of `system` by FrequencyResponse against the dense LU, to `relative`.
void check_against_dense(const LinearSystem& system, double relative) {
  FrequencyResponse response(system);
  for (double w : {1e-3, 0.05, 0.7, 1.0, 3.0, 40.0, 1e3}) {
    const Eigen::MatrixXcd expected = dense_response(system, w);
    for (Eigen::Index out = 0; out < expected.rows(); ++out) {
      for (Eigen::Index in = 0; in < expected.cols(); ++in) {
        INFO("omega " << w << " rad/s, input " << in << ", output " << out);
        CHECK(std::abs(response(w, in, out) - expected(out, in)) <=
              relative * std::abs(expected(out, in)));
      }
    }
  }
}

Complex determinant(const Eigen::MatrixXd& a, Complex s) {
  Eigen::MatrixXcd m = -a.cast<Complex>();
  m.diagonal().array() += s;
  return m.determinant();
}

}  // namespace

TEST_CASE("Margins of the MATLAB documentation cases", "[control][margins]") {
  // MATLAB `margin` documentation (and python-control): 25/(s^3 + 10 s^2 + 10 s + 10) has
  // GM 3.6 at 3.16228 rad/s (= sqrt 10), PM 29.1104 deg at 1.78444 rad/s. Tolerance 1e-5: the
  // published values have 6 digits; bisection converges to rounding.
  const auto a = stability_margins(transfer_function({25.0}, {1.0, 10.0, 10.0, 10.0}));
  CHECK(a.gain_margin == Approx(3.6).epsilon(1e-9));
  CHECK(a.gain_margin_db == Approx(20.0 * std::log10(3.6)).epsilon(1e-9));
  CHECK(a.phase_crossover_rad_s == Approx(std::sqrt(10.0)).epsilon(1e-9));
  CHECK(a.phase_margin_deg == Approx(29.1104).epsilon(1e-5));
  CHECK(a.gain_crossover_rad_s == Approx(1.78444).epsilon(1e-5));
  // 1/(s^3 + 2 s^2 + s): GM 2 (6.0206 dB) at 1 rad/s, PM 21.3864 deg at 0.682328 rad/s.
  const auto b = stability_margins(transfer_function({1.0}, {1.0, 2.0, 1.0, 0.0}));
  CHECK(b.gain_margin == Approx(2.0).epsilon(1e-9));
  CHECK(b.gain_margin_db == Approx(6.0206).epsilon(1e-5));
  CHECK(b.phase_crossover_rad_s == Approx(1.0).epsilon(1e-9));
  CHECK(b.phase_margin_deg == Approx(21.3864).epsilon(1e-5));
  CHECK(b.gain_crossover_rad_s == Approx(0.682328).epsilon(1e-5));
}

TEST_CASE("No crossover gives infinite margins", "[control][margins]") {
  // 0.5/(s + 1): |L| < 1 everywhere and the phase never reaches -180 deg.
  const auto m = stability_margins(transfer_function({0.5}, {1.0, 1.0}));
  CHECK(std::isinf(m.gain_margin));
  CHECK(std::isinf(m.gain_margin_db));
  CHECK(std::isinf(m.phase_margin_deg));
  CHECK(std::isnan(m.phase_crossover_rad_s));
  CHECK(std::isnan(m.gain_crossover_rad_s));
  // 2/(s + 1): a gain crossover at sqrt(3) rad/s with PM 180 - 60 = 120 deg, still no phase
  // crossover.
  const auto g = stability_margins(transfer_function({2.0}, {1.0, 1.0}));
  CHECK(std::isinf(g.gain_margin));
  CHECK(g.gain_crossover_rad_s == Approx(std::sqrt(3.0)).epsilon(1e-9));
  CHECK(g.phase_margin_deg == Approx(120.0).epsilon(1e-9));
}

TEST_CASE("Phase margins wrap into -180 to 180 deg", "[control][margins]") {
  CHECK(wrap_degrees(180.0) == Approx(-180.0));
  CHECK(wrap_degrees(-180.0) == Approx(-180.0));
  CHECK(wrap_degrees(190.0) == Approx(-170.0));
  CHECK(wrap_degrees(-190.0) == Approx(170.0));
  CHECK(wrap_degrees(725.0) == Approx(5.0));
  // An unstable loop: 2/(s - 1) closes to 2/(s + 1); its phase margin at |L| = 1 (w = sqrt 3)
  // is 180 + (-180 + 60) = 60 deg; with K = 0.5 no crossover remains.
  const auto u = stability_margins(transfer_function({2.0}, {1.0, -1.0}));
  CHECK(u.phase_margin_deg == Approx(60.0).epsilon(1e-9));
}

TEST_CASE("Transfer-function realisation reproduces num/den", "[control]") {
  const std::vector<double> num = {2.0, -3.0, 1.5}, den = {2.0, 1.0, 4.0, 0.5};
  const auto sys = transfer_function(num, den);
  for (double w : {0.01, 0.3, 1.0, 7.0}) {
    const Complex s(0.0, w);
    const Complex expected = poly(num, s) / poly(den, s);
    CHECK(std::abs(frequency_response(sys, w) - expected) <= 1e-12 * std::abs(expected));
  }
  // Proper (equal degrees): the direct term.
  const auto proper = transfer_function({3.0, 1.0}, {1.0, 2.0});
  CHECK(proper.D(0, 0) == Approx(3.0));
  CHECK(std::abs(frequency_response(proper, 2.0) -
                 Complex(1.0 + 6.0 * Complex(0, 1)) / Complex(2.0, 2.0)) < 1e-12);
}

TEST_CASE("The Hessenberg frequency response equals the dense solve", "[control]") {
  // Random, stable, 8 states, 2 inputs, 2 outputs.
  const LinearSystem random = random_stable(8, 2, 2);
  check_against_dense(random, 1e-12);
  // The same system in badly scaled coordinates x' = S^-1 x, S = diag(10^-7, 10^-5 ... 10^7): the
  // same G(j omega), through the balancing's large scale factors.
  Eigen::VectorXd scale(8);
  for (Eigen::Index i = 0; i < 8; ++i) {
    scale(i) = std::pow(10.0, 2.0 * static_cast<double>(i) - 7.0);
  }
  const LinearSystem scaled{scale.cwiseInverse().asDiagonal() * random.A * scale.asDiagonal(),
                            scale.cwiseInverse().asDiagonal() * random.B,
                            random.C * scale.asDiagonal(), random.D};
  FrequencyResponse scaled_response(scaled);
  for (double w : {1e-3, 0.7, 40.0}) {
    const Eigen::MatrixXcd expected = dense_response(random, w);
    CHECK(std::abs(scaled_response(w, 1, 0) - expected(0, 1)) <= 1e-12 * std::abs(expected(0, 1)));
  }
  // Integrators: 1/(s^3 + 2 s^2 + s) (a pole at 0) and the pitch loop broken at the elevon
  // (three poles at 0, type 3).
  check_against_dense(transfer_function({1.0}, {1.0, 2.0, 1.0, 0.0}), 1e-12);
  check_against_dense(broken_loop(pitch_loop(double_integrator(2.0), {0.8, 0.3}, 0.15), 0), 1e-12);
  // A proper rational transfer function (a direct term), and the static and first-order ones
  // (no Hessenberg reduction below two states).
  check_against_dense(transfer_function({3.0, 1.0, 0.5, 2.0}, {1.0, 4.0, 6.0, 4.0, 1.0}), 1e-12);
  check_against_dense(transfer_function({2.0}, {1.0, 1.0}), 1e-12);
  CHECK(FrequencyResponse(transfer_function({3.0}, {2.0}))(1.0) == Complex(1.5, 0.0));
}

TEST_CASE("The pitch loop matches the loop closed by hand", "[control][loops]") {
  // theta/elevon = b/s^2, actuator 1/(tau s + 1), PI kp + ki/s. By hand:
  // L = b (kp s + ki) / (s^3 (tau s + 1)), T = b (kp s + ki) / (tau s^4 + s^3 + b kp s + b ki),
  // det(sI - A_cl) = (s + 1)^2 (s^4 + s^3/tau + b kp s/tau + b ki/tau) (u and alpha decoupled).
  const double b = 2.0, tau = 0.15, kp = 0.8, ki = 0.3;
  const auto loop = pitch_loop(double_integrator(b), {kp, ki}, tau);
  const auto closed = closed_loop(loop);
  const auto broken = broken_loop(loop, 0);
  for (const Complex s : {Complex(0.7, 0.0), Complex(2.0, 1.0), Complex(-0.3, 4.0)}) {
    const Complex det =
        (s + 1.0) * (s + 1.0) * (s * s * s * s + s * s * s / tau + b * kp * s / tau + b * ki / tau);
    CHECK(std::abs(determinant(closed.A, s) - det) <= 1e-10 * std::abs(det));
  }
  for (double w : {0.05, 0.5, 3.0}) {
    const Complex s(0.0, w);
    const Complex l = b * (kp * s + ki) / (s * s * s * (tau * s + 1.0));
    const Complex t = b * (kp * s + ki) / (tau * s * s * s * s + s * s * s + b * kp * s + b * ki);
    CHECK(std::abs(frequency_response(broken, w) - l) <= 1e-10 * std::abs(l));
    CHECK(std::abs(frequency_response(closed, w, 0, kPitchTheta) - t) <= 1e-10 * std::abs(t));
  }
  // Without integral gain the integrator is left out (no decoupled pole at 0).
  CHECK(pitch_loop(double_integrator(b), {kp, 0.0}, tau).A.rows() == 5);
}

TEST_CASE("The heading loop follows How's structure", "[control][loops]") {
  // A toy lateral plant: phi' = p, p' = a aileron, r' = -r + c rudder, beta' = -beta.
  Plant p{Eigen::Matrix4d::Zero(), Eigen::MatrixXd::Zero(4, 2)};
  p.A(0, 0) = -1.0;
  p.A(1, 2) = 1.0;
  p.A(3, 3) = -1.0;
  p.B(2, 0) = 3.0;
  p.B(3, 1) = 2.0;
  const HeadingGains g{0.5, 1.2, 0.2, 0.7, 0.4};
  const HeadingActuators act{0.15, 3.33, 2.0};
  const auto loop = heading_loop(p, g, act);
  REQUIRE(loop.A.rows() == 9);
  // Aileron command: k_p (kp_bank (k_heading (psi_t - psi) - phi) + ki_bank xi - p).
  CHECK(loop.D_reference(0, 0) == Approx(0.7 * 1.2 * 0.5));
  CHECK(loop.C_command(0, kHeadingPsi) == Approx(-0.7 * 1.2 * 0.5));
  CHECK(loop.C_command(0, 1) == Approx(-0.7 * 1.2));
  CHECK(loop.C_command(0, 2) == Approx(-0.7));
  CHECK(loop.C_command(0, 7) == Approx(0.7 * 0.2));
  // Yaw damper through the washout: rudder/r = -k tau s/(tau s + 1) with the loop open.
  const Complex s(0.0, 0.8);
  const Complex washout = 2.0 * s / (2.0 * s + 1.0);
  // r/rudder_cmd = 3.33/(s + 3.33) * 2/(s + 1); broken at the rudder, L = -cmd/v.
  const Complex expected = 0.4 * washout * 3.33 / (s + 3.33) * 2.0 / (s + 1.0);
  CHECK(std::abs(frequency_response(broken_loop(loop, 1), 0.8) - expected) <=
        1e-10 * std::abs(expected));
  // Type 1 in psi: a stable loop follows the heading command without error (with the bank
  // turning the aircraft, r' = -r + 0.3 phi + 2 rudder).
  p.A(3, 1) = 0.3;
  const auto closed = closed_loop(heading_loop(p, g, act));
  REQUIRE(max_real_part(poles(closed.A)) < 0.0);
  const Eigen::VectorXd steady = -closed.A.partialPivLu().solve(closed.B.col(0));
  CHECK(steady(kHeadingPsi) == Approx(1.0).epsilon(1e-10));
}

TEST_CASE("Step-response figures of known responses", "[control][step]") {
  // First order 1 - e^-t: rise ln 9 s, settling ln 50 s, no overshoot, ITAE = int t e^-t = 1
  // (to e^-30 over 30 s). dt 1e-3: linear interpolation errors below 1e-6.
  const double dt = 1e-3;
  const int n = 30001;
  Eigen::VectorXd first(n), second(n);
  const double zeta = 0.5, wn = 2.0, wd = wn * std::sqrt(1.0 - zeta * zeta);
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    first(k) = 0.2 * (1.0 - std::exp(-t));
    second(k) =
        1.0 - std::exp(-zeta * wn * t) *
                  (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
  }
  const auto f = step_metrics(first, dt, 0.2);
  CHECK(f.rise_time_s == Approx(std::log(9.0)).epsilon(1e-5));
  CHECK(f.settling_time_s == Approx(std::log(50.0)).epsilon(1e-5));
  CHECK(f.overshoot_percent == 0.0);
  CHECK(f.itae_s2 == Approx(1.0).epsilon(1e-5));
  CHECK(f.settled);
  // Second order, zeta 0.5: overshoot exp(-pi zeta / sqrt(1 - zeta^2)) = 16.303 %.
  const auto s = step_metrics(second, dt, 1.0);
  CHECK(s.overshoot_percent ==
        Approx(100.0 * std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta))).epsilon(1e-5));
  // A response that never reaches 90 % reports the simulated time and is not settled.
  const auto slow = step_metrics(first.head(1001), dt, 0.2);
  CHECK(slow.rise_time_s == Approx(1.0));
  CHECK_FALSE(slow.settled);
  CHECK(slow.settling_time_s == Approx(1.0));
}

TEST_CASE("Disturbance residual of known error histories", "[control][disturbance]") {
  // e^-t sampled every 0.01 s for 5 s: the largest |error| from 1 s on is e^-1 of the peak 1.
  Eigen::VectorXd decay(501);
  for (Eigen::Index k = 0; k < decay.size(); ++k)
    decay(k) = std::exp(-0.01 * static_cast<double>(k));
  CHECK(disturbance_residual(decay, 0.01, 1.0) == Approx(std::exp(-1.0)).epsilon(1e-12));
  // A steady offset (proportional action only) keeps all of it; no error, none; a rejection time
  // past the record cannot be shown met.
  CHECK(disturbance_residual(Eigen::VectorXd::Constant(11, -0.2), 0.1, 0.5) == 1.0);
  CHECK(disturbance_residual(Eigen::VectorXd::Zero(11), 0.1, 0.5) == 0.0);
  CHECK(disturbance_residual(decay, 0.01, 6.0) == 1.0);
}

TEST_CASE("Integral action trims out a constant moment; proportional action cannot",
          "[control][disturbance]") {
  // theta/elevon = 2/(s (s + 2)) (a pitch-damped double integrator: P alone on 2/s^2 behind the
  // 0.15 s actuator is unstable) and a unit step at the elevon command. With kp alone theta
  // settles at -1/kp (a steady offset), so the residual after 15 s is about 1; with ki the
  // integrator cancels the moment and the error decays.
  Plant plant = double_integrator(2.0);
  plant.A(3, 3) = -2.0;
  const StepSettings step{.amplitude_rad = 0.1, .dt_s = 0.01, .duration_s = 20.0};
  const DisturbanceTest test{.channel = 0, .rejection_time_s = 15.0};
  const auto residual = [&](double kp, double ki) {
    return analyse_loop(pitch_loop(plant, {kp, ki}, 0.15), kPitchTheta, step, {}, true, &test)
        .disturbance_residual;
  };
  CHECK(residual(0.8, 0.0) > 0.95);
  CHECK(residual(0.8, 0.3) < 0.05);
  CHECK(residual(0.8, 0.3) < residual(0.8, 0.05));
  // The requirement enters the tuning cost and the unmet list.
  LoopReport report =
      analyse_loop(pitch_loop(plant, {0.8, 0.0}, 0.15), kPitchTheta, step, {}, false, &test);
  Requirements requirements{.min_gain_margin_db = 0.0,
                            .min_phase_margin_deg = 0.0,
                            .max_overshoot_percent = 100.0,
                            .min_damping = -1.0,
                            .max_disturbance_residual = 0.3};
  const auto unmet = unmet_requirements(report, requirements);
  REQUIRE(unmet.size() == 1);
  CHECK_THAT(unmet[0], Catch::Contains("disturbance residual") &&
                           Catch::Contains("too little integral action"));
  CHECK(tuning_cost(report, requirements) >
        report.step.itae_s2 + 1e3 * (report.disturbance_residual - 0.3) * 0.999);
}
