#pragma once

// The hover tests' shared rotor sets and constants (test_hover.cpp, test_hover_component.cpp,
// test_hover_cli.cpp, test_hover_facets.cpp, test_hover_bounds.cpp): the Wigeon's mass and thrust,
// its rotor layout, and the Du et al. 2015 hexacopter, also as a section of the component.
#include <cmath>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "disciplines/hover/acai.hpp"
#include "disciplines/hover/hover_model.hpp"

namespace tandem::testing::hover_fixtures {

using namespace tandem::hover;

inline constexpr double kWigeonMassKg = 2790.1;  // paper Table 1 (MTOM)
inline constexpr double kG = 9.80665;  // wigeon.md section 2: the ACAI check uses g = 9.80665
inline constexpr double kWigeonThrustN = 3745.0;  // paper Table 1, per rotor

// Du et al. 2015 hexacopter (wigeon.md section 2): arm 0.275 m, rotors every 60 deg from +x,
// 6.125 N each, k_mu 0.1, spins alternating; x forward here (the ACAI does not care).
inline std::vector<Rotor> du_hexacopter() {
  std::vector<Rotor> rotors;
  for (int k = 0; k < 6; ++k) {
    const double angle = k * M_PI / 3.0;
    rotors.push_back({.x_m = 0.275 * std::cos(angle),
                      .y_m = 0.275 * std::sin(angle),
                      .max_thrust_n = 6.125,
                      .spin = k % 2 == 0 ? 1 : -1,
                      .torque_coefficient_m = 0.1});
  }
  return rotors;
}
inline constexpr double kDuMassKg = 1.535;
inline constexpr double kDuGravity = 9.8;

// The Wigeon layout of paper IV / wigeon.md section 1: 3 rotors per half wing, |y| 1.0 to
// 4.1 m, at x = 0.5 m and 6.1 m, all turning inboard, k_mu = 0.1.
inline std::vector<Rotor> wigeon_rotors(double max_thrust_n = kWigeonThrustN, double k_mu = 0.1,
                                        double outer_y_m = 4.1) {
  std::vector<RotorPlacement> placed(12);
  place_wing_rotors(0.5, 1.0, outer_y_m, SpinDirection::inboard,
                    std::span<RotorPlacement>(placed).first(6));
  place_wing_rotors(6.1, 1.0, outer_y_m, SpinDirection::inboard,
                    std::span<RotorPlacement>(placed).subspan(6));
  std::vector<Rotor> rotors;
  for (const auto& p : placed) {
    rotors.push_back({.x_m = p.x_m,
                      .y_m = p.y_m,
                      .max_thrust_n = max_thrust_n,
                      .spin = p.spin,
                      .torque_coefficient_m = k_mu});
  }
  return rotors;
}

// The Du et al. hexacopter as a section of the component: an explicit layout at one CG, the
// thrust fixed to 6.125 N per rotor by a thrust-to-weight floor equal to its ceiling.
inline nlohmann::json hexacopter_section(double thrust_to_weight = 6.0 * 6.125 /
                                                                   (kDuMassKg * kDuGravity)) {
  nlohmann::json rotors = nlohmann::json::array();
  for (const Rotor& r : du_hexacopter()) {
    rotors.push_back({{"x_m", r.x_m}, {"y_m", r.y_m}, {"spin", r.spin}});
  }
  return {{"layout", "explicit"},
          {"rotors", rotors},
          {"failures", "single"},
          {"torque_coefficient_m", 0.1},
          {"acai_threshold", 1e-3},
          {"min_thrust_to_weight", thrust_to_weight},
          {"max_thrust_to_weight", thrust_to_weight},
          {"rotor_group_reference_mass_kg", 0.05},
          {"rotor_group_reference_thrust_n", 6.125},
          {"coupled",
           {{"mass.mtom_kg", kDuMassKg},
            {"flight.gravity_m_s2", kDuGravity},
            {"cg.hover_x_fwd_m", 0.0},
            {"cg.hover_x_aft_m", 0.0},
            {"mass.ixx_kg_m2", 1.0},
            {"mass.iyy_kg_m2", 1.0},
            {"mass.izz_kg_m2", 1.0}}}};
}

// The Wigeon's effectiveness columns at a CG (test_hover_facets.cpp, test_hover_bounds.cpp).
// The Wigeon's 12 rotors (paper IV: 0.5 m and 6.1 m, |y| 1 to 4.1 m, inboard spin), k_mu 0.1.
inline std::vector<Column> wigeon_columns(double cg_x_m, double cg_y_m = 0.0) {
  std::vector<RotorPlacement> placed(12);
  place_wing_rotors(0.5, 1.0, 4.1, SpinDirection::inboard, std::span(placed).first(6));
  place_wing_rotors(6.1, 1.0, 4.1, SpinDirection::inboard, std::span(placed).subspan(6));
  std::vector<Column> columns;
  for (const auto& p : placed) {
    columns.push_back(effectiveness_column({.x_m = p.x_m,
                                            .y_m = p.y_m,
                                            .max_thrust_n = 1.0,
                                            .spin = p.spin,
                                            .torque_coefficient_m = 0.1},
                                           cg_x_m, cg_y_m));
  }
  return columns;
}

}  // namespace tandem::testing::hover_fixtures
