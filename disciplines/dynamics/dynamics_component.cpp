#include "disciplines/dynamics/dynamics_component.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "disciplines/common/derivative_keys.hpp"
#include "disciplines/dynamics/modes.hpp"
#include "disciplines/dynamics/response.hpp"
#include "disciplines/dynamics/stability_conditions.hpp"
#include "disciplines/dynamics/state_space.hpp"
#include "disciplines/dynamics/zeros.hpp"

namespace tandem::dynamics {

namespace {

constexpr DisciplineDeclaration kDiscipline{
    .name = "cruise_dynamics",
    .description = "open-loop cruise eigenmotions, zeros and responses (paper III.E)",
    .variable_prefix = "dynamics.",
    .run_position = 130,
    .post_convergence = true};

// Zeros of input -> state (Fig 16): the channel's invariant zeros without the rounding of its
// infinite ones. A zero beyond 1e4 times the fastest pole (and 1 1/s) is such a rounding: the
// symmetric u channel (C_X_de = 0, relative degree 2) gives a pair near +-3e8 1/s.
std::vector<std::complex<double>> open_loop_zeros(const StateSpace& ss,
                                                  const std::vector<std::complex<double>>& poles,
                                                  std::size_t input, std::size_t state) {
  constexpr double kFarFactor = 1e4;
  double fastest = 1.0;
  for (const auto& p : poles) fastest = std::max(fastest, std::abs(p));
  std::vector<std::complex<double>> zeros;
  for (const auto& z : channel_zeros(ss.A, ss.B.col(static_cast<Eigen::Index>(input)), state)) {
    if (std::abs(z) <= kFarFactor * fastest) zeros.push_back(z);
  }
  return zeros;
}

// One state of a response in physical units: speed in m/s, angles in rad, rates in rad/s.
double physical_state(const Eigen::MatrixXd& x, Eigen::Index k, Eigen::Index state, Motion motion,
                      const ReferenceQuantities& r) {
  if (motion == Motion::symmetric) {
    if (state == 0) return r.V0_m_s * (1.0 + x(k, 0));
    if (state == 3) return x(k, 3) * r.V0_m_s / r.chord_m;
    return x(k, state);
  }
  if (state >= 2) return x(k, state) * 2.0 * r.V0_m_s / r.span_m;
  return x(k, state);
}

const char* const kSymmetricColumns[] = {"V_m_s", "alpha_rad", "theta_rad", "q_rad_s"};
const char* const kAsymmetricColumns[] = {"beta_rad", "phi_rad", "p_rad_s", "r_rad_s"};

// The input -> state channels whose zeros are outputs (Fig 16), in the order of B's columns
// (Eq 69, 72) and of the states; a state's zeros do not depend on its scaling (u/V0 or V).
struct Channel {
  Motion motion;
  std::size_t input;
  const char* input_name;
  std::size_t state;
  const char* state_name;
};
constexpr std::array<Channel, 12> kZeroChannels = {{{Motion::symmetric, 0, "elevator", 0, "V"},
                                                    {Motion::symmetric, 0, "elevator", 1, "alpha"},
                                                    {Motion::symmetric, 0, "elevator", 2, "theta"},
                                                    {Motion::symmetric, 0, "elevator", 3, "q"},
                                                    {Motion::asymmetric, 0, "aileron", 0, "beta"},
                                                    {Motion::asymmetric, 0, "aileron", 1, "phi"},
                                                    {Motion::asymmetric, 0, "aileron", 2, "p"},
                                                    {Motion::asymmetric, 0, "aileron", 3, "r"},
                                                    {Motion::asymmetric, 1, "rudder", 0, "beta"},
                                                    {Motion::asymmetric, 1, "rudder", 1, "phi"},
                                                    {Motion::asymmetric, 1, "rudder", 2, "p"},
                                                    {Motion::asymmetric, 1, "rudder", 3, "r"}}};
// The longest response a section may ask for (each sample is an output of every state).
constexpr std::size_t kMaxResponseSteps = 100000;
// A strictly proper channel of a 4-state system has at most 3 finite zeros.
constexpr std::size_t kMaxZeros = 3;

class DynamicsComponent final : public Component {
 public:
  explicit DynamicsComponent(const ConfigNode& section) : Component(kDiscipline) {
    if (const auto responses = section.optional_object("responses")) declare_responses(*responses);
    for (const auto& k : kSymmetricKeys) motion_.symmetric.push_back(derivative(k.key));
    for (const auto& k : kAsymmetricKeys) motion_.asymmetric.push_back(derivative(k.key));
    for (const auto& k : kReferenceKeys) {
      motion_.reference.push_back(parameter(k.key, k.unit, k.description, k.bounds));
    }
    min_spiral_double_ =
        parameter("min_spiral_time_to_double_s", "s",
                  "shortest acceptable time to double of an unstable spiral", positive(), 20.0);
    min_dutch_damping_ =
        parameter("min_dutch_roll_damping", "-", "smallest acceptable Dutch-roll damping ratio",
                  closed(-1.0, 1.0), 0.0);
    const auto out = [&](const char* name, const char* unit, const char* description, bool key,
                         std::size_t size = 1) {
      return add_output(
          {.name = name, .unit = unit, .description = description, .size = size, .key = key});
    };
    sym_re_ =
        out("dynamics.symmetric_eigenvalues_re_per_s", "1/s", "real parts, symmetric", false, 4);
    sym_im_ = out("dynamics.symmetric_eigenvalues_im_per_s", "1/s", "imaginary parts, symmetric",
                  false, 4);
    asym_re_ =
        out("dynamics.asymmetric_eigenvalues_re_per_s", "1/s", "real parts, asymmetric", false, 4);
    asym_im_ = out("dynamics.asymmetric_eigenvalues_im_per_s", "1/s", "imaginary parts, asymmetric",
                   false, 4);
    dutch_damping_ = out("dynamics.dutch_roll_damping", "-", "Dutch-roll damping ratio", true);
    dutch_frequency_ =
        out("dynamics.dutch_roll_frequency_rad_s", "rad/s", "Dutch-roll natural frequency", true);
    spiral_ =
        out("dynamics.spiral_eigenvalue_per_s", "1/s", "spiral eigenvalue (> 0 unstable)", true);
    roll_ = out("dynamics.roll_eigenvalue_per_s", "1/s", "aperiodic roll eigenvalue", true);
    worst_ = out("dynamics.max_real_part_excluding_spiral_per_s", "1/s",
                 "largest real part of every mode but the spiral", true);
    spiral_limit_ = out("dynamics.spiral_eigenvalue_limit_per_s", "1/s",
                        "ln 2 / min_spiral_time_to_double_s", false);
    declare_zeros();
    declare_polynomial_conditions();
    const bool polynomial =
        section.choice("constraint_form", {"eigenvalues", "characteristic_polynomial"},
                       "eigenvalues") == "characteristic_polynomial";
    // The Routh discriminant says whether the Dutch roll converges, not how well: a positive
    // minimum damping keeps the eigenvalue constraint.
    const bool damping_minimum =
        !polynomial || (section.has("min_dutch_roll_damping") &&
                        section.number("min_dutch_roll_damping", "-", closed(-1.0, 1.0)) != 0.0);
    if (polynomial) {
      declare_polynomial_constraints();
    } else {
      add_constraint({.name = "dynamics.modes_stable_but_spiral",
                      .variable = "dynamics.max_real_part_excluding_spiral_per_s",
                      .description = "every eigenmotion but the spiral is stable",
                      .upper = limit(0.0)});
    }
    add_constraint({.name = "dynamics.spiral_slow",
                    .variable = "dynamics.spiral_eigenvalue_per_s",
                    .description = "an unstable spiral doubles no faster than the minimum time",
                    .upper = limit("dynamics.spiral_eigenvalue_limit_per_s")});
    if (damping_minimum) {
      add_constraint({.name = "dynamics.dutch_roll_damping_minimum",
                      .variable = "dynamics.dutch_roll_damping",
                      .description = "Dutch-roll damping at least the minimum",
                      .lower = limit("dynamics.min_dutch_roll_damping")});
    }
  }

