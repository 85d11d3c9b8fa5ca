#include "disciplines/control/loops.hpp"

namespace tandem::control {

namespace {

Plant transform(const dynamics::StateSpace& normalised, const Eigen::Vector4d& scale) {
  const Eigen::Matrix4d t = scale.asDiagonal();
  const Eigen::Matrix4d t_inverse = scale.cwiseInverse().asDiagonal();
  return {t * normalised.A * t_inverse, t * normalised.B};
}

}  // namespace

Plant physical_symmetric(const dynamics::StateSpace& normalised, double V0_m_s, double chord_m) {
  return transform(normalised, {V0_m_s, 1.0, 1.0, V0_m_s / chord_m});
}

Plant physical_asymmetric(const dynamics::StateSpace& normalised, double V0_m_s, double span_m) {
  const double rate = 2.0 * V0_m_s / span_m;
  return transform(normalised, {1.0, 1.0, rate, rate});
}

LinearSystem closed_loop(const Interconnection& loop) {
  const Eigen::Index n = loop.A.rows();
  return {loop.A + loop.B_actuator * loop.C_command,
          loop.B_reference + loop.B_actuator * loop.D_reference, Eigen::MatrixXd::Identity(n, n),
          Eigen::MatrixXd::Zero(n, 1)};
}

LinearSystem broken_loop(const Interconnection& loop, Eigen::Index channel) {
  LinearSystem broken{loop.A, loop.B_actuator.col(channel), -loop.C_command.row(channel),
                      Eigen::MatrixXd::Zero(1, 1)};
  for (Eigen::Index j = 0; j < loop.B_actuator.cols(); ++j) {
    if (j != channel) broken.A += loop.B_actuator.col(j) * loop.C_command.row(j);
  }
  return broken;
}

Interconnection pitch_loop(const Plant& symmetric, const PitchGains& gains,
                           double actuator_time_constant_s) {
  // Without integral gain the integrator state would be a decoupled pole at 0: it is left out.
  const bool integral = gains.ki_per_s != 0.0;
  const Eigen::Index n = integral ? 6 : 5, kElevon = 4, kIntegral = 5;
  Interconnection loop{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 1),
                       Eigen::MatrixXd::Zero(n, 1), Eigen::MatrixXd::Zero(1, n),
                       Eigen::MatrixXd::Zero(1, 1)};
  loop.A.topLeftCorner(4, 4) = symmetric.A;
  loop.A.block(0, kElevon, 4, 1) = symmetric.B.col(0);
  loop.A(kElevon, kElevon) = -1.0 / actuator_time_constant_s;
  loop.B_actuator(kElevon, 0) = 1.0 / actuator_time_constant_s;
  loop.C_command(0, kPitchTheta) = -gains.kp;
  loop.D_reference(0, 0) = gains.kp;
  if (integral) {
    // Integral of the error theta_target - theta.
    loop.A(kIntegral, kPitchTheta) = -1.0;
    loop.B_reference(kIntegral, 0) = 1.0;
    loop.C_command(0, kIntegral) = gains.ki_per_s;
  }
  return loop;
}

Interconnection heading_loop(const Plant& asymmetric, const HeadingGains& gains,
                             const HeadingActuators& actuators) {
  // Without integral gain the integrator state would be a decoupled pole at 0: it is left out.
  const bool integral = gains.ki_bank_per_s2 != 0.0;
  constexpr Eigen::Index kPhi = 1, kP = 2, kR = 3, kAileron = 5, kRudder = 6, kIntegral = 7;
  const Eigen::Index n = integral ? 9 : 8, kWashout = integral ? 8 : 7;
  Interconnection loop{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 2),
                       Eigen::MatrixXd::Zero(n, 1), Eigen::MatrixXd::Zero(2, n),
                       Eigen::MatrixXd::Zero(2, 1)};
  loop.A.topLeftCorner(4, 4) = asymmetric.A;
  loop.A.block(0, kAileron, 4, 1) = asymmetric.B.col(0);
  loop.A.block(0, kRudder, 4, 1) = asymmetric.B.col(1);
  loop.A(kHeadingPsi, kR) = 1.0;
  loop.A(kAileron, kAileron) = -1.0 / actuators.aileron_time_constant_s;
  loop.B_actuator(kAileron, 0) = 1.0 / actuators.aileron_time_constant_s;
  loop.A(kRudder, kRudder) = -actuators.rudder_bandwidth_rad_s;
  loop.B_actuator(kRudder, 1) = actuators.rudder_bandwidth_rad_s;
  const double kp = gains.k_roll_rate_s;
  if (integral) {
    // e_phi = k_heading (psi_target - psi) - phi, integrated.
    loop.A(kIntegral, kHeadingPsi) = -gains.k_heading;
    loop.A(kIntegral, kPhi) = -1.0;
    loop.B_reference(kIntegral, 0) = gains.k_heading;
    loop.C_command(0, kIntegral) = kp * gains.ki_bank_per_s2;
  }
  // Washout state z' = (r - z)/tau_w; w = r - z.
  loop.A(kWashout, kR) = 1.0 / actuators.washout_time_constant_s;
  loop.A(kWashout, kWashout) = -1.0 / actuators.washout_time_constant_s;
  // aileron_cmd = k_p (kp_bank e_phi + ki_bank int e_phi - p).
  loop.C_command(0, kHeadingPsi) = -kp * gains.kp_bank_per_s * gains.k_heading;
  loop.C_command(0, kPhi) = -kp * gains.kp_bank_per_s;
  loop.C_command(0, kP) = -kp;
  loop.D_reference(0, 0) = kp * gains.kp_bank_per_s * gains.k_heading;
  // rudder_cmd = -k_yaw_damper (r - z).
  loop.C_command(1, kR) = -gains.k_yaw_damper_s;
  loop.C_command(1, kWashout) = gains.k_yaw_damper_s;
  return loop;
}

double effectiveness_sign(const Plant& plant, Eigen::Index rate_state, Eigen::Index input) {
  const double b = plant.B(rate_state, input);
  return b > 0.0 ? 1.0 : (b < 0.0 ? -1.0 : 0.0);
}

}  // namespace tandem::control
