#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <vector>

namespace slalom::planning {

// Where a moving obstacle's reference point (a sphere's or box's centre) is over time: from `start` in
// straight lines at constant `speed` through the waypoints; with `loop` back to the start and round again,
// else it stays at the last waypoint (course-format.md, "motion").
class ObstacleMotion {
 public:
  // At least one waypoint, speed > 0 (validated by scene/).
  ObstacleMotion(const Eigen::Vector3d& start, std::vector<Eigen::Vector3d> waypoints, double speed_mps, bool loop);

  Eigen::Vector3d position_at(double t) const;
  Eigen::Vector3d velocity_at(double t) const;  // zero once stopped (and at t < 0)
  const Eigen::Vector3d& start() const { return points_.front(); }
  double speed() const { return speed_; }

 private:
  // The leg the obstacle is on at t (index into points_) and the metres travelled along it.
  struct OnLeg {
    std::size_t leg;
    double along;
  };
  std::optional<OnLeg> leg_at(double t) const;  // nullopt: stopped at the end (or before the start)

  std::vector<Eigen::Vector3d> points_;  // start, the waypoints, and the start again when looping
  std::vector<double> arc_;              // arc length at each point
  double speed_;
  bool loop_;
};

// The shape of a moving obstacle about its reference point: a sphere of `radius` or an axis-aligned box
// of `half_extent`.
struct MovingShape {
  enum class Kind { sphere, box } kind = Kind::sphere;
  double radius = 1.0;
  Eigen::Vector3d half_extent = Eigen::Vector3d::Ones();

  static MovingShape sphere(double radius) { return {Kind::sphere, radius, Eigen::Vector3d::Zero()}; }
  static MovingShape box(const Eigen::Vector3d& half_extent) { return {Kind::box, 0.0, half_extent}; }

  // Distance from p to the surface of the shape placed at `centre`; 0 inside.
  double distance(const Eigen::Vector3d& p, const Eigen::Vector3d& centre) const;
  double bounding_radius() const { return kind == Kind::sphere ? radius : half_extent.norm(); }
};

// A moving obstacle of the simulated world, as the runtime flies among it: what the aircraft may sense of
// it is its position and velocity now.
struct MovingObstacle {
  std::size_t id = 0;  // the course's obstacle index, for reports
  MovingShape shape;
  ObstacleMotion motion;
  bool known = false;  // sensed from the start at any range
};

}  // namespace slalom::planning
