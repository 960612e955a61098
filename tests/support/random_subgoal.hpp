#pragma once

// A subgoal for the local planner that is reachable by construction: the end of a walk of 10-15 random
// primitives from `start`, every segment of which the space accepts (else none, and the caller draws
// again). Shared by the local-search tests and `slalom-bench local`.

#include "slalom/planning/local_goal.hpp"
#include "slalom/planning/primitive_table.hpp"
#include "slalom/planning/space_query.hpp"

#include <optional>
#include <random>

namespace slalom::test {

inline std::optional<planning::LocalGoal> random_subgoal(std::mt19937_64& rng, const planning::PrimitiveTable& table,
                                                         const planning::SpaceQuery& space,
                                                         const planning::AircraftState& start) {
  const int steps = 10 + static_cast<int>(rng() % 6);
  planning::AircraftState s = start;
  for (int i = 0; i < steps; ++i) {
    const auto& entry = table.at(s.roll, s.pitch);
    const planning::MotionPrimitive& m = entry[rng() % entry.size()];
    Eigen::Vector3d prev = s.position;
    for (const auto& p : world_points(m, s)) {
      if (!space.segment_free(prev, p, 0.0)) return std::nullopt;
      prev = p;
    }
    s = apply(m, s);
  }
  planning::LocalGoal goal;
  goal.pose = {s.position, s.yaw, s.pitch};
  return goal;
}

}  // namespace slalom::test
