#include "disciplines/hover/hover_model.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

namespace tandem::hover {

HoverStateSpace hover_state_space(double mass_kg, double ixx_kg_m2, double iyy_kg_m2,
                                  double izz_kg_m2) {
  HoverStateSpace model;
  model.a.setZero();
  model.a.topRightCorner<4, 4>().setIdentity();
  model.b.setZero();
  model.b(4, 0) = 1.0 / mass_kg;
  model.b(5, 1) = 1.0 / ixx_kg_m2;
  model.b(6, 2) = 1.0 / iyy_kg_m2;
  model.b(7, 3) = 1.0 / izz_kg_m2;
  return model;
}

int controllability_rank(const HoverStateSpace& model) {
  // Once a block A^k B is zero every later one is too and adds nothing to the rank (nor to the
  // pivots of the LU), so the matrix stops there: [B AB] for the hover model, whose A^2 = 0.
  constexpr int kStates = kHoverStates, kInputs = kHoverInputs;
  Eigen::Matrix<double, kStates, Eigen::Dynamic, 0, kStates, kInputs * kStates> c(kStates, 0);
  Eigen::Matrix<double, kStates, kInputs> power = model.b;
  for (int k = 0; k < kStates && !power.isZero(0.0); ++k) {
    c.conservativeResize(Eigen::NoChange, kInputs * (k + 1));
    c.rightCols<kInputs>() = power;
    power = model.a.lazyProduct(power);
  }
  if (c.cols() == 0) return 0;
  return static_cast<int>(Eigen::FullPivLU<decltype(c)>(c).rank());
}

int hover_controllability_rank(double mass_kg, double ixx_kg_m2, double iyy_kg_m2,
                               double izz_kg_m2) {
  const std::array<double, kHoverInputs> pivots = {1.0 / mass_kg, 1.0 / ixx_kg_m2, 1.0 / iyy_kg_m2,
                                                   1.0 / izz_kg_m2};
  // Eigen::FullPivLU::rank(): |pivot| > |largest pivot| * (diagonal size * epsilon).
  const double threshold =
      *std::max_element(pivots.begin(), pivots.end()) *
      (static_cast<double>(kHoverStates) * std::numeric_limits<double>::epsilon());
  int rank = 0;
  for (const double pivot : pivots) {
    if (pivot > threshold) rank += 2;  // once in B, once in AB
  }
  return rank;
}

void place_wing_rotors(double x_m, double inner_y_m, double outer_y_m, SpinDirection spin,
                       std::span<RotorPlacement> out) {
  assert(out.size() % 2 == 0 && !out.empty());
  const std::size_t n = out.size() / 2;
  const int port_spin = spin == SpinDirection::inboard ? 1 : -1;
  for (std::size_t k = 0; k < n; ++k) {
    const double y = n == 1 ? 0.5 * (inner_y_m + outer_y_m)
                            : inner_y_m + (outer_y_m - inner_y_m) * static_cast<double>(k) /
                                              static_cast<double>(n - 1);
    out[n - 1 - k] = {.x_m = x_m, .y_m = -y, .spin = port_spin};
    out[n + k] = {.x_m = x_m, .y_m = y, .spin = -port_spin};
  }
}

TiltedRotorStation tilted_rotor_station(double pivot_x_m, double pivot_z_m, double forward_offset_m,
                                        double up_offset_m, const WingTilt& tilt) {
  // Nose-up rotation by theta: the forward direction (-1, 0) in (x, z) becomes
  // (-cos theta, sin theta), the up direction (0, 1) becomes (sin theta, cos theta).
  const double c = tilt.cos;
  const double s = tilt.sin;
  return {.cruise_x_m = pivot_x_m - forward_offset_m,
          .cruise_z_m = pivot_z_m + up_offset_m,
          .hover_x_m = pivot_x_m - forward_offset_m * c + up_offset_m * s,
          .hover_z_m = pivot_z_m + forward_offset_m * s + up_offset_m * c};
}

double outer_rotor_y_m(double span_m, double tip_inset_m) { return 0.5 * span_m - tip_inset_m; }

double rotor_group_mass_kg(double max_thrust_n, double reference_mass_kg, double reference_thrust_n,
                           double exponent) {
  return reference_mass_kg * std::pow(max_thrust_n / reference_thrust_n, exponent);
}

double thrust_to_weight(double max_thrust_per_rotor_n, std::size_t rotor_count, double weight_n) {
  return max_thrust_per_rotor_n * static_cast<double>(rotor_count) / weight_n;
}

}  // namespace tandem::hover
