#include "slalom/ui/playback/playback.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace slalom::ui {
namespace {

using planning::runtime::PlanEvent;
using planning::runtime::RuntimeResult;

RuntimeResult straight_flight() {
  RuntimeResult r;
  for (int i = 0; i <= 10; ++i) r.trajectory.push_back({0.5 * i, {10.0 * i, 0, 50}, 0.0, 0.0, 0.0});
  r.events = {{PlanEvent::Kind::global_initial, 0.0, true, 100, 1.0, 0}, {PlanEvent::Kind::local_detour, 2.0, true, 50, 1.0, 0},
              {PlanEvent::Kind::emergency, 4.0, true, 0, 0.5, 0}};
  return r;
}

TEST(PlaybackModel, InterpolatesBetweenSamplesAndClampsToTheFlight) {
  const Playback p(straight_flight(), 60.0);
  EXPECT_DOUBLE_EQ(p.start_time(), 0.0);
  EXPECT_DOUBLE_EQ(p.end_time(), 5.0);
  EXPECT_TRUE(p.sample_at(0.75).position.isApprox(Eigen::Vector3d(15, 0, 50)));
  EXPECT_TRUE(p.sample_at(-1.0).position.isApprox(Eigen::Vector3d(0, 0, 50)));
  EXPECT_TRUE(p.sample_at(99.0).position.isApprox(Eigen::Vector3d(100, 0, 50)));
}

TEST(PlaybackModel, BlendsYawTheShortWayRound) {
  RuntimeResult r;
  r.trajectory = {{0.0, {0, 0, 0}, std::numbers::pi - 0.1, 0, 0}, {1.0, {1, 0, 0}, -std::numbers::pi + 0.1, 0, 0}};
  const Playback p(r, 10.0);
  EXPECT_NEAR(std::abs(std::remainder(p.sample_at(0.5).yaw, 2 * std::numbers::pi)), std::numbers::pi, 1e-9);
}

TEST(PlaybackModel, MarksEveryPlanningCallOnTheTimeline) {
  const Playback p(straight_flight(), 60.0);
  ASSERT_EQ(p.markers().size(), 3u);
  EXPECT_EQ(p.markers()[1].kind, PlanEvent::Kind::local_detour);
  EXPECT_DOUBLE_EQ(p.markers()[2].t, 4.0);
  EXPECT_NE(p.markers()[1].rgba, p.markers()[2].rgba);
}

TEST(PlaybackModel, OverlaysSplitTheFlownPartAndShowTheSensorRange) {
  const Playback p(straight_flight(), 60.0);
  const Overlays o = p.overlays_at(1.25);
  ASSERT_TRUE(o.aircraft_position);
  EXPECT_TRUE(o.aircraft_position->isApprox(Eigen::Vector3d(25, 0, 50)));
  ASSERT_EQ(o.polylines.size(), 3u);  // flown, ahead, sensor range
  EXPECT_TRUE(o.polylines[0].points.back().isApprox(Eigen::Vector3f(25, 0, 50)));
  EXPECT_TRUE(o.polylines[1].points.front().isApprox(Eigen::Vector3f(25, 0, 50)));
  for (const Eigen::Vector3f& q : o.polylines[2].points) EXPECT_NEAR((q - Eigen::Vector3f(25, 0, 50)).norm(), 60.0f, 1e-3f);
  EXPECT_EQ(p.overlays_at(5.0).polylines.size(), 2u);  // nothing ahead at the end
}

}  // namespace
}  // namespace slalom::ui
