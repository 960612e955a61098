#include "slalom/planning/analytic_shot.hpp"
#include "slalom/planning/f16/f16_aircraft_model.hpp"
#include "slalom/planning/primitive_generator.hpp"
#include "slalom/planning/waypoint_guidance.hpp"

#include "global_test_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace slalom::planning::f16 {
namespace {

// The F-16 under the same waypoint guidance and primitive generator as the point-mass model.
const F16AircraftModel& prototype() {
  static const F16AircraftModel model;
  return model;
}

TEST(F16Guidance, ReachesWaypointsAheadAboveAndBehind) {
  const WaypointGuidance guidance(prototype().limits());
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(200, 80, 30), Eigen::Vector3d(150, -60, -40), Eigen::Vector3d(-80, 60, 10)}) {
    const auto model = prototype().clone();
    model->reset({Eigen::Vector3d::Zero(), 0.0, 0.0, 0.0, 2.0, 0.0});
    double closest = target.norm();
    for (double t = 0; t < 300 && closest > 0.5; t += 0.1) {
      model->advance(guidance.toward(model->state(), target), 0.1);
      closest = std::min(closest, (model->state().position - target).norm());
    }
    EXPECT_LT(closest, 0.5) << target.transpose();
  }
}

TEST(F16Guidance, FollowsAClimbingCircleNearTheMinimumRadius) {
  const WaypointGuidance guidance(prototype().limits());
  const double radius = 1.2 * prototype().limits().min_turn_radius;
  std::vector<Eigen::Vector3d> circle;
  for (int i = 0; i <= 360; ++i) {
    const double a = i * std::numbers::pi / 180;
    circle.emplace_back(radius * std::sin(a), radius * (1 - std::cos(a)), 0.05 * radius * a);
  }
  const auto model = prototype().clone();
  model->reset({Eigen::Vector3d::Zero(), 0.0, 0.0, 0.0, 2.0, 0.0});
  PathFollower follower(guidance, circle);
  double worst = 0.0;
  while (!follower.finished() && model->state().time < 200) {
    model->advance(follower.command(model->state()), 0.1);
    const Eigen::Vector3d p = model->state().position;
    worst = std::max(worst, std::abs(std::hypot(p.x(), p.y() - radius) - radius));
  }
  EXPECT_TRUE(follower.finished());
  EXPECT_LT(worst, 1.0);
  EXPECT_NEAR(model->state().position.z(), circle.back().z(), 1.0);
}

// A reduced table (3 x 3 bins, 5 x 3 targets), densely sampled: the F-16's primitives stay near its
// measured limits and reach them.
TEST(F16Guidance, PrimitivesKeepTheMeasuredLimits) {
  PrimitiveSettings settings;
  settings.roll_bins = 3;
  settings.pitch_bins = 3;
  settings.lateral_targets = 5;
  settings.vertical_targets = 3;
  settings.middle_points = 29;
  const PrimitiveTable table = generate_primitives(prototype(), settings);
  const AircraftLimits limits = prototype().limits();
  const F16Envelope envelope = measure_f16_envelope();
  double min_h = 1e9, min_v = 1e9, max_climb = 0;
  for (int r = 0; r < 3; ++r) {
    for (int q = 0; q < 3; ++q) {
      EXPECT_GE(table.entry(r, q).size(), 5u);
      for (const auto& p : table.entry(r, q)) {
        std::vector<Eigen::Vector3d> pts{p.start.position};
        pts.insert(pts.end(), p.middle.begin(), p.middle.end());
        pts.push_back(p.end.position);
        for (std::size_t i = 0; i + 2 < pts.size(); ++i) {
          const Eigen::Vector3d a = pts[i + 1] - pts[i], b = pts[i + 2] - pts[i + 1];
          const double ha = std::hypot(a.x(), a.y()), hb = std::hypot(b.x(), b.y());
          const double dyaw =
              std::abs(std::remainder(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()), 2 * std::numbers::pi));
          const double dpitch = std::abs(std::atan2(b.z(), hb) - std::atan2(a.z(), ha));
          if (dyaw > 1e-9) min_h = std::min(min_h, 0.5 * (ha + hb) / dyaw);
          if (dpitch > 1e-9) min_v = std::min(min_v, 0.5 * (a.norm() + b.norm()) / dpitch);
          max_climb = std::max(max_climb, std::abs(std::atan2(a.z(), ha)));
        }
        EXPECT_LE(std::abs(p.end.roll), prototype().max_roll() * 1.02);
        EXPECT_NEAR(p.end.speed, 2.0, 0.15);
      }
    }
  }
  // Steady turns keep Rh,min; roll reversals and the point-to-point curvature of the sampled path come
  // within 10 % of it (docs/f16-model.md).
  EXPECT_GE(min_h, 0.9 * limits.min_turn_radius);
  EXPECT_LT(min_h, 1.2 * limits.min_turn_radius);
  // Pull-ups may be tighter than Rv,min (the larger of the pull-up and push-over radii), not tighter than
  // the pull-up itself.
  EXPECT_GE(min_v, 0.9 * std::min(envelope.pull_up_radius, envelope.push_over_radius));
  // mu_max is a steady bound; the pull-up to it overshoots by under a degree.
  EXPECT_LE(max_climb, limits.max_climb + 1.0 * std::numbers::pi / 180);
}

// A goal 10 m above pitched 17 degrees down (aimed at mu_max = -10): the shortest Dubins-airplane path
// climbs through a turn at Rh,min and pushes over in its last arc. The F-16 at its bank limit has no
// load factor left to push over with, and turns wide by metres; flown again on turns of 1.2 Rh,min with
// a final run at the goal pose, it arrives (the 3 m ball, within 10 degrees of the clamped pose).
TEST(F16Guidance, AShotThatMissesAtRhMinIsFlownAgainWiderAndArrives) {
  const testing::BoxWorld space({-500, -500, -500}, {500, 500, 500});
  const AircraftState start{Eigen::Vector3d(0, 0, 50), 0.0, 0.0, 0.0, 2.0, 0.0};
  const double rh = prototype().limits().min_turn_radius;
  constexpr double kDeg = std::numbers::pi / 180;
  LocalGoal goal;
  goal.pose = {Eigen::Vector3d(50.31, -67.35, 60.48), 13.0 * kDeg, -17.1 * kDeg};
  const AnalyticShot shot = fly_analytic_shot(prototype(), start, goal, space, 1.0);
  ASSERT_TRUE(shot.accepted());
  EXPECT_NEAR(shot.path.horizontal.radius, 1.2 * rh, 1e-9);
  const AircraftState& end = shot.end();
  EXPECT_LE((end.position - goal.pose.position).norm(), goal.position_tolerance);
  EXPECT_LE(std::abs(end.pitch - (-10.0 * kDeg)), goal.pitch_tolerance);
  // Where the first path is followable it is kept: a level goal ahead is reached at Rh,min.
  goal.pose = {Eigen::Vector3d(80, 30, 50), 20.0 * kDeg, 0.0};
  const AnalyticShot direct = fly_analytic_shot(prototype(), start, goal, space, 1.0);
  ASSERT_TRUE(direct.accepted());
  EXPECT_NEAR(direct.path.horizontal.radius, rh, 1e-9);
}

}  // namespace
}  // namespace slalom::planning::f16