 private:
  // The smooth stability margins of the characteristic polynomials (stability_conditions.hpp):
  // outputs in both constraint forms, constraints in `characteristic_polynomial`.
  void declare_polynomial_conditions() {
    const auto out = [&](const char* name, const char* description) {
      return add_output({.name = name, .unit = "-", .description = description});
    };
    sym_hurwitz_ = out("dynamics.symmetric_hurwitz_ratio",
                       "Delta_3 / |a3 a2 a1| of the symmetric polynomial (Lienard-Chipart)");
    sym_constant_ =
        out("dynamics.symmetric_constant_ratio", "a0 / a2^2 of the symmetric polynomial");
    sym_square_ = out("dynamics.symmetric_square_coefficient", "a2 (c/V0)^2, symmetric");
    sym_cubic_ = out("dynamics.symmetric_cubic_coefficient", "a3 c/V0, symmetric");
    asym_routh_ = out("dynamics.asymmetric_routh_ratio",
                      "Routh's discriminant over |B C D| of the asymmetric polynomial (Eq 65)");
    asym_roll_ = out("dynamics.asymmetric_roll_coefficient", "B b/V0 / A, asymmetric (roll)");
  }

  void declare_polynomial_constraints() {
    const auto positive_margin = [&](const char* name, const char* variable,
                                     const char* description) {
      add_constraint(
          {.name = name, .variable = variable, .description = description, .lower = limit(0.0)});
    };
    positive_margin("dynamics.symmetric_oscillation_stable", "dynamics.symmetric_hurwitz_ratio",
                    "no symmetric oscillation grows: Hurwitz determinant Delta_3 > 0");
    positive_margin("dynamics.symmetric_no_divergence", "dynamics.symmetric_constant_ratio",
                    "no symmetric real root in the right half-plane: a0 > 0");
    positive_margin("dynamics.symmetric_square_positive", "dynamics.symmetric_square_coefficient",
                    "Lienard-Chipart: a2 > 0");
    positive_margin("dynamics.symmetric_cubic_positive", "dynamics.symmetric_cubic_coefficient",
                    "Lienard-Chipart: a3 > 0");
    positive_margin("dynamics.dutch_roll_routh", "dynamics.asymmetric_routh_ratio",
                    "the Dutch roll converges: Routh's discriminant R > 0 (Eq 65)");
    positive_margin("dynamics.roll_stable", "dynamics.asymmetric_roll_coefficient",
                    "the aperiodic roll is stable: B > 0");
  }

