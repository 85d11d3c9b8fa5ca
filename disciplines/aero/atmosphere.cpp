#include "disciplines/aero/atmosphere.hpp"

#include <cassert>
#include <cmath>

namespace tandem::aero {

IsaState isa(double altitude_m) {
  assert(altitude_m >= kIsaMinAltitudeM && altitude_m <= kIsaTropopauseM);
  const double temperature_k = kIsaSeaLevelTemperatureK - kIsaLapseRateKPerM * altitude_m;
  const double exponent = kIsaGravityM_S2 / (kAirGasConstantJ_KgK * kIsaLapseRateKPerM);
  const double pressure_pa =
      kIsaSeaLevelPressurePa * std::pow(temperature_k / kIsaSeaLevelTemperatureK, exponent);
  return {.temperature_k = temperature_k,
          .pressure_pa = pressure_pa,
          .density_kg_m3 = pressure_pa / (kAirGasConstantJ_KgK * temperature_k),
          .speed_of_sound_m_s =
              std::sqrt(kAirHeatCapacityRatio * kAirGasConstantJ_KgK * temperature_k)};
}

double dynamic_pressure_pa(double density_kg_m3, double speed_m_s) {
  return 0.5 * density_kg_m3 * speed_m_s * speed_m_s;
}

}  // namespace tandem::aero
