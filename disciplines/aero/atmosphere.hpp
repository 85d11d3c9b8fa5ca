#pragma once

// International Standard Atmosphere, troposphere (ICAO Doc 7488): the cruise condition of the
// paper (1000 m). SI units.
namespace tandem::aero {

// Sea-level constants and the troposphere lapse rate of the ISA.
inline constexpr double kIsaSeaLevelTemperatureK = 288.15;
inline constexpr double kIsaSeaLevelPressurePa = 101325.0;
inline constexpr double kIsaLapseRateKPerM = 0.0065;
inline constexpr double kIsaGravityM_S2 = 9.80665;  // g0 of the ISA definition
inline constexpr double kAirGasConstantJ_KgK = 287.05287;
inline constexpr double kAirHeatCapacityRatio = 1.4;
// Range of the troposphere model: from the lowest ISA table altitude to the tropopause.
inline constexpr double kIsaMinAltitudeM = -610.0;
inline constexpr double kIsaTropopauseM = 11000.0;

struct IsaState {
  double temperature_k;
  double pressure_pa;
  double density_kg_m3;
  double speed_of_sound_m_s;
};

// ISA state at a geopotential altitude in [kIsaMinAltitudeM, kIsaTropopauseM] m:
// T = T0 - L h, p = p0 (T/T0)^(g0/(R L)), rho = p/(R T), a = sqrt(gamma R T).
// 1000 m: T = 281.65 K, rho = 1.111642 kg/m3, a = 336.434 m/s.
[[nodiscard]] IsaState isa(double altitude_m);

// Dynamic pressure q = rho V^2 / 2, Pa.
[[nodiscard]] double dynamic_pressure_pa(double density_kg_m3, double speed_m_s);

}  // namespace tandem::aero
