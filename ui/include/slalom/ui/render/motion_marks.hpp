#pragma once

// What the view draws of moving obstacles besides the obstacles themselves: each one's path (from where
// the file puts it through its waypoints, and back to the start when it loops) and, for the selected
// one, its waypoints as handles the select tool drags. Plain data, no GL.

#include "slalom/scene/course.hpp"
#include "slalom/scene/item_ref.hpp"
#include "slalom/ui/render/render_scene.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace slalom::ui {

// Opaque: the view's framebuffer alpha reaches the window compositor, so a translucent line is tinted.
inline const Eigen::Vector4f kMotionPathRgba{1.0f, 0.85f, 0.35f, 1.0f};
inline const Eigen::Vector4f kWaypointHandleRgba{0.25f, 0.85f, 1.0f, 1.0f};  // the selection's colour
inline constexpr float kWaypointHandlePx = 12.0f;

// The centre of a box or sphere (what a motion moves); a mesh's translate.
Eigen::Vector3d obstacle_centre(const scene::Obstacle& obstacle);
// The points the obstacle's centre moves through, in order; empty for a fixed obstacle.
std::vector<Eigen::Vector3d> motion_path(const scene::Obstacle& obstacle);
// The waypoints of the selected obstacle, when it moves: the handles, by waypoint index.
std::vector<Eigen::Vector3d> waypoint_handles(const scene::Course& course, std::optional<scene::ItemRef> selection);

struct MotionMarks {
  std::vector<Polyline> paths;
  std::vector<Eigen::Vector3f> handles;
};
MotionMarks motion_marks(const scene::Course& course, std::optional<scene::ItemRef> selection);

// `overlays` with the marks drawn over them (the handles as points of their own colour).
Overlays with_marks(Overlays overlays, const MotionMarks& marks);

}  // namespace slalom::ui
