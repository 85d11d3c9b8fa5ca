#pragma once

#include <span>
#include <vector>

// Mass, centre of gravity and inertia of a set of point masses (paper section II).
// Frame: x from the nose, positive aft; y positive starboard; z positive up. SI units.
namespace tandem::mass {

struct PointMass {
  double mass_kg = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  // The item's own moments of inertia about its own CG (0 for a point mass), kg m2.
  double ixx_kg_m2 = 0.0;
  double iyy_kg_m2 = 0.0;
  double izz_kg_m2 = 0.0;
  double ixz_kg_m2 = 0.0;
};

struct MassState {
  double mass_kg = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
};

// Inertia tensor about the CG, kg m2. Ixz is the product of inertia sum m dx dz (the same in
// body axes, x forward and z down, since both axes flip).
struct Inertia {
  double ixx_kg_m2 = 0.0;
  double iyy_kg_m2 = 0.0;
  double izz_kg_m2 = 0.0;
  double ixz_kg_m2 = 0.0;
};

// Total mass and mass-weighted centre; mass_kg must be > 0 for the centre to be defined.
[[nodiscard]] MassState combine(std::span<const PointMass> items);

// Adds `item` to `state` (one loading step).
[[nodiscard]] MassState add(const MassState& state, const PointMass& item);

// Parallel-axis sum about `cg`: point masses plus each item's own inertia.
[[nodiscard]] Inertia inertia_about(std::span<const PointMass> items, const MassState& cg);

// The CG range of a loading diagram: states after each loading step, of every boarding order.
struct CgEnvelope {
  double x_fwd_m = 0.0;
  double x_aft_m = 0.0;
  double z_max_m = 0.0;
};

// A loading sequence: the base state (empty aircraft with battery) and one group of items per
// loading step. Returns the state after each step (not the base state).
[[nodiscard]] std::vector<MassState> loading_sequence(
    const MassState& base, std::span<const std::vector<PointMass>> steps);

// Envelope over the given states, widened by margin_m fore and aft.
[[nodiscard]] CgEnvelope envelope(std::span<const MassState> states, double margin_m);

// Closed-form total mass when some items are a fraction of the total (Raymer-style fractions):
// m_total = m_fixed / (1 - sum of fractions). Fractions must sum below 1.
[[nodiscard]] double total_mass_with_fractions(double fixed_mass_kg, double fraction_sum);

}  // namespace tandem::mass
