#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <span>

// Hover model, rotor layout and rotor mass of the hover controllability discipline (paper
// section IV). Frame: x from the nose positive aft, y positive starboard; SI units.
namespace tandem::hover {

// Eq 79-81: the 8-state linear hover model x' = A x + B (F - G) of Du et al. 2015, states
// [h, phi, theta, psi, v_h, p, q, r], inputs [T, L, M, N] minus the weight. A = [0 I; 0 0],
// B = [0; diag(1/m, 1/Ixx, 1/Iyy, 1/Izz)] (h positive up, so thrust enters with +1/m; the sign
// does not change the rank). Mass and inertias must be non-zero.
inline constexpr int kHoverStates = 8;
inline constexpr int kHoverInputs = 4;
struct HoverStateSpace {
  Eigen::Matrix<double, kHoverStates, kHoverStates> a;
  Eigen::Matrix<double, kHoverStates, kHoverInputs> b;
};
[[nodiscard]] HoverStateSpace hover_state_space(double mass_kg, double ixx_kg_m2, double iyy_kg_m2,
                                                double izz_kg_m2);

// Eq 82: rank of the controllability matrix C(A, B) = [B AB A^2B ... A^7B]. Condition 1 of
// Du et al.: kControllableRank (full rank, every state) for the hover model whenever mass and
// inertias are non-zero. The blocks after the
// first zero one are left out (they are zero and change neither the rank nor the pivots).
[[nodiscard]] int controllability_rank(const HoverStateSpace& model);
inline constexpr int kControllableRank = kHoverStates;

// Eq 82 for the model of Eq 79-81 in closed form: controllability_rank(hover_state_space(mass_kg,
// ixx_kg_m2, iyy_kg_m2, izz_kg_m2)) without building or factoring the matrix. C(A, B) = [B AB]
// holds each of 1/m, 1/Ixx, 1/Iyy, 1/Izz twice, alone in its row and column, so the full-pivoting
// LU takes exactly these entries as its pivots (no fill-in), and the rank counts those above
// Eigen's threshold: 8 epsilon times the largest. Inputs positive and finite.
[[nodiscard]] int hover_controllability_rank(double mass_kg, double ixx_kg_m2, double iyy_kg_m2,
                                             double izz_kg_m2);

// Which way the rotors of the generated layout turn. inboard (paper IV): port rotors
// counter-clockwise (spin +1), starboard clockwise (-1), as reference section 1 states it;
// outboard is the reverse. The ACAI depends only on which rotors share a spin.
enum class SpinDirection { inboard, outboard };

// One rotor of a generated layout.
struct RotorPlacement {
  double x_m = 0.0;
  double y_m = 0.0;
  int spin = 1;
};

// Paper IV: n rotors per half wing at the wing's rotor x, evenly spaced in |y| from inner_y_m to
// outer_y_m (n = 1: one rotor half way). Written port tip to starboard tip into `out`
// (size 2 n), y ascending.
void place_wing_rotors(double x_m, double inner_y_m, double outer_y_m, SpinDirection spin,
                       std::span<RotorPlacement> out);

// Where a rotor hub sits in cruise and in hover when it is fixed to a wing that tilts about a
// spanwise pivot (the tilt-wing layout). In cruise the hub lies forward_offset_m ahead of the
// pivot along the chord line and up_offset_m above it; for hover the wing with its rotors turns
// nose-up by tilt_rad (pi/2: rotors vertical) about the pivot. x positive aft, z positive up.
struct TiltedRotorStation {
  double cruise_x_m;
  double cruise_z_m;
  double hover_x_m;
  double hover_z_m;
};
// The tilt angle with its cosine and sine, taken once for every rotor of a wing.
struct WingTilt {
  explicit WingTilt(double tilt_rad) : cos(std::cos(tilt_rad)), sin(std::sin(tilt_rad)) {}
  double cos;
  double sin;
};
[[nodiscard]] TiltedRotorStation tilted_rotor_station(double pivot_x_m, double pivot_z_m,
                                                      double forward_offset_m, double up_offset_m,
                                                      const WingTilt& tilt);

// y of a wing's outermost rotor: the half span less the tip inset (paper IV: 4.1 m on the
// Wigeon's 8.2093 m span).
[[nodiscard]] double outer_rotor_y_m(double span_m, double tip_inset_m);

// Rotor + nacelle group mass scaling with the rotor's maximum thrust:
// m = m_ref (K / K_ref)^exponent (Wigeon reference 41.883 kg at 3745 N).
[[nodiscard]] double rotor_group_mass_kg(double max_thrust_n, double reference_mass_kg,
                                         double reference_thrust_n, double exponent);

// Thrust-to-weight ratio of `rotor_count` rotors of equal maximum thrust.
[[nodiscard]] double thrust_to_weight(double max_thrust_per_rotor_n, std::size_t rotor_count,
                                      double weight_n);

}  // namespace tandem::hover
