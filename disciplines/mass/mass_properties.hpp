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
  // Mass of the loading state at each end (the first such state on a tie), kg.
  double mass_at_fwd_kg = 0.0;
  double mass_at_aft_kg = 0.0;
};

// A loading sequence: the base state (empty aircraft with battery) and one group of items per
// loading step. Returns the state after each step (not the base state).
[[nodiscard]] std::vector<MassState> loading_sequence(
    const MassState& base, std::span<const std::vector<PointMass>> steps);

// Envelope over the given states, widened by margin_m fore and aft.
[[nodiscard]] CgEnvelope envelope(std::span<const MassState> states, double margin_m);

// Own inertia of a homogeneous body about its own CG, along the aircraft axes (x aft, y
// starboard, z up), for the item shapes of shared/reference/wigeon.md section 5.3. Ixz is 0 for
// each (every shape is symmetric about its own xz plane and its own yz plane). Dimensions in m,
// each >= 0.

// Rectangular box of edges lx, ly, lz (the battery): Ixx = m (ly^2 + lz^2) / 12, Iyy = m (lx^2 +
// lz^2) / 12, Izz = m (lx^2 + ly^2) / 12 (homogeneous cuboid; reference 5.3, battery row).
[[nodiscard]] Inertia box_inertia(double mass_kg, double lx_m, double ly_m, double lz_m);

// Flat plate of span b (along y), chord c (along x) and thickness t (along z), a wing: roll
// m (b^2 + t^2) / 12, pitch m (c^2 + t^2) / 12, yaw m (b^2 + c^2) / 12 (reference 5.3, wing row).
[[nodiscard]] Inertia plate_inertia(double mass_kg, double span_m, double chord_m,
                                    double thickness_m);

// Hollow elliptic cylinder along x (the fuselage): length l, outer width w (along y) and height h
// (along z), wall thickness t <= min(w, h) / 2. Outer semi-axes a = w/2, b = h/2, inner a - t,
// b - t; the mass is shared in proportion to the outer and inner ellipse areas (m_o - m_i = m):
// Ixx = (m_o (a^2 + b^2) - m_i (a_i^2 + b_i^2)) / 4, Iyy = m l^2/12 + (m_o b^2 - m_i b_i^2) / 4,
// Izz = m l^2/12 + (m_o a^2 - m_i a_i^2) / 4 (a solid elliptic cylinder has Ixx = M (a^2+b^2)/4,
// Iyy = M (l^2/12 + b^2/4)). With w = h it is the hollow circular cylinder of reference 5.3:
// roll m (R_o^2 + R_i^2) / 2, pitch = yaw = m (l^2 + 3 R_o^2 + 3 R_i^2) / 12.
[[nodiscard]] Inertia elliptic_shell_inertia(double mass_kg, double length_m, double width_m,
                                             double height_m, double wall_thickness_m);

enum class Axis { x, y, z };

// Solid cylinder of length l and radius r with its axis along `axis` (a rotor, axis x in
// reference 5.3): about the axis m r^2 / 2, about each transverse axis m (l^2 + 3 r^2) / 12.
[[nodiscard]] Inertia solid_cylinder_inertia(double mass_kg, double length_m, double radius_m,
                                             Axis axis);

// Closed-form total mass when some items are a fraction of the total (Raymer-style fractions):
// m_total = m_fixed / (1 - sum of fractions). Fractions must sum below 1.
[[nodiscard]] double total_mass_with_fractions(double fixed_mass_kg, double fraction_sum);

}  // namespace tandem::mass