  // A derivative by its Table 5 name: a stability_derivatives output, or the section's key.
  InputId derivative(const char* key) {
    return parameter({.name = std::string("derivatives.") + key,
                      .unit = "-",
                      .description = std::string("stability or control derivative ") + key,
                      .config_key = key,
                      .default_value = 0.0});
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    const EquationsOfMotion motion = read_equations_of_motion(in, motion_);
    const SymmetricDerivatives& s = motion.symmetric;
    const AsymmetricDerivatives& a = motion.asymmetric;
    const ReferenceQuantities& r = motion.reference;
    if (symmetric_c1_singular(s, r)) {
      fail(
          "the symmetric C1 matrix (Eq 67) is singular: muc, KY2 and CZadot - 2 muc must be "
          "non-zero");
    }
    if (asymmetric_c1_singular(a, r)) {
      fail(
          "the asymmetric C1 matrix (Eq 70) is singular: mub, KX2, KZ2 must be non-zero and "
          "KX2 KZ2 > KXZ^2");
    }
    const auto sym_ss = symmetric_state_space(s, r);
    const auto asym_ss = asymmetric_state_space(a, r);
    const auto sym = eigenvalues(sym_ss.A);
    const auto asym = eigenvalues(asym_ss.A);
    for (std::size_t k = 0; k < 4; ++k) {
      out.vector(sym_re_)[k] = sym[k].real();
      out.vector(sym_im_)[k] = sym[k].imag();
      out.vector(asym_re_)[k] = asym[k].real();
      out.vector(asym_im_)[k] = asym[k].imag();
    }
    double worst = -std::numeric_limits<double>::infinity();
    for (const auto& root : sym) worst = std::max(worst, root.real());
    const auto modes = classify_modes(asym, Motion::asymmetric, r.span_m / r.V0_m_s);
    double spiral = 0.0, roll = 0.0, dutch_damping = 1.0, dutch_frequency = 0.0;
    for (const auto& m : modes) {
      if (m.kind == ModeKind::spiral) {
        spiral = m.eigenvalue_per_s.real();
        continue;
      }
      worst = std::max(worst, m.eigenvalue_per_s.real());
      if (m.kind == ModeKind::aperiodic_roll) roll = m.eigenvalue_per_s.real();
      if (m.kind == ModeKind::dutch_roll && m.oscillatory) {
        dutch_damping = m.damping_ratio;
        dutch_frequency = m.natural_frequency_rad_s;
      }
    }
    out[dutch_damping_] = dutch_damping;
    out[dutch_frequency_] = dutch_frequency;
    out[spiral_] = spiral;
    out[roll_] = roll;
    out[worst_] = worst;
    out[spiral_limit_] = std::log(2.0) / in[min_spiral_double_];
    const SymmetricConditions sym_conditions =
        symmetric_conditions(characteristic_polynomial(sym_ss.A), r.chord_m / r.V0_m_s);
    const AsymmetricConditions asym_conditions =
        asymmetric_conditions(characteristic_polynomial(asym_ss.A), r.span_m / r.V0_m_s);
    out[sym_hurwitz_] = sym_conditions.hurwitz;
    out[sym_constant_] = sym_conditions.constant;
    out[sym_square_] = sym_conditions.square;
    out[sym_cubic_] = sym_conditions.cubic;
    out[asym_routh_] = asym_conditions.routh;
    out[asym_roll_] = asym_conditions.roll;
    write_zeros(sym_ss, sym, asym_ss, asym, out);
    if (steps_ > 0) write_responses(in, out, s, a, r);
  }

