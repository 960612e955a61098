#pragma once

// A moving obstacle the user drops while the aircraft flies (the playback's inject tool, moving): it
// appears at `from` at time `appears_at_s` and heads straight for `to` at `speed_mps`, where it stops,
// as a course's motion with one waypoint does. Unknown: the runtime senses it within range and predicts
// it at constant velocity like the course's own moving obstacles. No Qt.

#include "slalom/ui/playback/injectable_world.hpp"

#include "slalom/planning/moving_obstacle.hpp"

#include <Eigen/Core>

#include <cstddef>

namespace slalom::ui {

struct InjectedTraffic {
  InjectedShape shape;  // where it appears: a sphere or box centred on `from`
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  double speed_mps = 1.0;
  double appears_at_s = 0.0;

  Eigen::Vector3d from() const;
  // The planner's motion of it: the one that reaches `from` at appears_at_s going towards `to`
  // (ObstacleMotion starts at t = 0), so that from then on it is exactly where the runtime meets it.
  planning::ObstacleMotion motion() const;
  planning::MovingObstacle as_traffic(std::size_t id) const;
  InjectedShape shape_at(double t) const;  // the shape moved to where it is at t (at `from` before it appears)
  friend bool operator==(const InjectedTraffic&, const InjectedTraffic&) = default;
};

}  // namespace slalom::ui
