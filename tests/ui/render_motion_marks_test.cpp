// What the view draws of moving obstacles besides the shapes: paths and the selected one's handles.
#include "slalom/ui/render/motion_marks.hpp"

#include <gtest/gtest.h>

namespace slalom::ui {
namespace {

using scene::ItemRef;

scene::Course moving_course() {
  scene::Course c;
  c.world = {{0, 0, 0}, {300, 300, 100}};
  c.obstacles = {{scene::BoxShape{{10, 10, 0}, {30, 30, 20}}, true, scene::ObstacleMotion{{{100, 20, 10}}, 1.0, false}},
                 {scene::SphereShape{{200, 200, 50}, 5}, false},
                 {scene::SphereShape{{50, 200, 50}, 5}, false, scene::ObstacleMotion{{{50, 100, 50}, {150, 100, 60}}, 2.0, true}}};
  return c;
}

TEST(MotionMarks, APathRunsFromTheCentreThroughTheWaypointsAndBackWhenItLoops) {
  const scene::Course c = moving_course();
  EXPECT_EQ(motion_path(c.obstacles[0]), (std::vector<Eigen::Vector3d>{{20, 20, 10}, {100, 20, 10}})) << "a box: its centre";
  EXPECT_TRUE(motion_path(c.obstacles[1]).empty()) << "fixed";
  EXPECT_EQ(motion_path(c.obstacles[2]),
            (std::vector<Eigen::Vector3d>{{50, 200, 50}, {50, 100, 50}, {150, 100, 60}, {50, 200, 50}}));
  const MotionMarks marks = motion_marks(c, std::nullopt);
  ASSERT_EQ(marks.paths.size(), 2u);
  EXPECT_EQ(marks.paths[1].points.size(), 4u);
  EXPECT_EQ(marks.paths[0].rgba, kMotionPathRgba);
  EXPECT_TRUE(marks.handles.empty()) << "no selection, no handles";
}

TEST(MotionMarks, OnlyTheSelectedMovingObstacleHasHandles) {
  const scene::Course c = moving_course();
  EXPECT_EQ(waypoint_handles(c, ItemRef{ItemRef::Kind::obstacle, 2}), c.obstacles[2].motion->waypoints);
  EXPECT_TRUE(waypoint_handles(c, ItemRef{ItemRef::Kind::obstacle, 1}).empty());
  EXPECT_TRUE(waypoint_handles(c, ItemRef{ItemRef::Kind::gate, 0}).empty());
  EXPECT_TRUE(waypoint_handles(c, ItemRef{ItemRef::Kind::obstacle, 7}).empty()) << "a stale selection";
}

// Merged into a tool's overlays: its points keep their colour (white when it gave none), the handles
// get theirs; handles alone are drawn at the handle size.
TEST(MotionMarks, HandlesJoinTheOverlaysPointsInTheirOwnColour) {
  const scene::Course c = moving_course();
  const MotionMarks marks = motion_marks(c, ItemRef{ItemRef::Kind::obstacle, 2});
  Overlays tool;
  tool.points = {{1, 2, 3}};
  tool.point_size_px = 4.0f;
  tool.polylines.push_back({{{0, 0, 0}, {1, 1, 1}}, {1, 0, 0, 1}});
  const Overlays merged = with_marks(tool, marks);
  ASSERT_EQ(merged.points.size(), 3u);
  ASSERT_EQ(merged.point_rgba.size(), 3u);
  EXPECT_EQ(merged.point_rgba[0], Eigen::Vector4f(1, 1, 1, 1));
  EXPECT_EQ(merged.point_rgba[2], kWaypointHandleRgba);
  EXPECT_EQ(merged.point_size_px, 4.0f) << "the tool's points keep their size";
  EXPECT_EQ(merged.polylines.size(), 3u);
  EXPECT_EQ(with_marks({}, marks).point_size_px, kWaypointHandlePx);
  EXPECT_EQ(with_marks(tool, {}).points.size(), 1u);
}

}  // namespace
}  // namespace slalom::ui
