#include "slalom/planning/local_search.hpp"
#include "slalom/planning/point_mass_model.hpp"
#include "slalom/planning/primitive_generator.hpp"
#include "slalom/planning/traffic_prediction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace slalom::planning {
namespace {

// Nothing but a large world box: every collision below is with the moving obstacle.
class OpenSky final : public SpaceQuery {
 public:
  bool point_free(const Eigen::Vector3d& p) const override { return p.cwiseAbs().maxCoeff() < 1000.0; }
  double clearance(const Eigen::Vector3d& p, double cap) const override {
    return std::clamp(1000.0 - p.cwiseAbs().maxCoeff(), 0.0, cap);
  }
};

const PrimitiveTable& level_table() {
  static const PrimitiveTable t = generate_primitives(PointMassModel(AircraftLimits{}));
  return t;
}

// The straight level primitive of the level, wings-level entry.
const MotionPrimitive& straight_on(const AircraftState& from) {
  const auto& entry = level_table().at(from.roll, from.pitch);
  return *std::min_element(entry.begin(), entry.end(), [](const MotionPrimitive& a, const MotionPrimitive& b) {
    return std::abs(a.end.position.y()) + std::abs(a.end.position.z()) < std::abs(b.end.position.y()) + std::abs(b.end.position.z());
  });
}

// Whether `m` is among the successors of `from` when `traffic` is predicted.
bool offered(const AircraftState& from, const MotionPrimitive& m, const TrafficPrediction* traffic) {
  const OpenSky sky;
  LocalSearchSettings settings;
  settings.margin = 1.0;
  settings.shot_interval = 0;
  const LocalProblem problem(level_table(), sky, AircraftLimits{}, settings, from, LocalGoal{{{500, 0, 50}, 0, 0}}, nullptr, traffic);
  bool found = false;
  problem.for_each_successor(problem.start(), [&](const LocalState& s, double) { found |= s.primitive == &m; });
  return found;
}

// A 4 m sphere moving sideways at 4 m/s, sensed at the search's start, placed so that it is at `at` when
// the aircraft would be there at `when`.
TrafficPrediction crossing(const Eigen::Vector3d& at, double when, double sensed_at) {
  TrafficPrediction traffic(0.0);
  const Eigen::Vector3d velocity(0, -4, 0);
  traffic.observe({1, MovingShape::sphere(4.0), at - velocity * (when - sensed_at), velocity, sensed_at});
  return traffic;
}

TEST(LocalSearchTraffic, APrimitiveFreeNowThatCollidesAtItsArrivalTimeIsRejected) {
  AircraftState from;
  from.position = {0, 0, 50};
  from.time = 120.0;  // the search's start time: node times are absolute flight times
  const MotionPrimitive& m = straight_on(from);
  const Eigen::Vector3d end = apply(m, from).position;
  ASSERT_GT(m.duration, 1.0);
  const TrafficPrediction traffic = crossing(end, from.time + m.duration, from.time);
  // Where it is now, it is clear of every point of the primitive ...
  for (const Eigen::Vector3d& p : world_points(m, from)) ASSERT_GT(traffic.clearance(p, from.time), 5.0);
  EXPECT_TRUE(offered(from, m, nullptr));
  // ... but at the end point when the aircraft gets there.
  EXPECT_FALSE(offered(from, m, &traffic));
}

TEST(LocalSearchTraffic, APrimitiveThatCollidesNowButIsFreeAtItsTimeIsAccepted) {
  AircraftState from;
  from.position = {0, 0, 50};
  from.time = 120.0;
  const MotionPrimitive& m = straight_on(from);
  const Eigen::Vector3d end = apply(m, from).position;
  // At the end point now, gone when the aircraft arrives.
  const TrafficPrediction traffic = crossing(end, from.time, from.time);
  EXPECT_LE(traffic.clearance(end, from.time), 0.0);
  EXPECT_TRUE(offered(from, m, &traffic));
  // The same obstacle standing still there blocks it: what makes the difference is time.
  TrafficPrediction standing(0.0);
  standing.observe({1, MovingShape::sphere(4.0), end, Eigen::Vector3d::Zero(), from.time});
  EXPECT_FALSE(offered(from, m, &standing));
}

TEST(LocalSearchTraffic, NodeTimesAreTheStartTimePlusTheirPrimitivesDurations) {
  const OpenSky sky;
  AircraftState from;
  from.position = {0, 0, 50};
  from.time = 42.0;
  LocalPlanner search(level_table(), sky, AircraftLimits{});
  search.reset(from, {{{80, 30, 50}, 0.5, 0}, 3.0, 0.3, 0.3});
  ASSERT_EQ(search.run(StopCondition::after_expansions(3000)), SearchStatus::found);
  for (const auto& node : search.nodes()) {
    if (node.parent == SearchEvent::kNoNode) continue;
    const auto& parent = search.nodes()[node.parent].state.aircraft;
    ASSERT_NEAR(node.state.aircraft.time, parent.time + node.state.primitive->duration, 1e-9);
  }
}

TEST(LocalSearchTraffic, ASearchFindsAPathAroundACrossingObstacleThatTheStaticPathWouldHit) {
  // The straight path to a goal 120 m east meets a 6 m sphere crossing from the north at 2 m/s at the
  // moment the aircraft gets to x = 60: found around it, and every point of the found path, at its
  // time, clear of the truth.
  const OpenSky sky;
  AircraftState from;
  from.position = {0, 0, 50};
  const LocalGoal goal{{{120, 0, 50}, 0, 0}, 3.0, 0.3, 0.3};
  const Eigen::Vector3d velocity(0, -2, 0);
  const Eigen::Vector3d start(60, 60, 50);  // at (60, 0, 50) at t = 30, when the aircraft would be there
  TrafficPrediction traffic(0.0);
  traffic.observe({1, MovingShape::sphere(6.0), start, velocity, 0.0});
  LocalSearchSettings settings;
  settings.margin = 1.0;
  settings.shot_interval = 0;
  LocalPlanner search(level_table(), sky, AircraftLimits{}, settings);
  search.set_traffic(&traffic);
  search.reset(from, goal);
  ASSERT_EQ(search.run(StopCondition::after_expansions(20000)), SearchStatus::found);
  for (const auto i : search.path_nodes()) {
    const auto& n = search.nodes()[i];
    if (n.parent == SearchEvent::kNoNode) continue;
    const AircraftState& parent = search.nodes()[n.parent].state.aircraft;
    const auto points = world_points(*n.state.primitive, parent);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const double t = parent.time + n.state.primitive->duration * static_cast<double>(k + 1) / static_cast<double>(points.size());
      EXPECT_GT((points[k] - (start + velocity * t)).norm() - 6.0, 0.0) << "at t " << t;
    }
  }
  // The plain straight line would have hit it.
  EXPECT_LT((Eigen::Vector3d(60, 0, 50) - (start + velocity * 30.0)).norm(), 6.0);
}

}  // namespace
}  // namespace slalom::planning
