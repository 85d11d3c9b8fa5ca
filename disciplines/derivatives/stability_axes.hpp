#pragma once

// The inertia tensor in stability axes (paper III.D: the derivatives and the equations of
// motion are in stability axes). The mass model gives it in body axes along the fuselage
// reference line; the stability x-axis lies along the trimmed velocity, alpha below the body
// x-axis. Ixz is the product sum m dx dz, the same in x-aft/z-up and x-forward/z-down axes.
namespace tandem::derivatives {

struct PlaneInertia {
  double ixx_kg_m2;
  double izz_kg_m2;
  double ixz_kg_m2;
};

// Rotation about y by the angle of attack alpha (Etkin, Dynamics of Flight, body to stability
// axes): Ixx_s = Ixx cos^2 a + Izz sin^2 a - Ixz sin 2a, Izz_s = Ixx sin^2 a + Izz cos^2 a +
// Ixz sin 2a, Ixz_s = (Ixx - Izz) sin(2a) / 2 + Ixz cos 2a. Iyy does not change.
[[nodiscard]] PlaneInertia stability_axis_inertia(const PlaneInertia& body, double alpha_rad);

}  // namespace tandem::derivatives
