#include "disciplines/wing/flight_condition.hpp"

namespace tandem::wing {

FlightCondition flight_condition(const FlightConditionInput& input) {
  const aero::IsaState air = aero::isa(input.altitude_m);
  return {.air = air,
          .mach = input.cruise_speed_m_s / air.speed_of_sound_m_s,
          .cruise_dynamic_pressure_pa =
              aero::dynamic_pressure_pa(air.density_kg_m3, input.cruise_speed_m_s),
          .min_control_speed_m_s = input.min_control_speed_ratio * input.stall_speed_m_s};
}

}  // namespace tandem::wing
