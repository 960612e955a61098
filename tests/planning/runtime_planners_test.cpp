// The runtime with the real planners behind its seams: the lattice A* and the local best-first search.
#include "slalom/planning/runtime/flight_runtime.hpp"
#include "slalom/planning/runtime/lattice_route_planner.hpp"
#include "slalom/planning/runtime/local_search_planner.hpp"

#include "runtime_test_world.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace slalom::planning {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
const AircraftLimits kLimits;

struct Flight {
  runtime::RuntimeResult result;
  std::size_t global_plans;
};

Flight fly(test::ShapeWorld& world, const std::vector<runtime::Gate>& gates) {
  const PointMassModel model(kLimits);
  const PrimitiveTable table = generate_primitives(model);
  runtime::LatticeRoutePlanner global(world.min, world.max, kLimits);
  runtime::LocalSearchPlanner local(table, model);
  runtime::FlightRuntime flight(model, global, local);
  runtime::RuntimeProblem problem;
  problem.start.position = {40, 40, 60};
  problem.gates = gates;
  problem.world = &world;
  flight.reset(problem);
  flight.run();
  return {flight.result(), global.results().size()};
}

TEST(RuntimePlanners, LatticeRouteAndLocalSearchFlyGatesAroundAnUnknownSphere) {
  test::ShapeWorld world;
  world.min = {0, 0, 0};
  world.max = {500, 400, 200};
  world.boxes.push_back({{150, 0, 0}, {200, 80, 120}});       // known, south of the first leg
  world.spheres.push_back({{250, 120, 60}, 10, false});      // unknown, on the way to G1
  const std::vector<runtime::Gate> gates{{{330, 120, 60}, Pose{{}, 0, 0}.direction(), 8},
                                         {{330, 300, 80}, Pose{{}, 180 * kDeg, 0}.direction(), 8}};
  const Flight f = fly(world, gates);
  const auto& r = f.result;
  ASSERT_EQ(r.status, runtime::FlightStatus::ok) << r.reason;
  EXPECT_EQ(r.gates_passed.size(), 2u);
  EXPECT_TRUE(world.spheres[0].known);
  for (const auto& g : r.gates_passed) {
    EXPECT_LE(g.offset, gates[g.gate].radius);
    EXPECT_LE(g.angle, 20 * kDeg);
  }
  double closest = 1e9;
  for (std::size_t i = 1; i < r.trajectory.size(); ++i)
    for (int k = 0; k <= 4; ++k)
      closest = std::min(closest, world.distance(r.trajectory[i - 1].position +
                                                     (r.trajectory[i].position - r.trajectory[i - 1].position) * (k / 4.0),
                                                 false));
  EXPECT_GT(closest, 0.0);
  EXPECT_GE(f.global_plans, 1u);
}

}  // namespace
}  // namespace slalom::planning
