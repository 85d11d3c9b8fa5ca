#pragma once

#include <array>
#include <span>

#include "disciplines/hover/acai.hpp"
#include "disciplines/hover/hover_model.hpp"

// The facet tables of the hover sizing, kept per thread between evaluations (paper IV; the
// facets are those of acai.hpp).
namespace tandem::hover {

// The facets at one CG: a table, the frame of that CG, and the facet of the table that decided
// the last sizing on it (worst_single_failure_required_thrust_scale visits it first; a guess that
// speeds the search and never changes its result).
struct CgFacets {
  const FacetTable* table;
  const FacetFrame* frame;
  std::size_t* sizing_facet;
};

// Facet tables kept per thread between evaluations, so that neither a sweep of the CG nor a
// fixed-point pass that moves it searches the facets again. A table is built at a reference CG x
// on a grid of kReferenceStep_m and kept with its columns there, which depend on the rotor geometry
// only: the validity check is that the columns of this evaluation at that reference are the same
// numbers. Every CG within half a step of its reference is then a shear of the table
// (shear_facets: sigma_max(S)^4 <= 2.7), and when shear_facets refuses, the facets are searched
// at the CG itself. The reference depends on the geometry and the CG only, never on what the thread
// evaluated before, so a result does not depend on the order of the cases or on the thread.
class FacetCache {
 public:
  // The facets of `placed` (1 N per rotor) at CG (cg_x_m, 0); `extreme` (0 or 1, one per CG
  // extreme of an evaluation) owns the frame, and the table stays valid until the next call
  // for the same extreme.
  CgFacets at(std::span<const RotorPlacement> placed, double torque_coefficient_m, double cg_x_m,
              std::size_t extreme);

 private:
  static constexpr double kReferenceStep_m = 1.0;

  // No facet yet: the first sizing on a table searches without a guess.
  static constexpr std::size_t kNoFacet = static_cast<std::size_t>(-1);

  struct Reference {
    std::size_t rotor_count = 0;
    std::array<Column, kMaxRotors> columns{};
    FacetTable table;
    std::size_t sizing_facet = kNoFacet;
  };

  // The table kept for these reference columns, or a new one in place of the table used least
  // recently (never the one the other CG extreme of this evaluation holds).
  Reference& find_or_build(std::span<const Column> columns);

  std::array<Reference, 2> references_;
  std::size_t last_used_ = 0;
  std::array<FacetFrame, 2> frames_;
  std::array<FacetTable, 2> direct_;
  std::array<std::size_t, 2> direct_sizing_facet_{kNoFacet, kNoFacet};
};

}  // namespace tandem::hover
