#pragma once

// The names of the stability and control derivatives (paper Table 5) and of the reference
// quantities of the equations of motion, mapped onto the dynamics structs. Every discipline that
// produces or reads them by name ("derivatives.<key>", "dynamics.<key>") uses these tables.
#include <cstddef>
#include <vector>

#include "core/bounds.hpp"
#include "core/component.hpp"
#include "disciplines/dynamics/state_space.hpp"

namespace tandem::dynamics {

struct SymmetricKey {
  const char* key;
  double SymmetricDerivatives::*member;
};

struct AsymmetricKey {
  const char* key;
  double AsymmetricDerivatives::*member;
};

struct ReferenceKey {
  const char* key;
  const char* unit;
  const char* description;
  Bounds bounds;
  double ReferenceQuantities::*member;
};

inline const SymmetricKey kSymmetricKeys[] = {
    {"CXu", &SymmetricDerivatives::CXu},       {"CXa", &SymmetricDerivatives::CXa},
    {"CXadot", &SymmetricDerivatives::CXadot}, {"CXq", &SymmetricDerivatives::CXq},
    {"CXde", &SymmetricDerivatives::CXde},     {"CX0", &SymmetricDerivatives::CX0},
    {"CZu", &SymmetricDerivatives::CZu},       {"CZa", &SymmetricDerivatives::CZa},
    {"CZadot", &SymmetricDerivatives::CZadot}, {"CZq", &SymmetricDerivatives::CZq},
    {"CZde", &SymmetricDerivatives::CZde},     {"CZ0", &SymmetricDerivatives::CZ0},
    {"Cmu", &SymmetricDerivatives::Cmu},       {"Cma", &SymmetricDerivatives::Cma},
    {"Cmadot", &SymmetricDerivatives::Cmadot}, {"Cmq", &SymmetricDerivatives::Cmq},
    {"Cmde", &SymmetricDerivatives::Cmde}};

inline const AsymmetricKey kAsymmetricKeys[] = {
    {"CYb", &AsymmetricDerivatives::CYb},       {"CYbdot", &AsymmetricDerivatives::CYbdot},
    {"CYp", &AsymmetricDerivatives::CYp},       {"CYr", &AsymmetricDerivatives::CYr},
    {"CYda", &AsymmetricDerivatives::CYda},     {"CYdr", &AsymmetricDerivatives::CYdr},
    {"Clb", &AsymmetricDerivatives::Clb},       {"Clp", &AsymmetricDerivatives::Clp},
    {"Clr", &AsymmetricDerivatives::Clr},       {"Clda", &AsymmetricDerivatives::Clda},
    {"Cldr", &AsymmetricDerivatives::Cldr},     {"Cnb", &AsymmetricDerivatives::Cnb},
    {"Cnbdot", &AsymmetricDerivatives::Cnbdot}, {"Cnp", &AsymmetricDerivatives::Cnp},
    {"Cnr", &AsymmetricDerivatives::Cnr},       {"Cnda", &AsymmetricDerivatives::Cnda},
    {"Cndr", &AsymmetricDerivatives::Cndr}};

inline const ReferenceKey kReferenceKeys[] = {
    {"muc", "-", "symmetric relative density m/(rho S c), Eq 77", positive(),
     &ReferenceQuantities::muc},
    {"mub", "-", "asymmetric relative density m/(rho S b), Eq 78", positive(),
     &ReferenceQuantities::mub},
    {"KX2", "-", "Ixx/(m b^2)", positive(), &ReferenceQuantities::KX2},
    {"KY2", "-", "Iyy/(m c^2)", positive(), &ReferenceQuantities::KY2},
    {"KZ2", "-", "Izz/(m b^2)", positive(), &ReferenceQuantities::KZ2},
    {"KXZ", "-", "Ixz/(m b^2)", any_value(), &ReferenceQuantities::KXZ},
    {"CL", "-", "trim lift coefficient C_L,0", any_value(), &ReferenceQuantities::CL},
    {"V0_m_s", "m/s", "trim airspeed", positive(), &ReferenceQuantities::V0_m_s},
    {"chord_m", "m", "reference chord c-bar (Eq 3)", positive(), &ReferenceQuantities::chord_m},
    {"span_m", "m", "reference span b", positive(), &ReferenceQuantities::span_m}};

// A discipline's inputs for the equations of motion (Eq 76-79): one per entry of the key tables
// above, in their order.
struct EquationsOfMotionInputs {
  std::vector<InputId> symmetric, asymmetric, reference;
};

// The derivatives and reference quantities the equations of motion take, read from the inputs.
struct EquationsOfMotion {
  SymmetricDerivatives symmetric;
  AsymmetricDerivatives asymmetric;
  ReferenceQuantities reference;
};

[[nodiscard]] inline EquationsOfMotion read_equations_of_motion(
    const Inputs& in, const EquationsOfMotionInputs& ids) {
  EquationsOfMotion m;
  for (std::size_t i = 0; i < ids.symmetric.size(); ++i)
    m.symmetric.*kSymmetricKeys[i].member = in[ids.symmetric[i]];
  for (std::size_t i = 0; i < ids.asymmetric.size(); ++i)
    m.asymmetric.*kAsymmetricKeys[i].member = in[ids.asymmetric[i]];
  for (std::size_t i = 0; i < ids.reference.size(); ++i)
    m.reference.*kReferenceKeys[i].member = in[ids.reference[i]];
  return m;
}

}  // namespace tandem::dynamics
