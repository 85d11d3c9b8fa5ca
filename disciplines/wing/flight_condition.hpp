#pragma once

#include "disciplines/aero/atmosphere.hpp"

// The flight condition every cruise discipline shares: ISA air at the cruise altitude, Mach,
// dynamic pressure, and the minimum control speed (paper Table 1-2). SI units.
namespace tandem::wing {

struct FlightConditionInput {
  double altitude_m;  // ISA troposphere
  double cruise_speed_m_s;
  double stall_speed_m_s;
  double min_control_speed_ratio;  // V_MC / V_stall, 1.2 in paper Table 2
};

struct FlightCondition {
  aero::IsaState air;
  double mach;
  double cruise_dynamic_pressure_pa;
  double min_control_speed_m_s;
};

[[nodiscard]] FlightCondition flight_condition(const FlightConditionInput& input);

}  // namespace tandem::wing