  // Paper Fig 16 as outputs: the zeros of every input -> state channel, kMaxZeros slots each
  // (the first `count` hold zeros, sorted by real part; the rest 0).
  void declare_zeros() {
    for (const auto& c : kZeroChannels) {
      const std::string prefix =
          std::string("dynamics.zeros.") + c.input_name + "." + c.state_name + ".";
      const std::string of = std::string(" of ") + c.input_name + " -> " + c.state_name;
      zero_outputs_.push_back(
          {add_output({.name = prefix + "re_per_s",
                       .unit = "1/s",
                       .description = "real parts of the zeros" + of + " (0 past count)",
                       .size = kMaxZeros}),
           add_output({.name = prefix + "im_per_s",
                       .unit = "1/s",
                       .description = "imaginary parts of the zeros" + of + " (0 past count)",
                       .size = kMaxZeros}),
           add_output({.name = prefix + "count",
                       .unit = "-",
                       .description = "number of finite zeros" + of})});
    }
  }

  void write_zeros(const StateSpace& sym, const std::vector<std::complex<double>>& sym_poles,
                   const StateSpace& asym, const std::vector<std::complex<double>>& asym_poles,
                   Outputs& out) const {
    for (std::size_t k = 0; k < kZeroChannels.size(); ++k) {
      const Channel& c = kZeroChannels[k];
      const bool symmetric = c.motion == Motion::symmetric;
      const auto zeros = open_loop_zeros(symmetric ? sym : asym, symmetric ? sym_poles : asym_poles,
                                         c.input, c.state);
      if (zeros.size() > kMaxZeros) fail("more than 3 finite zeros in a 4-state channel");
      auto re = out.vector(zero_outputs_[k].re);
      auto im = out.vector(zero_outputs_[k].im);
      for (std::size_t i = 0; i < kMaxZeros; ++i) {
        re[i] = i < zeros.size() ? zeros[i].real() : 0.0;
        im[i] = i < zeros.size() ? zeros[i].imag() : 0.0;
      }
      out[zero_outputs_[k].count] = static_cast<double>(zeros.size());
    }
  }

