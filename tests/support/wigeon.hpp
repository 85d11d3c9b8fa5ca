#pragma once

// The Wigeon numbers the tests share, each once, with its source: the paper (Schoser,
// Cuadrat-Grzybowski, Castro, AIAA SciTech 2022) and shared/reference/wigeon.md ("reference"),
// which gives the inputs of the 2021 design code that the paper does not print. The values are
// quoted as published (to their printed digits); a test states the tolerance its digits allow.
// Also here: the shipped Wigeon configs and the one way the tests read them.
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_cli.hpp"

namespace tandem::testing::wigeon {

// --- Mass and flight condition (reference section 1 and 2) ---

// Paper Table 1.
inline constexpr double kMtom_kg = 2790.1;
inline constexpr double kOem_kg = 1428.9;
// The design code's MTOM without contingency, at which the paper's Table 5 was evaluated
// (reference section 2: the downwash and C_m_alpha of Table 5 reproduce only at this mass).
inline constexpr double kTable5Mass_kg = 2793.79;
// The design code's MTOM with contingency, at which the reference evaluates the class-II mass
// laws (reference sections 5.1, 5.2).
inline constexpr double kContingencyMass_kg = 3024.80;
// The CG of the Table 5 derivatives (paper III.D, reference section 1).
inline constexpr double kTable5XCg_m = 2.604;
inline constexpr double kZCg_m = 0.70;
// Paper Fig 2 / reference section 1 calibration: the envelope of the loading states.
inline constexpr double kCgFwd_m = 2.541;
inline constexpr double kCgAft_m = 2.609;
// ISA at 1000 m as the design code printed it (R = 287): reference section 1.
inline constexpr double kCruiseDensity_kg_m3 = 1.11162;
inline constexpr double kCruiseMach = 0.21458;
inline constexpr double kCruiseSpeed_m_s = 72.18676;
inline constexpr double kGravity_m_s2 = 9.80665;

// --- Wings, front and rear identical (reference section 1) ---

inline constexpr double kWingArea_m2 = 9.910671;        // each wing
inline constexpr double kTotalWingArea_m2 = 19.821342;  // 2 x kWingArea_m2 (reference: 19.82134)
inline constexpr double kWingSpan_m = 8.209297;
inline constexpr double kWingAspectRatio = 6.8;
inline constexpr double kWingTaper = 0.45;
inline constexpr double kWingMac_m = 1.265148;
inline constexpr double kWingRootChord_m = 1.665172;
inline constexpr double kAirfoilLiftSlope_per_rad = 6.028232;
inline constexpr double kAirfoilZeroLiftDrag = 0.00347;
inline constexpr double kWingMomentCoefficientAc = -0.002867;
inline constexpr double kWingZeroLiftDrag = 0.0085589;
inline constexpr double kOswaldFactor = 0.65;
inline constexpr double kLiftSlopeEfficiency = 0.95;        // Eq 10's eta
inline constexpr double kWingLiftSlope_per_rad = 4.416021;  // Eq 10 with the inputs above
inline constexpr double kCruiseLiftCoefficient = 0.515839;  // each wing
inline constexpr double kFrontMaxLiftCoefficient = 1.90449;
inline constexpr double kRearMaxLiftCoefficient = 1.25697;
inline constexpr double kFrontXAc_m = 0.5;
inline constexpr double kRearXAc_m = 6.1;
inline constexpr double kFrontZ_m = 0.3;
inline constexpr double kRearZ_m = 1.705;  // the fuselage top
// Eq 6 + Eq 7 at kTable5Mass_kg with P = 13627.72 W per engine (reference section 1).
inline constexpr double kShaftPowerPerEngine_w = 13627.72;
inline constexpr double kDownwashGradient = 0.37162;

// --- Fuselage (reference section 1) ---

inline constexpr double kFuselageLength_m = 7.348879;
inline constexpr double kFuselageWidth_m = 1.38;
inline constexpr double kFuselageHeight_m = 1.705;

// --- Control surfaces (reference section 1) ---

inline constexpr double kElevonSpanRatio = 0.868;
inline constexpr double kElevonEffectiveness = 0.449666;
inline constexpr double kAileronEffectiveness = 0.292175;
inline constexpr double kAileronInnerEdgeFraction = 0.470294;  // of b/2; outer edge 0.99 b/2

// --- The shipped configs ---

// configs/wigeon.json: the self-consistent Wigeon every integration test converges.
inline std::string config_path() { return source_path("configs/wigeon.json"); }
// configs/eval/<discipline>.json: a discipline's stand-alone Wigeon example.
inline std::string eval_path(const std::string& discipline) {
  return source_path("configs/eval/" + discipline + ".json");
}

// A JSON file of the source tree, parsed.
inline nlohmann::json read_json(const std::string& path) {
  return nlohmann::json::parse(read_file(path));
}

// configs/wigeon.json as it is on disk (no "extends" to resolve).
inline nlohmann::json config() { return read_json(config_path()); }

// A discipline's eval example with `changes` merged in (RFC 7386: null deletes a key).
inline nlohmann::json eval_example(const std::string& discipline,
                                   const nlohmann::json& changes = nlohmann::json::object()) {
  nlohmann::json json = read_json(eval_path(discipline));
  json.merge_patch(changes);
  return json;
}

}  // namespace tandem::testing::wigeon
