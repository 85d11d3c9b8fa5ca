#include "disciplines/dynamics/state_space.hpp"

#include <cmath>

namespace tandem::dynamics {

namespace {

Eigen::Matrix4d symmetric_c1(const SymmetricDerivatives& d, const ReferenceQuantities& r) {
  const double t = r.chord_m / r.V0_m_s;
  Eigen::Matrix4d c1 = Eigen::Matrix4d::Zero();
  c1(0, 0) = -2.0 * r.muc * t;
  c1(0, 1) = d.CXadot * t;
  c1(1, 1) = (d.CZadot - 2.0 * r.muc) * t;
  c1(2, 2) = -t;
  c1(3, 1) = d.Cmadot * t;
  c1(3, 3) = -2.0 * r.muc * r.KY2 * t;
  return c1;
}

Eigen::Matrix4d asymmetric_c1(const AsymmetricDerivatives& d, const ReferenceQuantities& r) {
  const double t = r.span_m / r.V0_m_s;
  Eigen::Matrix4d c1 = Eigen::Matrix4d::Zero();
  c1(0, 0) = (d.CYbdot - 2.0 * r.mub) * t;
  c1(1, 1) = -0.5 * t;
  c1(2, 2) = -4.0 * r.mub * r.KX2 * t;
  c1(2, 3) = 4.0 * r.mub * r.KXZ * t;
  c1(3, 0) = d.Cnbdot * t;
  c1(3, 2) = 4.0 * r.mub * r.KXZ * t;
  c1(3, 3) = -4.0 * r.mub * r.KZ2 * t;
  return c1;
}

Eigen::Matrix4d asymmetric_c2(const AsymmetricDerivatives& d, const ReferenceQuantities& r) {
  Eigen::Matrix4d c2;                             // Eq 71
  c2 << d.CYb, r.CL, d.CYp, d.CYr - 4.0 * r.mub,  //
      0.0, 0.0, 1.0, 0.0,                         //
      d.Clb, 0.0, d.Clp, d.Clr,                   //
      d.Cnb, 0.0, d.Cnp, d.Cnr;
  return c2;
}

bool singular(const Eigen::Matrix4d& c1) {
  const double scale = c1.cwiseAbs().maxCoeff();
  return !(scale > 0.0) || !std::isfinite(scale) ||
         !(std::abs(c1.determinant()) > 1e-14 * std::pow(scale, 4));
}

}  // namespace

StateSpace symmetric_state_space(const SymmetricDerivatives& d, const ReferenceQuantities& r) {
  const Eigen::Matrix4d c1 = symmetric_c1(d, r);
  Eigen::Matrix4d c2;                             // Eq 68
  c2 << d.CXu, d.CXa, d.CZ0, d.CXq,               //
      d.CZu, d.CZa, -d.CX0, d.CZq + 2.0 * r.muc,  //
      0.0, 0.0, 0.0, 1.0,                         //
      d.Cmu, d.Cma, 0.0, d.Cmq;
  Eigen::Vector4d c3(d.CXde, d.CZde, 0.0, d.Cmde);               // Eq 69
  const Eigen::Matrix4d c1_inverse = c1.inverse();               // closed form for 4 x 4
  return {-c1_inverse * c2, Eigen::MatrixXd(-c1_inverse * c3)};  // Eq 74
}

StateSpace asymmetric_state_space(const AsymmetricDerivatives& d, const ReferenceQuantities& r) {
  Eigen::Matrix<double, 4, 2> c3;  // Eq 72
  c3 << d.CYda, d.CYdr, 0.0, 0.0, d.Clda, d.Cldr, d.Cnda, d.Cndr;
  const Eigen::Matrix4d c1_inverse = asymmetric_c1(d, r).inverse();  // closed form for 4 x 4
  return {-c1_inverse * asymmetric_c2(d, r), Eigen::MatrixXd(-c1_inverse * c3)};  // Eq 74
}

Eigen::Matrix4d asymmetric_system_matrix(const AsymmetricDerivatives& d,
                                         const ReferenceQuantities& r) {
  return -asymmetric_c1(d, r).inverse() * asymmetric_c2(d, r);  // Eq 74
}

double cx0(double weight_n, double dynamic_pressure_pa, double area_m2, double theta0_rad) {
  return weight_n * std::sin(theta0_rad) / (dynamic_pressure_pa * area_m2);  // Eq 75
}

double cz0(double weight_n, double dynamic_pressure_pa, double area_m2, double theta0_rad) {
  return -weight_n * std::cos(theta0_rad) / (dynamic_pressure_pa * area_m2);  // Eq 76
}

double mu_c(double mass_kg, double density_kg_m3, double area_m2, double chord_m) {
  return mass_kg / (density_kg_m3 * area_m2 * chord_m);  // Eq 77
}

double mu_b(double mass_kg, double density_kg_m3, double area_m2, double span_m) {
  return mass_kg / (density_kg_m3 * area_m2 * span_m);  // Eq 78
}

bool symmetric_c1_singular(const SymmetricDerivatives& d, const ReferenceQuantities& r) {
  return singular(symmetric_c1(d, r));
}

bool asymmetric_c1_singular(const AsymmetricDerivatives& d, const ReferenceQuantities& r) {
  return singular(asymmetric_c1(d, r));
}

}  // namespace tandem::dynamics
