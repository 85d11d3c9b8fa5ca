#include "disciplines/mass/mass_properties.hpp"

#include <algorithm>
#include <limits>

namespace tandem::mass {

MassState combine(std::span<const PointMass> items) {
  MassState state;
  double mx = 0.0, my = 0.0, mz = 0.0;
  for (const auto& item : items) {
    state.mass_kg += item.mass_kg;
    mx += item.mass_kg * item.x_m;
    my += item.mass_kg * item.y_m;
    mz += item.mass_kg * item.z_m;
  }
  state.x_m = mx / state.mass_kg;
  state.y_m = my / state.mass_kg;
  state.z_m = mz / state.mass_kg;
  return state;
}

MassState add(const MassState& state, const PointMass& item) {
  const double mass_kg = state.mass_kg + item.mass_kg;
  return {.mass_kg = mass_kg,
          .x_m = (state.mass_kg * state.x_m + item.mass_kg * item.x_m) / mass_kg,
          .y_m = (state.mass_kg * state.y_m + item.mass_kg * item.y_m) / mass_kg,
          .z_m = (state.mass_kg * state.z_m + item.mass_kg * item.z_m) / mass_kg};
}

Inertia inertia_about(std::span<const PointMass> items, const MassState& cg) {
  Inertia inertia;
  for (const auto& item : items) {
    const double dx = item.x_m - cg.x_m;
    const double dy = item.y_m - cg.y_m;
    const double dz = item.z_m - cg.z_m;
    inertia.ixx_kg_m2 += item.ixx_kg_m2 + item.mass_kg * (dy * dy + dz * dz);
    inertia.iyy_kg_m2 += item.iyy_kg_m2 + item.mass_kg * (dx * dx + dz * dz);
    inertia.izz_kg_m2 += item.izz_kg_m2 + item.mass_kg * (dx * dx + dy * dy);
    inertia.ixz_kg_m2 += item.ixz_kg_m2 + item.mass_kg * dx * dz;
  }
  return inertia;
}

std::vector<MassState> loading_sequence(const MassState& base,
                                        std::span<const std::vector<PointMass>> steps) {
  std::vector<MassState> states;
  states.reserve(steps.size());
  MassState state = base;
  for (const auto& step : steps) {
    for (const auto& item : step) state = add(state, item);
    states.push_back(state);
  }
  return states;
}

CgEnvelope envelope(std::span<const MassState> states, double margin_m) {
  CgEnvelope result{.x_fwd_m = std::numeric_limits<double>::infinity(),
                    .x_aft_m = -std::numeric_limits<double>::infinity(),
                    .z_max_m = -std::numeric_limits<double>::infinity()};
  for (const auto& s : states) {
    result.x_fwd_m = std::min(result.x_fwd_m, s.x_m);
    result.x_aft_m = std::max(result.x_aft_m, s.x_m);
    result.z_max_m = std::max(result.z_max_m, s.z_m);
  }
  result.x_fwd_m -= margin_m;
  result.x_aft_m += margin_m;
  return result;
}

double total_mass_with_fractions(double fixed_mass_kg, double fraction_sum) {
  return fixed_mass_kg / (1.0 - fraction_sum);
}

}  // namespace tandem::mass
