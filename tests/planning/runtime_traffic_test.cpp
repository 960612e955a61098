#include "slalom/planning/runtime/flight_runtime.hpp"
#include "slalom/planning/runtime/local_search_planner.hpp"

#include "runtime_test_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace slalom::planning {
namespace {

using runtime::FlightRuntime;
using runtime::FlightStatus;
using runtime::PlanEvent;
using runtime::RuntimeResult;

const AircraftLimits kTrafficLimits;

// The smallest distance from the flown path to a moving obstacle's surface, each sample and 7 points
// between consecutive samples at their own (interpolated) times; written from course-format.md, not from
// the runtime's record.
double closest_approach(const RuntimeResult& r, const MovingObstacle& o) {
  double closest = std::numeric_limits<double>::infinity();
  const auto& tr = r.trajectory;
  for (std::size_t i = 1; i < tr.size(); ++i)
    for (int k = 0; k <= 8; ++k) {
      const double f = k / 8.0;
      const double t = tr[i - 1].t + (tr[i].t - tr[i - 1].t) * f;
      const Eigen::Vector3d p = tr[i - 1].position + (tr[i].position - tr[i - 1].position) * f;
      closest = std::min(closest, o.shape.distance(p, o.motion.position_at(t)));
    }
  return closest;
}

struct TrafficFlight {
  RuntimeResult result;
  std::size_t global_calls = 0;
};

// One gate 400 m east at 100 m, the start at the origin heading east; `traffic` moves among it.
TrafficFlight fly_east(std::vector<MovingObstacle> traffic) {
  test::ShapeWorld world;
  const PointMassModel model(kTrafficLimits);
  static const PrimitiveTable table = generate_primitives(PointMassModel(kTrafficLimits));
  test::LegRoutePlanner global(kTrafficLimits);
  runtime::LocalSearchPlanner local(table, model);
  FlightRuntime flight(model, global, local);
  runtime::RuntimeProblem problem;
  problem.start.position = {0, 0, 100};
  problem.start.speed = kTrafficLimits.speed;
  problem.gates = {{{400, 0, 100}, Eigen::Vector3d::UnitX(), 8}};
  problem.world = &world;
  problem.traffic = std::move(traffic);
  flight.reset(problem);
  flight.run();
  return {flight.result(), static_cast<std::size_t>(global.calls)};
}

// An 8 m sphere crossing the leg from the north at 1.5 m/s, at x = 200 when the aircraft (2 m/s) gets
// there, at t = 100 s.
MovingObstacle crossing_from_the_north() {
  return {3, MovingShape::sphere(8.0), ObstacleMotion({200, 150, 100}, {{200, -300, 100}}, 1.5, false)};
}

TEST(RuntimeTraffic, ACrossingObstacleIsDetouredInSpaceAndTime) {
  const MovingObstacle o = crossing_from_the_north();
  // Blind to it (no traffic in the problem), the flight hits it: the crossing is timed for the aircraft.
  const TrafficFlight blind = fly_east({});
  EXPECT_EQ(closest_approach(blind.result, o), 0.0);  // inside it

  const TrafficFlight seen = fly_east({o});
  const RuntimeResult& r = seen.result;
  ASSERT_EQ(r.status, FlightStatus::ok) << r.reason;
  EXPECT_GT(closest_approach(r, o), 0.0);
  ASSERT_EQ(r.traffic.size(), 1u);
  EXPECT_EQ(r.traffic[0].obstacle, 3u);
  EXPECT_GE(r.traffic[0].detours, 1u);
  EXPECT_NEAR(r.traffic[0].closest, closest_approach(r, o), 0.5);
  EXPECT_EQ(seen.global_calls, 1u);  // the global route ignores moving obstacles: no replan for it
  EXPECT_TRUE(std::any_of(r.events.begin(), r.events.end(), [](const PlanEvent& e) {
    return e.kind == PlanEvent::Kind::local_detour && e.success;
  }));
}

TEST(RuntimeTraffic, AnObstacleMovingAwayFromThePathCausesNoDetour) {
  // The same obstacle heading north, away from the leg: its prediction never meets the track.
  const MovingObstacle o{3, MovingShape::sphere(8.0), ObstacleMotion({200, 40, 100}, {{200, 400, 100}}, 1.5, false), true};
  const TrafficFlight f = fly_east({o});
  ASSERT_EQ(f.result.status, FlightStatus::ok) << f.result.reason;
  EXPECT_EQ(f.result.traffic[0].detours, 0u);
  EXPECT_EQ(f.result.replans, 0u);
}

TEST(RuntimeTraffic, ADetourIsReplannedWhenThePredictionChanges) {
  // The crossing above makes the aircraft detour around where the obstacle is predicted to go. The same
  // obstacle, turning at t = 90 s (after that detour was planned) towards the point of the detour it
  // reaches just when the aircraft does, would hit a flight that kept the detour: the turn is sensed,
  // the prediction changes, and the detour is replanned.
  const MovingObstacle straight = crossing_from_the_north();
  const TrafficFlight first = fly_east({straight});
  ASSERT_EQ(first.result.status, FlightStatus::ok) << first.result.reason;
  constexpr double kTurn = 90.0;
  const Eigen::Vector3d turn_at = straight.motion.position_at(kTurn);
  std::optional<Eigen::Vector3d> meet;
  for (const auto& s : first.result.trajectory)
    if (s.t > kTurn && (s.position - turn_at).norm() <= 1.5 * (s.t - kTurn)) {
      meet = s.position;
      break;
    }
  ASSERT_TRUE(meet.has_value());
  const MovingObstacle turning{3, MovingShape::sphere(8.0), ObstacleMotion({200, 150, 100}, {turn_at, *meet}, 1.5, false)};
  EXPECT_EQ(closest_approach(first.result, turning), 0.0);  // the first detour, kept, would hit it

  const TrafficFlight f = fly_east({turning});
  const RuntimeResult& r = f.result;
  ASSERT_EQ(r.status, FlightStatus::ok) << r.reason;
  EXPECT_GT(closest_approach(r, turning), 0.0);
  EXPECT_GE(r.traffic[0].detours, 2u);
  EXPECT_TRUE(std::any_of(r.events.begin(), r.events.end(), [&](const PlanEvent& e) {
    return e.kind == PlanEvent::Kind::local_detour && e.success && e.t > kTurn;
  })) << "no detour after the turn at t " << kTurn;
}

}  // namespace
}  // namespace slalom::planning