  // Paper Fig 17-19 as outputs: a step elevator and rudder and aileron pulses, sampled every
  // dt_s for duration_s (structure fixed here; the amplitudes are inputs).
  void declare_responses(const ConfigNode& responses) {
    dt_s_ = responses.number("dt_s", "s", positive(), 0.1);
    const double duration_s = responses.number("duration_s", "s", positive(), 60.0);
    const double steps = std::ceil(duration_s / dt_s_ - 1e-9);
    if (steps > static_cast<double>(kMaxResponseSteps)) {
      throw InputError(responses.pointer(), "duration_s / dt_s gives more than " +
                                                std::to_string(kMaxResponseSteps) + " steps");
    }
    steps_ = static_cast<std::size_t>(steps);
    const auto amplitude = [&](const char* key, const char* description, double fallback) {
      return parameter({.name = std::string("dynamics.response.") + key,
                        .unit = key[std::string(key).size() - 1] == 's' ? "s" : "rad",
                        .description = description,
                        .bounds = any_value(),
                        .config_key = std::string("responses/") + key,
                        .default_value = fallback});
    };
    elevator_ = amplitude("elevator_step_rad", "step elevator deflection (Fig 17)", -0.005);
    rudder_ = amplitude("rudder_pulse_rad", "rudder pulse deflection (Fig 18)", 0.025);
    aileron_ = amplitude("aileron_pulse_rad", "aileron pulse deflection (Fig 19)", 0.025);
    pulse_ = parameter({.name = "dynamics.response.pulse_duration_s",
                        .unit = "s",
                        .description = "duration of the rudder and aileron pulses",
                        .bounds = positive(),
                        .config_key = "responses/pulse_duration_s",
                        .default_value = 1.0});
    const std::size_t n = steps_ + 1;
    time_ = add_output({.name = "dynamics.response.time_s",
                        .unit = "s",
                        .description = "sample times of the responses",
                        .size = n});
    const auto table = [&](const std::string& response, const char* const* columns) {
      std::array<OutputId, 4> ids{};
      for (std::size_t c = 0; c < 4; ++c) {
        const std::string column = columns[c];
        ids[c] = add_output({.name = "dynamics.response." + response + "." + column,
                             .unit = column == "V_m_s"            ? "m/s"
                                     : column.ends_with("_rad_s") ? "rad/s"
                                                                  : "rad",
                             .description = response + " response",
                             .size = n});
      }
      return ids;
    };
    elevator_table_ = table("elevator_step", kSymmetricColumns);
    rudder_table_ = table("rudder_pulse", kAsymmetricColumns);
    aileron_table_ = table("aileron_pulse", kAsymmetricColumns);
  }

  void write_responses(const Inputs& in, Outputs& out, const SymmetricDerivatives& s,
                       const AsymmetricDerivatives& a, const ReferenceQuantities& r) const {
    auto time = out.vector(time_);
    for (std::size_t k = 0; k < time.size(); ++k) time[k] = static_cast<double>(k) * dt_s_;
    const auto write = [&](const StateSpace& ss, const InputSignal& signal, Motion motion,
                           const std::array<OutputId, 4>& ids) {
      const Eigen::MatrixXd x = simulate(ss.A, ss.B, signal, dt_s_, steps_);
      for (std::size_t c = 0; c < 4; ++c) {
        auto column = out.vector(ids[c]);
        for (Eigen::Index k = 0; k < x.rows(); ++k) {
          column[static_cast<std::size_t>(k)] =
              physical_state(x, k, static_cast<Eigen::Index>(c), motion, r);
        }
      }
    };
    const auto sym = symmetric_state_space(s, r);
    const auto asym = asymmetric_state_space(a, r);
    write(sym, {0, in[elevator_], -1.0}, Motion::symmetric, elevator_table_);
    write(asym, {1, in[rudder_], in[pulse_]}, Motion::asymmetric, rudder_table_);
    write(asym, {0, in[aileron_], in[pulse_]}, Motion::asymmetric, aileron_table_);
  }

  struct ZeroOutputs {
    OutputId re, im, count;
  };

  EquationsOfMotionInputs motion_;
  InputId min_spiral_double_, min_dutch_damping_;
  std::vector<ZeroOutputs> zero_outputs_;
  std::size_t steps_ = 0;
  double dt_s_ = 0.0;
  InputId elevator_, rudder_, aileron_, pulse_;
  OutputId time_;
  std::array<OutputId, 4> elevator_table_{}, rudder_table_{}, aileron_table_{};
  OutputId sym_re_, sym_im_, asym_re_, asym_im_, dutch_damping_, dutch_frequency_, spiral_, roll_,
      worst_, spiral_limit_;
  OutputId sym_hurwitz_, sym_constant_, sym_square_, sym_cubic_, asym_routh_, asym_roll_;
};

nlohmann::json example_section() {
  return {{"Cma", -0.5}, {"Cmq", -10.0}, {"CZa", -4.0},  {"CXu", -0.1},     {"CZ0", -0.5},
          {"CYb", -0.3}, {"Clb", -0.05}, {"Clp", -0.5},  {"Cnb", 0.05},     {"Cnr", -0.1},
          {"muc", 100},  {"mub", 15},    {"KX2", 0.02},  {"KY2", 1.0},      {"KZ2", 0.04},
          {"KXZ", 0.0},  {"CL", 0.5},    {"V0_m_s", 70}, {"chord_m", 1.25}, {"span_m", 8.2}};
}

}  // namespace

DisciplineEntry discipline() {
  return declared_discipline<DynamicsComponent>(kDiscipline, example_section());
}

}  // namespace tandem::dynamics
