#pragma once

// The physics of the example discipline, free of the engine: one relation, testable alone.
namespace tandem::example {

// W/S = m g / S, N/m2.
[[nodiscard]] inline double wing_loading_n_m2(double mass_kg, double gravity_m_s2,
                                              double wing_area_m2) {
  return mass_kg * gravity_m_s2 / wing_area_m2;
}

}  // namespace tandem::example
