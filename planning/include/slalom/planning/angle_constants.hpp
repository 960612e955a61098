#pragma once

#include <numbers>

namespace slalom::planning {

inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace slalom::planning
