#include "slalom/planning/f16/f16_aircraft_model.hpp"
#include "slalom/planning/runtime/flight_runtime.hpp"

#include "aircraft_test_util.hpp"
#include "runtime_test_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slalom::planning::f16 {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Eigen::Vector3d direction(double yaw_deg, double pitch_deg = 0) {
  return Pose{{}, yaw_deg * kDeg, pitch_deg * kDeg}.direction();
}

// The runtime's gate course and unknown-obstacle detour (runtime_flight_test.cpp) flown by the F-16 under
// the same runtime, planners and guidance, checked from the recorded trajectory.
TEST(F16Runtime, FliesTheGateCourseWithADetourAroundAnUnknownSphere) {
  const F16AircraftModel model;
  const AircraftLimits limits = model.limits();
  test::ShapeWorld world;
  world.boxes.push_back({{250, -100, 0}, {330, -10, 120}});   // known, beside the way
  world.spheres.push_back({{120, 8, 55}, 10, false});         // unknown, on the way to the first gate
  const std::vector<runtime::Gate> gates{{{200, 20, 60}, direction(0), 8},
                                         {{400, 100, 70}, direction(30), 8},
                                         {{500, 300, 60}, direction(90, -10), 8}};
  test::LegRoutePlanner global(limits);
  test::PrimitivePlanner local(model);
  runtime::FlightRuntime flight(model, global, local);
  runtime::RuntimeProblem problem;
  problem.start.position = {0, 0, 50};
  problem.start.speed = limits.speed;
  problem.gates = gates;
  problem.world = &world;
  flight.reset(problem);
  ASSERT_EQ(flight.run(), runtime::FlightStatus::ok) << flight.result().reason;

  const runtime::RuntimeResult& r = flight.result();
  ASSERT_EQ(r.gates_passed.size(), 3u);
  for (std::size_t i = 0; i < r.gates_passed.size(); ++i) {
    EXPECT_EQ(r.gates_passed[i].gate, i);
    EXPECT_LT(r.gates_passed[i].offset, gates[i].radius);
    EXPECT_LT(r.gates_passed[i].angle, problem.align_tolerance);
  }
  EXPECT_TRUE(world.spheres[0].known);
  double min_clearance = 1e9, min_radius = 1e9, max_climb = 0, min_speed = 1e9, max_speed = 0;
  const auto& tr = r.trajectory;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    const Eigen::Vector3d a = tr[i - 1].position, b = tr[i].position;
    for (int k = 0; k <= 8; ++k) min_clearance = std::min(min_clearance, world.distance(a + (b - a) * (k / 8.0), false));
    max_climb = std::max(max_climb, std::atan2(std::abs(b.z() - a.z()), std::hypot(b.x() - a.x(), b.y() - a.y())));
    const double speed = (b - a).norm() / (tr[i].t - tr[i - 1].t);
    min_speed = std::min(min_speed, speed);
    max_speed = std::max(max_speed, speed);
    if (i >= 2)
      min_radius = std::min(min_radius, test::circumradius(test::horizontal(tr[i - 2].position), test::horizontal(a),
                                                           test::horizontal(b)));
  }
  EXPECT_GT(min_clearance, 0.0);
  EXPECT_GE(min_radius, 0.95 * limits.min_turn_radius);
  EXPECT_LE(max_climb, limits.max_climb + 1.0 * std::numbers::pi / 180);  // the pull-up to mu_max overshoots
  EXPECT_GT(min_speed, 0.97 * limits.speed);
  EXPECT_LT(max_speed, 1.03 * limits.speed);
}

}  // namespace
}  // namespace slalom::planning::f16
