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
    if (s.x_m < result.x_fwd_m) {
      result.x_fwd_m = s.x_m;
      result.mass_at_fwd_kg = s.mass_kg;
    }
    if (s.x_m > result.x_aft_m) {
      result.x_aft_m = s.x_m;
      result.mass_at_aft_kg = s.mass_kg;
    }
    result.z_max_m = std::max(result.z_max_m, s.z_m);
  }
  result.x_fwd_m -= margin_m;
  result.x_aft_m += margin_m;
  return result;
}

Inertia box_inertia(double mass_kg, double lx_m, double ly_m, double lz_m) {
  const double xx = lx_m * lx_m, yy = ly_m * ly_m, zz = lz_m * lz_m;
  return {.ixx_kg_m2 = mass_kg * (yy + zz) / 12.0,
          .iyy_kg_m2 = mass_kg * (xx + zz) / 12.0,
          .izz_kg_m2 = mass_kg * (xx + yy) / 12.0};
}

Inertia plate_inertia(double mass_kg, double span_m, double chord_m, double thickness_m) {
  const double bb = span_m * span_m, cc = chord_m * chord_m, tt = thickness_m * thickness_m;
  return {.ixx_kg_m2 = mass_kg * (bb + tt) / 12.0,
          .iyy_kg_m2 = mass_kg * (cc + tt) / 12.0,
          .izz_kg_m2 = mass_kg * (bb + cc) / 12.0};
}

Inertia elliptic_shell_inertia(double mass_kg, double length_m, double width_m, double height_m,
                               double wall_thickness_m) {
  const double a = width_m / 2.0, b = height_m / 2.0;
  const double ai = a - wall_thickness_m, bi = b - wall_thickness_m;
  const double outer_area = a * b, inner_area = ai * bi;  // pi cancels
  const double m_outer = mass_kg * outer_area / (outer_area - inner_area);
  const double m_inner = mass_kg * inner_area / (outer_area - inner_area);
  const double axial = mass_kg * length_m * length_m / 12.0;
  return {.ixx_kg_m2 = (m_outer * (a * a + b * b) - m_inner * (ai * ai + bi * bi)) / 4.0,
          .iyy_kg_m2 = axial + (m_outer * b * b - m_inner * bi * bi) / 4.0,
          .izz_kg_m2 = axial + (m_outer * a * a - m_inner * ai * ai) / 4.0};
}

Inertia solid_cylinder_inertia(double mass_kg, double length_m, double radius_m, Axis axis) {
  const double along = mass_kg * radius_m * radius_m / 2.0;
  const double across = mass_kg * (length_m * length_m + 3.0 * radius_m * radius_m) / 12.0;
  return {.ixx_kg_m2 = axis == Axis::x ? along : across,
          .iyy_kg_m2 = axis == Axis::y ? along : across,
          .izz_kg_m2 = axis == Axis::z ? along : across};
}

double total_mass_with_fractions(double fixed_mass_kg, double fraction_sum) {
  return fixed_mass_kg / (1.0 - fraction_sum);
}

}  // namespace tandem::mass
