#pragma once

#include "slalom/planning/moving_obstacle.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace slalom::planning {

// What the aircraft knows of one moving obstacle: its position and velocity when last sensed.
struct TrafficTrack {
  std::size_t id = 0;
  MovingShape shape;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double sensed_at = 0.0;  // s

  // Constant-velocity prediction (held at the sensed position for times before the sensing).
  Eigen::Vector3d predicted_at(double t) const { return position + velocity * std::max(0.0, t - sensed_at); }
};

// The aircraft's predictions of the moving obstacles it has sensed (paper §V: the local planner avoids
// "small or moving obstacles"). Each sensing replaces the obstacle's track, so the prediction is corrected
// every time it is seen; between sensings it extrapolates at constant velocity, and its uncertainty grows
// with how far ahead it reaches.
class TrafficPrediction {
 public:
  // `drift_mps`: how fast the uncertainty of a prediction grows, m per s of look-ahead past its sensing.
  TrafficPrediction() = default;
  explicit TrafficPrediction(double drift_mps) : drift_mps_(drift_mps) {}

  void observe(const TrafficTrack& track);
  void forget(std::size_t id);
  const std::vector<TrafficTrack>& tracks() const { return tracks_; }
  bool empty() const { return tracks_.empty(); }
  double drift_mps() const { return drift_mps_; }

  // How far the predicted obstacles may be from where they are predicted at time t.
  double uncertainty(const TrafficTrack& track, double t) const { return drift_mps_ * std::max(0.0, t - track.sensed_at); }
  // The distance from p to the nearest predicted obstacle's surface at time t, less its uncertainty then
  // (negative when inside that); +infinity when nothing is tracked.
  double clearance(const Eigen::Vector3d& p, double t) const;
  // The track that clearance(p, t) comes from, if any (which obstacle a blockage is for).
  std::optional<std::size_t> nearest_id(const Eigen::Vector3d& p, double t) const;

 private:
  double drift_mps_ = 0.1;
  std::vector<TrafficTrack> tracks_;
};

// A sensing of the simulated world at time t from `aircraft`: every moving obstacle that is known, or some
// part of which is within `range`, is observed with its true position and velocity now (not its
// waypoints); a tracked one that should be in view where predicted but is not sensed is dropped (the
// sensor sees that it is not there).
void sense_traffic(std::span<const MovingObstacle> world, const Eigen::Vector3d& aircraft, double range, double t,
                   TrafficPrediction& prediction);

}  // namespace slalom::planning
