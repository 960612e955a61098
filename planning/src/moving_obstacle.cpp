#include "slalom/planning/moving_obstacle.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace slalom::planning {

ObstacleMotion::ObstacleMotion(const Eigen::Vector3d& start, std::vector<Eigen::Vector3d> waypoints, double speed_mps,
                               bool loop)
    : speed_(speed_mps), loop_(loop) {
  assert(!waypoints.empty() && speed_mps > 0.0);
  points_.push_back(start);
  points_.insert(points_.end(), waypoints.begin(), waypoints.end());
  if (loop_) points_.push_back(start);
  arc_.push_back(0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) arc_.push_back(arc_.back() + (points_[i] - points_[i - 1]).norm());
}

std::optional<ObstacleMotion::OnLeg> ObstacleMotion::leg_at(double t) const {
  const double total = arc_.back();
  if (!(t > 0.0) || !(total > 0.0)) return std::nullopt;
  double s = t * speed_;
  if (loop_) s = std::fmod(s, total);
  else if (s >= total) return std::nullopt;
  // The last leg whose start is at or before s (zero-length legs are skipped over).
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const std::size_t leg = std::min<std::size_t>(static_cast<std::size_t>(it - arc_.begin()) - 1, arc_.size() - 2);
  return OnLeg{leg, s - arc_[leg]};
}

Eigen::Vector3d ObstacleMotion::position_at(double t) const {
  const auto on = leg_at(t);
  if (!on) return t > 0.0 ? points_.back() : points_.front();
  const Eigen::Vector3d& a = points_[on->leg];
  const Eigen::Vector3d& b = points_[on->leg + 1];
  const double length = arc_[on->leg + 1] - arc_[on->leg];
  return length > 0.0 ? Eigen::Vector3d(a + (b - a) * (on->along / length)) : a;
}

Eigen::Vector3d ObstacleMotion::velocity_at(double t) const {
  const auto on = leg_at(t);
  if (!on) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d d = points_[on->leg + 1] - points_[on->leg];
  const double length = d.norm();
  return length > 0.0 ? Eigen::Vector3d(d * (speed_ / length)) : Eigen::Vector3d::Zero();
}

double MovingShape::distance(const Eigen::Vector3d& p, const Eigen::Vector3d& centre) const {
  if (kind == Kind::sphere) return std::max(0.0, (p - centre).norm() - radius);
  const Eigen::Vector3d outside = ((p - centre).cwiseAbs() - half_extent).cwiseMax(0.0);
  return outside.norm();
}

}  // namespace slalom::planning
