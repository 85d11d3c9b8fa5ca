#include "disciplines/hover/facet_cache.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::hover {

namespace {

// Columns of Eq 81 at CG (cg_x_m, 0) for rotors of 1 N maximum thrust.
void unit_columns(std::span<const RotorPlacement> placed, double torque_coefficient_m,
                  double cg_x_m, std::span<Column> columns) {
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const Rotor rotor{.x_m = placed[i].x_m,
                      .y_m = placed[i].y_m,
                      .max_thrust_n = 1.0,
                      .spin = placed[i].spin,
                      .torque_coefficient_m = torque_coefficient_m,
                      .efficiency = 1.0};
    columns[i] = effectiveness_column(rotor, cg_x_m, 0.0);
  }
}

std::span<const double> unit_thrust(std::size_t count) {
  static const std::array<double, kMaxRotors> ones = [] {
    std::array<double, kMaxRotors> a{};
    a.fill(1.0);
    return a;
  }();
  return std::span<const double>(ones.data(), count);
}

}  // namespace

CgFacets FacetCache::at(std::span<const RotorPlacement> placed, double torque_coefficient_m,
                        double cg_x_m, std::size_t extreme) {
  const double reference_x_m = kReferenceStep_m * std::round(cg_x_m / kReferenceStep_m);
  std::array<Column, kMaxRotors> storage;
  const std::span<Column> columns(storage.data(), placed.size());
  unit_columns(placed, torque_coefficient_m, reference_x_m, columns);
  Reference& reference = find_or_build(columns);
  if (shear_facets(reference.table, cg_x_m - reference_x_m, 0.0, frames_[extreme])) {
    return {&reference.table, &frames_[extreme], &reference.sizing_facet};
  }
  unit_columns(placed, torque_coefficient_m, cg_x_m, columns);
  build_facets(columns, unit_thrust(columns.size()), direct_[extreme]);
  direct_sizing_facet_[extreme] = kNoFacet;
  return {&direct_[extreme], &direct_[extreme].frame, &direct_sizing_facet_[extreme]};
}

FacetCache::Reference& FacetCache::find_or_build(std::span<const Column> columns) {
  for (std::size_t r = 0; r < references_.size(); ++r) {
    Reference& reference = references_[r];
    if (reference.rotor_count == columns.size() &&
        std::equal(columns.begin(), columns.end(), reference.columns.begin())) {
      last_used_ = r;
      return reference;
    }
  }
  last_used_ = 1 - last_used_;
  Reference& reference = references_[last_used_];
  reference.rotor_count = columns.size();
  std::copy(columns.begin(), columns.end(), reference.columns.begin());
  build_facets(columns, unit_thrust(columns.size()), reference.table);
  reference.sizing_facet = kNoFacet;
  return reference;
}

}  // namespace tandem::hover
