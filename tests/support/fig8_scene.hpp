#pragma once

// The scene of the paper's Fig. 8 ("h1 needs a helical motion to fly upward", h2 climbs straight over),
// built from the two heuristics' definitions (docs/benchmarks.md, Local, derives it and reports the
// variants):
// - the climb slope is the paper's 0.2: mu_max = atan(0.2), sin(mu_max) = 0.196;
// - a wall 1 m thick, 4 m higher than the start, 40 m ahead, 100 m wide (no way round it within the
//   search's reach), and the goal 19 m behind it at the start's altitude and heading;
// - every state that clears the wall (dz >= 4 m at a horizontal distance l <= 20 m from the goal) has
//   dz / l >= sin(mu_max), so h1 adds a helix turn (2 pi Rh,min = 126 m) to it, more than any loop in
//   front of the wall costs; h2's vertical Dubins term (radius Rv,min, no slope limit) adds about a metre;
// - the way straight over is still flyable thanks to the goal's 3 m tolerance: from 54 m down to 53 m
//   over 19 m, including the pitch-over.
// The aircraft starts level at (0, 0, 50) heading +x; the goal is level at (60, 0, 50) heading +x.

#include "slalom/planning/aircraft_limits.hpp"
#include "slalom/planning/aircraft_state.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace slalom::test {

struct Fig8Scene {
  Eigen::Vector3d wall_min{40, -50, 0}, wall_max{41, 50, 54};
  Eigen::Vector3d start{0, 0, 50};
  Eigen::Vector3d goal{60, 0, 50};
};

// Both searches reach the goal well within this (h1 ~51,000, h2 ~37,000 expansions).
constexpr std::uint64_t kFig8MaxExpansions = 100000;

inline planning::AircraftLimits fig8_limits() {
  planning::AircraftLimits limits;
  limits.max_climb = std::atan(0.2);
  return limits;
}

// How a path passed the wall: the most it climbed above the start, the farthest it went sideways (over
// `points`, middle points included) and the largest heading change from the start's (over `states`).
struct Fig8Passage {
  double climb_m = 0.0, lateral_m = 0.0, turn_deg = 0.0;
};
inline Fig8Passage fig8_passage(const Fig8Scene& scene, const std::vector<Eigen::Vector3d>& points,
                                const std::vector<planning::AircraftState>& states) {
  Fig8Passage out;
  for (const auto& p : points) {
    out.climb_m = std::max(out.climb_m, p.z() - scene.start.z());
    out.lateral_m = std::max(out.lateral_m, std::abs(p.y() - scene.start.y()));
  }
  for (const auto& s : states)
    out.turn_deg = std::max(out.turn_deg, std::abs(std::remainder(s.yaw, 2 * std::numbers::pi)) * 180 / std::numbers::pi);
  return out;
}

}  // namespace slalom::test
