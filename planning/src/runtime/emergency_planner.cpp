#include "slalom/planning/runtime/emergency_planner.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace slalom::planning::runtime {
namespace {

constexpr double kSpacing = 2.0;  // m between checked points of the straight run and the circle

}  // namespace

EmergencyPlanner::EmergencyPlanner(const AircraftModel& model, double margin, double clearance_cap)
    : model_(model.clone()), margin_(margin), cap_(clearance_cap) {
  assert(clearance_cap > margin);
}

LoiterPlan EmergencyPlanner::plan(const AircraftState& from, const SpaceQuery& known,
                                  const TrafficPrediction* traffic) const {
  const AircraftLimits limits = model_->limits();
  const bool moving = traffic != nullptr && !traffic->empty();
  // Clearance of a point reached at time t: from the map, and from the predicted traffic then.
  const auto clearance_at = [&](const Eigen::Vector3d& p, double t) {
    const double c = known.clearance(p, cap_);
    return moving ? std::min(c, traffic->clearance(p, t)) : c;
  };
  LoiterPlan best;
  best.from = from;
  best.clearance = -1.0;

  // Level off and roll out with the model itself, so this part is exactly what the aircraft can fly.
  const auto model = model_->clone();
  model->reset(from);
  std::vector<Eigen::Vector3d> level_off{from.position};
  double level_min = clearance_at(from.position, from.time);
  for (int i = 0; i < 40 && (std::abs(model->state().pitch) > 1e-3 || std::abs(model->state().roll) > 1e-4); ++i) {
    model->advance({.roll = 0.0, .pitch = 0.0, .speed = limits.speed}, 0.5);
    level_off.push_back(model->state().position);
    level_min = std::min(level_min, clearance_at(model->state().position, model->state().time));
  }
  level_min = std::min(level_min, cap_);
  best.queries = level_off.size();
  const Eigen::Vector3d p0 = model->state().position;
  const double t0 = model->state().time;
  const double yaw0 = model->state().yaw;
  const Eigen::Vector3d ahead(std::cos(yaw0), std::sin(yaw0), 0.0), left(-std::sin(yaw0), std::cos(yaw0), 0.0);
  double level_length = 0.0;
  for (std::size_t i = 1; i < level_off.size(); ++i) level_length += (level_off[i] - level_off[i - 1]).norm();

  const double rh = limits.min_turn_radius;
  for (const double run : {0.0, 1.0, 2.0, 3.0, 4.0}) {
    for (const double radius_factor : {1.25, 2.0}) {
      for (const bool turn_left : {true, false}) {
        const double straight = run * rh, radius = radius_factor * rh;
        const Eigen::Vector3d q = p0 + ahead * straight;
        const Eigen::Vector3d centre = q + (turn_left ? left : Eigen::Vector3d(-left)) * radius;
        std::vector<Eigen::Vector3d> points;
        const int n_straight = static_cast<int>(std::ceil(straight / kSpacing));
        for (int i = 1; i <= n_straight; ++i) points.push_back(p0 + ahead * (straight * i / n_straight));
        const int n_circle = static_cast<int>(std::ceil(2 * std::numbers::pi * radius / kSpacing));
        const double a0 = std::atan2(q.y() - centre.y(), q.x() - centre.x());
        for (int i = 1; i <= n_circle; ++i) {
          const double a = a0 + (turn_left ? 1.0 : -1.0) * 2 * std::numbers::pi * i / n_circle;
          points.emplace_back(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a), q.z());
        }
        double smallest = level_min;
        double arc = 0.0;  // flown at the cruise speed from p0
        for (std::size_t i = 0; i < points.size(); ++i) {
          arc += (points[i] - (i == 0 ? p0 : points[i - 1])).norm();
          smallest = std::min(smallest, clearance_at(points[i], t0 + arc / limits.speed));
          ++best.queries;
          if (smallest <= best.clearance) break;  // cannot beat the best any more
        }
        if (smallest <= best.clearance) continue;
        best.path = level_off;
        best.path.insert(best.path.end(), points.begin(), points.begin() + n_straight);
        for (int lap = 0; lap < 2; ++lap) best.path.insert(best.path.end(), points.begin() + n_straight, points.end());
        best.approach_length = level_length + straight;
        best.centre = centre;
        best.radius = radius;
        best.left = turn_left;
        best.clearance = smallest;
      }
    }
  }
  // Points are kSpacing apart: a clearance above margin + kSpacing / 2 at each keeps the segments clear.
  best.safe = best.clearance > margin_ + kSpacing / 2;
  return best;
}

}  // namespace slalom::planning::runtime
