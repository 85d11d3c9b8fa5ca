#pragma once

#include <Eigen/Dense>

#include "disciplines/control/linear_system.hpp"
#include "disciplines/dynamics/state_space.hpp"

// The cruise controllers of paper III.F (Fig 20) as state-space interconnections: the plant in
// physical units and seconds, first-order actuators and the controllers, no Simulink.
namespace tandem::control {

// The open-loop aircraft in physical units: symmetric states [u (m/s), alpha, theta (rad),
// q (rad/s)] with input the elevon (rad); asymmetric states [beta, phi (rad), p, r (rad/s)] with
// inputs [aileron, rudder] (rad).
struct Plant {
  Eigen::Matrix4d A;
  Eigen::MatrixXd B;
};
// The rates the surfaces drive (states of Plant) and the surfaces (its inputs, and the actuator
// channels of the loops below).
inline constexpr Eigen::Index kSymmetricQ = 3;
inline constexpr Eigen::Index kAsymmetricP = 2;
inline constexpr Eigen::Index kAsymmetricR = 3;
inline constexpr Eigen::Index kElevonChannel = 0;   // the symmetric plant's input
inline constexpr Eigen::Index kAileronChannel = 0;  // the asymmetric plant's inputs
inline constexpr Eigen::Index kRudderChannel = 1;

// Converts the AE3202 states [u/V0, alpha, theta, q c/V0] (Eq 66-69): x_phys = T x with
// T = diag(V0, 1, 1, V0/c); A_phys = T A T^-1, B_phys = T B.
[[nodiscard]] Plant physical_symmetric(const dynamics::StateSpace& normalised, double V0_m_s,
                                       double chord_m);
// Converts [beta, phi, p b/(2V0), r b/(2V0)] (Eq 70-72) with T = diag(1, 1, 2V0/b, 2V0/b).
[[nodiscard]] Plant physical_asymmetric(const dynamics::StateSpace& normalised, double V0_m_s,
                                        double span_m);

// A loop with its actuator commands left unconnected: x' = A x + B_act v + B_ref r and the
// controller commands c = C_cmd x + D_ref r. Connecting v = c closes every loop.
struct Interconnection {
  Eigen::MatrixXd A;
  Eigen::MatrixXd B_actuator;   // n x m, where each actuator's command v enters
  Eigen::MatrixXd B_reference;  // n x 1
  Eigen::MatrixXd C_command;    // m x n
  Eigen::MatrixXd D_reference;  // m x 1
};

// Every loop closed: input the reference, outputs every state (C = I, D = 0).
[[nodiscard]] LinearSystem closed_loop(const Interconnection& loop);

// The loop broken at the input of actuator `channel` (the other actuators' loops closed, the
// reference zero): L(s) = -c_channel / v_channel, so that the closed loop is L / (1 + L).
[[nodiscard]] LinearSystem broken_loop(const Interconnection& loop, Eigen::Index channel);

// Pitch-attitude hold (Fig 20, top): delta_cmd = kp (theta_target - theta) + ki int(theta_target
// - theta) dt, elevon actuator 1/(tau s + 1). Gains signed as applied (elevon rad per rad).
struct PitchGains {
  double kp = 0;        // rad/rad
  double ki_per_s = 0;  // rad/(rad s)
};
// States [u, alpha, theta, q, elevon, integral of the theta error (only when ki != 0)];
// reference theta_target.
inline constexpr Eigen::Index kPitchTheta = 2;
[[nodiscard]] Interconnection pitch_loop(const Plant& symmetric, const PitchGains& gains,
                                         double actuator_time_constant_s);

// Coordinated-turn heading controller after How (paper ref. 21, Fig 20 bottom):
// phi_cmd = k_heading (psi_target - psi); p_cmd = kp_bank e_phi + ki_bank int(e_phi) dt (the PI
// the paper uses for CTRL 4), e_phi = phi_cmd - phi; aileron_cmd = k_roll_rate (p_cmd - p),
// actuator 1/(tau_a s + 1); yaw damper rudder_cmd = -k_yaw_damper w, w = tau_w s/(tau_w s + 1) r
// (washout), actuator w_r/(s + w_r). psi' = r (level flight, theta0 = 0). Gains signed as applied.
struct HeadingGains {
  double k_heading = 0;      // rad bank per rad heading error
  double kp_bank_per_s = 0;  // rad/s roll rate per rad bank error
  double ki_bank_per_s2 = 0;
  double k_roll_rate_s = 0;   // rad aileron per rad/s roll-rate error
  double k_yaw_damper_s = 0;  // rad rudder per rad/s washed-out yaw rate
};
struct HeadingActuators {
  double aileron_time_constant_s = 0.15;
  double rudder_bandwidth_rad_s = 3.33;
  double washout_time_constant_s = 1.0;
};
// States [beta, phi, p, r, psi, aileron, rudder, integral of e_phi (only when ki_bank != 0),
// washout]; reference psi_target; actuator channels [aileron, rudder].
inline constexpr Eigen::Index kHeadingPsi = 4;
[[nodiscard]] Interconnection heading_loop(const Plant& asymmetric, const HeadingGains& gains,
                                           const HeadingActuators& actuators);

// The sign a gain that drives an actuator must carry so that its loop is a negative feedback: the
// sign of the rate the surface drives (q for the elevon, p for the aileron, r for the rudder, B of
// the physical plant). 0 when the surface has no effect on it.
[[nodiscard]] double effectiveness_sign(const Plant& plant, Eigen::Index rate_state,
                                        Eigen::Index input);

}  // namespace tandem::control
