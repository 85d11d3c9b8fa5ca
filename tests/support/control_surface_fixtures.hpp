#pragma once

// The control-surface tests' shared pieces (test_control_surfaces.cpp, test_aileron.cpp): the
// Wigeon wing, the eval examples, and the evaluation of a section by one discipline.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "disciplines/tail/aileron.hpp"
#include "tests/support/discipline_eval.hpp"
#include "tests/support/wigeon.hpp"

namespace tandem::testing::control_surfaces {

using namespace tandem::tail;
using namespace tandem::testing::wigeon;

inline constexpr double kDeg = std::numbers::pi / 180.0;

// The Wigeon wing, both wings identical (tests/support/wigeon.hpp).
inline const RollWing kWing{.area_m2 = kWingArea_m2,
                            .span_m = kWingSpan_m,
                            .root_chord_m = kWingRootChord_m,
                            .taper = kWingTaper,
                            .lift_slope_per_rad = kWingLiftSlope_per_rad,
                            .airfoil_lift_slope_per_rad = kAirfoilLiftSlope_per_rad,
                            .airfoil_zero_lift_drag = kAirfoilZeroLiftDrag};

inline const std::string kElevonPath = eval_path("elevon");
inline const std::string kAileronPath = eval_path("aileron");
inline const std::string kGivenEdgePath = eval_path("aileron_given_edge");

inline nlohmann::json example(const std::string& path,
                              const nlohmann::json& changes = nlohmann::json::object()) {
  nlohmann::json json = read_json(path);
  json.merge_patch(changes);
  return json;
}

using tandem::testing::evaluate;
using tandem::testing::Evaluated;
using tandem::testing::input_error;

}  // namespace tandem::testing::control_surfaces
