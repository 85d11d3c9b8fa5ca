#pragma once

#include <Eigen/Dense>

// Linear cruise equations of motion in the non-dimensional TU Delft AE3202 form (paper III.E,
// Eq 66-78): C1 x' + C2 x + C3 u = 0, A = -C1^-1 C2, B = -C1^-1 C3, with time in seconds.
namespace tandem::dynamics {

// Symmetric stability and control derivatives (stability axes, paper Table 5 names).
struct SymmetricDerivatives {
  double CXu = 0, CXa = 0, CXadot = 0, CXq = 0, CXde = 0, CX0 = 0;
  double CZu = 0, CZa = 0, CZadot = 0, CZq = 0, CZde = 0, CZ0 = 0;
  double Cmu = 0, Cma = 0, Cmadot = 0, Cmq = 0, Cmde = 0;
};

// Asymmetric stability and control derivatives.
struct AsymmetricDerivatives {
  double CYb = 0, CYbdot = 0, CYp = 0, CYr = 0, CYda = 0, CYdr = 0;
  double Clb = 0, Clp = 0, Clr = 0, Clda = 0, Cldr = 0;
  double Cnb = 0, Cnbdot = 0, Cnp = 0, Cnr = 0, Cnda = 0, Cndr = 0;
};

// Non-dimensional mass and inertia and the reference quantities of the equations.
struct ReferenceQuantities {
  double muc = 0;  // Eq 77: m / (rho S c)
  double mub = 0;  // Eq 78: m / (rho S b)
  double KX2 = 0;  // Ixx / (m b^2)
  double KY2 = 0;  // Iyy / (m c^2)
  double KZ2 = 0;  // Izz / (m b^2)
  double KXZ = 0;  // Ixz / (m b^2)
  double CL = 0;   // trim lift coefficient C_L,0
  double V0_m_s = 0;
  double chord_m = 0;  // c-bar, Eq 3
  double span_m = 0;
};

struct StateSpace {
  Eigen::Matrix4d A;
  Eigen::MatrixXd B;  // 4 x 1 (symmetric: elevator) or 4 x 2 (asymmetric: aileron, rudder)
};

// Eq 67-69 with erratum 4 (the alpha-dot column of C1 holds C_Z_alphadot and C_m_alphadot);
// states [u/V0, alpha, theta, q c/V0], input elevator deflection.
[[nodiscard]] StateSpace symmetric_state_space(const SymmetricDerivatives& d,
                                               const ReferenceQuantities& r);

// Eq 70-72 in the AE3202 form (the beta-dot column of C1 holds C_Y_betadot and C_n_betadot, as
// the symmetric alpha-dot column does); states [beta, phi, p b/(2 V0), r b/(2 V0)], inputs
// [aileron, rudder].
[[nodiscard]] StateSpace asymmetric_state_space(const AsymmetricDerivatives& d,
                                                const ReferenceQuantities& r);

// The A matrix of the asymmetric motion alone (Eq 74 without B), for criteria evaluated many
// times (Eq 65 along the Fig 15 boundaries).
[[nodiscard]] Eigen::Matrix4d asymmetric_system_matrix(const AsymmetricDerivatives& d,
                                                       const ReferenceQuantities& r);

// Eq 75-76: C_X0 and C_Z0 from weight, dynamic pressure, area and initial pitch angle.
[[nodiscard]] double cx0(double weight_n, double dynamic_pressure_pa, double area_m2,
                         double theta0_rad);
[[nodiscard]] double cz0(double weight_n, double dynamic_pressure_pa, double area_m2,
                         double theta0_rad);

// Eq 77-78 with W/g = m, and the radii of gyration K^2 (paper III.E).
[[nodiscard]] double mu_c(double mass_kg, double density_kg_m3, double area_m2, double chord_m);
[[nodiscard]] double mu_b(double mass_kg, double density_kg_m3, double area_m2, double span_m);

// True when C1 of either system cannot be inverted (zero mass or inertia).
[[nodiscard]] bool symmetric_c1_singular(const SymmetricDerivatives& d,
                                         const ReferenceQuantities& r);
[[nodiscard]] bool asymmetric_c1_singular(const AsymmetricDerivatives& d,
                                          const ReferenceQuantities& r);

}  // namespace tandem::dynamics
