#include "slalom/scene/analytic_space.hpp"

#include "slalom/scene/shape_geometry.hpp"

#include <algorithm>

namespace slalom::scene {

AnalyticSpace::AnalyticSpace(const WorldBounds& world) : world_(world) {}

AnalyticSpace::AnalyticSpace(const Course& course, Include include) : world_(course.world) {
  for (const Obstacle& o : course.obstacles) {
    if ((!o.known && include == Include::known) || o.motion) continue;  // fixed shapes only
    if (const auto* box = std::get_if<BoxShape>(&o.shape)) add(*box);
    else if (const auto* sphere = std::get_if<SphereShape>(&o.shape)) add(*sphere);
  }
}

void AnalyticSpace::add(const BoxShape& box) { boxes_.push_back(box); }
void AnalyticSpace::add(const SphereShape& sphere) { spheres_.push_back(sphere); }

bool AnalyticSpace::point_free(const Eigen::Vector3d& p) const {
  if (!world_.contains(p)) return false;
  return std::none_of(boxes_.begin(), boxes_.end(), [&](const BoxShape& b) { return contains(b, p); }) &&
         std::none_of(spheres_.begin(), spheres_.end(), [&](const SphereShape& s) { return contains(s, p); });
}

double AnalyticSpace::clearance(const Eigen::Vector3d& p, double max_distance) const {
  if (!world_.contains(p)) return 0.0;
  double d = std::min(max_distance, distance_to_boundary(world_, p));
  for (const BoxShape& b : boxes_) d = std::min(d, distance(b, p));
  for (const SphereShape& s : spheres_) d = std::min(d, distance(s, p));
  return d;
}

bool AnalyticSpace::segment_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const {
  // The world is convex, so the swept segment stays margin inside it exactly when both ends do.
  if (!world_.contains(a) || !world_.contains(b)) return false;
  if (distance_to_boundary(world_, a) <= margin || distance_to_boundary(world_, b) <= margin) return false;
  const Eigen::Vector3d lo = a.cwiseMin(b).array() - margin;
  const Eigen::Vector3d hi = a.cwiseMax(b).array() + margin;
  for (const BoxShape& box : boxes_) {
    const bool near = (box.min.array() <= hi.array()).all() && (box.max.array() >= lo.array()).all();
    if (near && segment_distance(box, a, b) <= margin) return false;
  }
  for (const SphereShape& s : spheres_) {
    if (segment_distance(s, a, b) <= margin) return false;
  }
  return true;
}

}  // namespace slalom::scene
