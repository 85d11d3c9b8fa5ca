#pragma once

// The landing-gear tests' shared constant (test_landing_gear.cpp,
// test_landing_gear_component.cpp).
#include <numbers>

namespace tandem::testing::gear_fixtures {

inline constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace tandem::testing::gear_fixtures
