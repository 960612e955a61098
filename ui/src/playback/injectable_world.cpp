#include "slalom/ui/playback/injectable_world.hpp"

#include "slalom/scene/shape_geometry.hpp"

#include <algorithm>

namespace slalom::ui {

double distance(const InjectedShape& shape, const Eigen::Vector3d& p) {
  return std::visit([&](const auto& s) { return scene::distance(s, p); }, shape);
}

InjectableWorld::InjectableWorld(scene::Environment environment)
    : environment_(std::move(environment)),
      sensed_shapes_(environment_.environment().world()),
      known_(environment_.known(), sensed_shapes_) {}

void InjectableWorld::inject(const InjectedShape& shape) {
  const std::lock_guard lock(mutex_);
  queue_.push_back(shape);
}

std::vector<InjectedObstacle> InjectableWorld::injected() const {
  const std::lock_guard lock(mutex_);
  std::vector<InjectedObstacle> out = obstacles_;
  for (const InjectedShape& s : queue_) out.push_back({s, false});
  return out;
}

bool InjectableWorld::sense(const Eigen::Vector3d& position, double range) {
  bool changed = environment_.sense(position, range);
  const std::lock_guard lock(mutex_);
  for (const InjectedShape& s : queue_) obstacles_.push_back({s, false});
  queue_.clear();
  for (InjectedObstacle& o : obstacles_) {
    if (o.sensed || distance(o.shape, position) > range) continue;
    o.sensed = true;
    std::visit([&](const auto& s) { sensed_shapes_.add(s); }, o.shape);
    changed = true;
  }
  return changed;
}

bool InjectableWorld::Known::point_free(const Eigen::Vector3d& p) const {
  return environment_->point_free(p) && injected_->point_free(p);
}

double InjectableWorld::Known::clearance(const Eigen::Vector3d& p, double max_distance) const {
  return std::min(environment_->clearance(p, max_distance), injected_->clearance(p, max_distance));
}

bool InjectableWorld::Known::segment_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const {
  return environment_->segment_free(a, b, margin) && injected_->segment_free(a, b, margin);
}

}  // namespace slalom::ui
