#include "slalom/planning/runtime/emergency_planner.hpp"
#include "slalom/planning/runtime/gate.hpp"

#include "runtime_test_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace slalom::planning {
namespace {

using runtime::EmergencyPlanner;
using runtime::Gate;

const AircraftLimits kLimits;

TEST(RuntimeGate, CrossingInsideAlignedOutsideAndBackwards) {
  const Gate gate{{10, 0, 5}, {1, 0, 0}, 4};
  const double tol = 20 * std::numbers::pi / 180;
  const auto inside = runtime::cross_gate(gate, {9, 1, 5}, {11, 1, 5}, tol, 12);
  ASSERT_TRUE(inside);
  EXPECT_TRUE(inside->passed);
  EXPECT_NEAR(inside->offset, 1.0, 1e-12);
  EXPECT_NEAR(inside->angle, 0.0, 1e-12);
  EXPECT_FALSE(runtime::cross_gate(gate, {9, 6, 5}, {11, 6, 5}, tol, 12)->passed);     // outside the disc
  EXPECT_FALSE(runtime::cross_gate(gate, {9, -1, 5}, {10.5, 1, 5}, tol, 12)->passed);  // 53 degrees off
  EXPECT_FALSE(runtime::cross_gate(gate, {11, 0, 5}, {9, 0, 5}, tol, 12));             // the wrong way
  EXPECT_FALSE(runtime::cross_gate(gate, {9, 50, 5}, {11, 50, 5}, tol, 12));           // far from the disc
}

double min_clearance(const runtime::LoiterPlan& plan, const test::ShapeWorld& world) {
  double c = 1e9;
  for (std::size_t i = 1; i < plan.path.size(); ++i)
    for (int k = 0; k <= 4; ++k)
      c = std::min(c, world.distance(plan.path[i - 1] + (plan.path[i] - plan.path[i - 1]) * (k / 4.0), false));
  return c;
}

TEST(RuntimeEmergency, PicksTheLoiterWithTheLargestClearance) {
  test::ShapeWorld world;
  world.boxes.push_back({{-50, -200, 0}, {200, -30, 200}});  // to the right of an eastbound aircraft
  const PointMassModel model(kLimits);
  const EmergencyPlanner planner(model, 2.0, 80.0);
  AircraftState from;
  from.position = {0, 0, 100};
  from.pitch = 0.4;  // climbing and banked: the plan levels off first
  from.roll = 0.01;
  const runtime::LoiterPlan plan = planner.plan(from, world);
  EXPECT_TRUE(plan.safe);
  EXPECT_TRUE(plan.left);
  EXPECT_GE(plan.radius, kLimits.min_turn_radius);
  EXPECT_NEAR(min_clearance(plan, world), plan.clearance, 1.5);
  EXPECT_GT(plan.clearance, 20.0);
  // The circle is level, at the altitude where the level-off ends, and closes on itself.
  const Eigen::Vector3d last = plan.path.back();
  EXPECT_NEAR(std::hypot(last.x() - plan.centre.x(), last.y() - plan.centre.y()), plan.radius, 1e-9);
  EXPECT_NEAR(last.z(), plan.centre.z(), 1e-9);
  EXPECT_GT(plan.centre.z(), 100.0);
  EXPECT_LT(plan.queries, 4000u);
}

// The smallest clearance from the predicted traffic along the part of a plan the runtime flies (to the
// loiter and once round it), each point at the time the aircraft gets there at `speed`.
double traffic_clearance(const runtime::LoiterPlan& plan, const TrafficPrediction& traffic, double speed) {
  const double flown = plan.approach_length + 2 * std::numbers::pi * plan.radius;
  double c = 1e9, arc = 0.0;
  for (std::size_t i = 0; i < plan.path.size() && arc <= flown; ++i) {
    if (i > 0) arc += (plan.path[i] - plan.path[i - 1]).norm();
    c = std::min(c, traffic.clearance(plan.path[i], plan.from.time + arc / speed));
  }
  return c;
}

TEST(RuntimeEmergency, TheLoiterKeepsClearOfTrafficWhereItWillBe) {
  test::ShapeWorld world;
  world.boxes.push_back({{-50, -200, 0}, {200, -30, 200}});  // to the right: a left loiter is the best
  const PointMassModel model(kLimits);
  const EmergencyPlanner planner(model, 2.0, 80.0);
  AircraftState from;
  from.position = {0, 0, 100};
  from.time = 50.0;
  const runtime::LoiterPlan blind = planner.plan(from, world);
  ASSERT_TRUE(blind.safe);
  ASSERT_TRUE(blind.left);
  // A 10 m sphere coming from the north at 2 m/s, sensed now, that reaches the blind loiter's northmost
  // point when the aircraft does; nowhere near the aircraft now.
  const double lap = 2 * std::numbers::pi * blind.radius;
  const Eigen::Vector3d north = blind.centre + Eigen::Vector3d(0, blind.radius, 0);
  const double t_north = from.time + (blind.approach_length + 0.5 * lap) / kLimits.speed;
  TrafficTrack track;
  track.id = 7;
  track.shape = MovingShape::sphere(10.0);
  track.velocity = {0, -2, 0};
  track.position = north - track.velocity * (t_north - from.time);
  track.sensed_at = from.time;
  TrafficPrediction traffic(0.1);
  traffic.observe(track);
  ASSERT_GT(traffic.clearance(from.position, from.time), 80.0);
  EXPECT_LT(traffic_clearance(blind, traffic, kLimits.speed), 0.0);  // it flies into the prediction

  const runtime::LoiterPlan plan = planner.plan(from, world, &traffic);
  EXPECT_TRUE(plan.safe);
  EXPECT_GT(traffic_clearance(plan, traffic, kLimits.speed), 2.0 + 1.0);  // margin, and half the point spacing
  EXPECT_GT(min_clearance(plan, world), 2.0 + 1.0);
  EXPECT_LE(plan.clearance, std::min(traffic_clearance(plan, traffic, kLimits.speed), min_clearance(plan, world)) + 1.5);
  EXPECT_LT(plan.queries, 4000u);
}

TEST(RuntimeEmergency, BoxedInHasNoSafeLoiter) {
  test::ShapeWorld world;
  world.min = {-30, -30, 0};
  world.max = {30, 30, 60};
  const PointMassModel model(kLimits);
  const EmergencyPlanner planner(model, 2.0, 80.0);
  AircraftState from;
  from.position = {0, 0, 30};
  EXPECT_FALSE(planner.plan(from, world).safe);
}

}  // namespace
}  // namespace slalom::planning
