#include "slalom/ui/render/motion_marks.hpp"

#include <algorithm>

namespace slalom::ui {

Eigen::Vector3d obstacle_centre(const scene::Obstacle& obstacle) {
  if (const auto* box = std::get_if<scene::BoxShape>(&obstacle.shape)) return (box->min + box->max) / 2.0;
  if (const auto* sphere = std::get_if<scene::SphereShape>(&obstacle.shape)) return sphere->center;
  return std::get<scene::MeshShape>(obstacle.shape).translate;
}

std::vector<Eigen::Vector3d> motion_path(const scene::Obstacle& obstacle) {
  if (!obstacle.motion) return {};
  std::vector<Eigen::Vector3d> path{obstacle_centre(obstacle)};
  path.insert(path.end(), obstacle.motion->waypoints.begin(), obstacle.motion->waypoints.end());
  if (obstacle.motion->loop) path.push_back(path.front());
  return path;
}

std::vector<Eigen::Vector3d> waypoint_handles(const scene::Course& course, std::optional<scene::ItemRef> selection) {
  if (!selection || selection->kind != scene::ItemRef::Kind::obstacle || selection->index < 0 ||
      selection->index >= static_cast<int>(course.obstacles.size()))
    return {};
  const scene::Obstacle& o = course.obstacles[static_cast<std::size_t>(selection->index)];
  return o.motion ? o.motion->waypoints : std::vector<Eigen::Vector3d>{};
}

MotionMarks motion_marks(const scene::Course& course, std::optional<scene::ItemRef> selection) {
  MotionMarks marks;
  for (const scene::Obstacle& o : course.obstacles) {
    const std::vector<Eigen::Vector3d> path = motion_path(o);
    if (path.size() < 2) continue;
    Polyline line{{}, kMotionPathRgba};
    for (const Eigen::Vector3d& p : path) line.points.push_back(p.cast<float>());
    marks.paths.push_back(std::move(line));
  }
  for (const Eigen::Vector3d& w : waypoint_handles(course, selection)) marks.handles.push_back(w.cast<float>());
  return marks;
}

Overlays with_marks(Overlays overlays, const MotionMarks& marks) {
  overlays.polylines.insert(overlays.polylines.end(), marks.paths.begin(), marks.paths.end());
  if (marks.handles.empty()) return overlays;
  if (overlays.point_rgba.empty()) overlays.point_rgba.assign(overlays.points.size(), Eigen::Vector4f(1, 1, 1, 1));
  overlays.points.insert(overlays.points.end(), marks.handles.begin(), marks.handles.end());
  overlays.point_rgba.insert(overlays.point_rgba.end(), marks.handles.size(), kWaypointHandleRgba);
  if (overlays.points.size() == marks.handles.size()) overlays.point_size_px = kWaypointHandlePx;
  return overlays;
}

}  // namespace slalom::ui
