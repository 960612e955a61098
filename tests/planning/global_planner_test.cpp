#include "slalom/planning/global_planner.hpp"

#include "slalom/planning/lattice_helix.hpp"

#include "global_test_world.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

namespace slalom::planning {
namespace {

using testing::Box;
using testing::BoxWorld;

// 400 x 400 x 160 m (30 x 30 x 12 cells of 13.3 m) with a wall across the middle that has a gap.
struct Course {
  BoxWorld world{{0, 0, 0}, {400, 400, 160}, {{{190, 0, 0}, {210, 250, 160}}, {{190, 330, 0}, {210, 400, 160}}}};
  GlobalPlanRequest request;
  Course() {
    request.world_min = {0, 0, 0};
    request.world_max = {400, 400, 160};
    request.start = {{40, 40, 60}, 0.0, 0.0};
    request.gates = {{{300, 100, 60}, {1, 0, 0}}, {{300, 300, 90}, {-1, 0, 0}}, {{80, 300, 60}, {0, -1, 0}}};
    request.space = &world;
  }
};

TEST(GlobalPlanner, PlansThroughEveryGateInOrder) {
  Course c;
  GlobalPlanner planner;
  const GlobalPlanResult r = planner.plan(c.request);
  ASSERT_EQ(r.status, SearchStatus::found);
  ASSERT_EQ(r.gate_path_index.size(), 3u);
  ASSERT_EQ(r.waypoints.size(), r.path.size());  // no steep leg: no helix
  EXPECT_EQ(r.helices, 0u);
  EXPECT_EQ(r.gate_waypoint_index, r.gate_path_index);
  EXPECT_EQ(r.gates_reached, 3u);
  const SuccessorTable successors(VerticalPolicy::successive);
  for (std::size_t k = 1; k < r.path.size(); ++k) {
    const auto legal = successors.of(r.path[k - 1].direction);
    EXPECT_NE(std::find(legal.begin(), legal.end(), r.path[k].direction), legal.end());
    EXPECT_EQ(r.path[k].cell, r.path[k - 1].cell + r.path[k].direction.offset());
    EXPECT_TRUE(c.world.sampled_segment_free(r.waypoints[k - 1], r.waypoints[k], 1.0));
  }
  for (std::size_t g = 0; g < 3; ++g) {
    const std::size_t at = r.gate_path_index[g];
    EXPECT_TRUE(g == 0 || at > r.gate_path_index[g - 1]);
    // At the cell holding the gate centre, flying its direction, and one more move that way.
    EXPECT_EQ(r.path[at].cell, r.geometry.cell_containing(c.request.gates[g].position));
    EXPECT_GT(r.path[at].direction.unit(r.geometry.cell_size).dot(c.request.gates[g].normal), 0.99);
    ASSERT_LT(at + 1, r.path.size());
    EXPECT_EQ(r.path[at + 1].direction, r.path[at].direction);
  }
  EXPECT_EQ(r.gate_path_index.back() + 2, r.path.size());  // the path ends one move past the last gate
  EXPECT_EQ(r.path.front().cell, r.geometry.cell_containing(c.request.start.position));
  EXPECT_EQ(r.path.front().direction, Direction26(1, 0, 0));
  EXPECT_GT(r.stats.expanded, 0u);

  const std::string csv = global_path_csv(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "i,j,k,dir,x,y,z");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), r.path.size() + 1);
}

TEST(GlobalPlanner, EveryPolicyAndHeuristicFindsTheCourse) {
  Course c;
  GlobalPlanner planner;
  double optimum = 0.0;
  for (const VerticalPolicy policy : {VerticalPolicy::successive, VerticalPolicy::alternating, VerticalPolicy::looping})
    for (const GlobalHeuristicKind kind : {GlobalHeuristicKind::euclidean, GlobalHeuristicKind::precomputed_admissible,
                                           GlobalHeuristicKind::obstacle_aware, GlobalHeuristicKind::per_leg,
                                           GlobalHeuristicKind::precomputed}) {
      c.request.settings.policy = policy;
      c.request.settings.heuristic = kind;
      const GlobalPlanResult r = planner.plan(c.request);
      ASSERT_EQ(r.status, SearchStatus::found) << to_string(policy) << " " << to_string(kind);
      if (kind == GlobalHeuristicKind::euclidean) optimum = r.cost;
      if (kind != GlobalHeuristicKind::precomputed) {
        EXPECT_NEAR(r.cost, optimum, 1e-6);
      } else {
        EXPECT_GE(r.cost, optimum - 1e-6);
      }
    }
}

TEST(GlobalPlanner, SnapsDirectionsToWhatThePolicyAllows) {
  Course c;
  c.request.start.pitch = std::numbers::pi / 2;  // straight up: no successive move goes there
  c.request.gates = {{{300, 100, 60}, {0.1, 0, 1}}};
  const GlobalPlanContext context(c.request, GlobalPlanner().table_for(c.request));
  const GlobalQuery& q = context.problem().query();
  EXPECT_FALSE(q.start.direction.is_vertical());
  EXPECT_EQ(q.gates[0].direction, Direction26(1, 0, 1));
  c.request.settings.policy = VerticalPolicy::alternating;  // gates are passed level under alternating
  const GlobalPlanContext alternating(c.request, GlobalPlanner().table_for(c.request));
  EXPECT_EQ(alternating.problem().query().gates[0].direction, Direction26(1, 0, 0));
}

TEST(GlobalPlanner, ReportsInvalidStartUnreachableGatesAndStops) {
  Course c;
  GlobalPlanner planner;
  GlobalPlanRequest inside = c.request;
  inside.start.position = {200, 100, 60};  // in the wall
  EXPECT_EQ(planner.plan(inside).status, SearchStatus::invalid_start);

  BoxWorld boxed{{0, 0, 0}, {400, 400, 160}, {{{280, 80, 40}, {320, 120, 80}}}};  // a box over gate 1
  GlobalPlanRequest blocked = c.request;
  blocked.space = &boxed;
  const GlobalPlanResult r = planner.plan(blocked);
  EXPECT_EQ(r.status, SearchStatus::unreachable);
  EXPECT_LE(r.stats.expanded, 1u);  // known at once, not by exhausting the lattice

  GlobalPlanRequest edge = c.request;
  edge.gates = {{{395, 100, 60}, {1, 0, 0}}};  // leaving it would leave the world
  EXPECT_EQ(planner.plan(edge).status, SearchStatus::unreachable);

  const GlobalPlanResult stopped = planner.plan(c.request, StopCondition::after_expansions(3));
  EXPECT_EQ(stopped.status, SearchStatus::stopped);
  EXPECT_EQ(stopped.stats.expanded, 3u);
  EXPECT_FALSE(stopped.path.empty());  // the best partial path
}

TEST(GlobalPlanner, RejectsBadRequestsNamingTheField) {
  Course c;
  GlobalPlanner planner;
  const auto message = [&](GlobalPlanRequest r) {
    try {
      planner.plan(r);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  GlobalPlanRequest r = c.request;
  r.settings.region = 8;
  EXPECT_NE(message(r).find("settings.region"), std::string::npos);
  r = c.request;
  r.gates.clear();
  EXPECT_NE(message(r).find("gates"), std::string::npos);
  r = c.request;
  r.world_max.z() = -1;
  EXPECT_NE(message(r).find("world"), std::string::npos);
  r = c.request;
  r.settings.clearance_margin = -1;
  EXPECT_NE(message(r).find("settings.clearance_margin"), std::string::npos);
}

// Issue 12's F-16 leg: 146 m of climb over 295 m (26 degrees) with a 10-degree climb limit (2.2 m
// layers) spirals up. The plain lattice drowns in the plateau of equally long loops (millions of
// expansions: benchmarks.md); with the helix the climb bound is exact on "climb straight + helices".
TEST(GlobalPlanner, SpiralsUpALegSteeperThanTheClimbLimit) {
  BoxWorld world{{0, 0, 0}, {650, 650, 300}};
  GlobalPlanRequest request;
  request.world_min = {0, 0, 0};
  request.world_max = {650, 650, 300};
  request.limits = {.speed = 2, .min_turn_radius = 19.0, .min_vertical_turn_radius = 21.3,
                    .max_climb = 10.0 * std::numbers::pi / 180};
  request.start = {{60, 300, 60}, 0.0, 0.0};
  request.gates = {{{260, 300, 60}, {1, 0, 0}}, {{555, 300, 206}, {1, 0, 0}}};
  request.space = &world;
  for (const GlobalHeuristicKind kind :
       {GlobalHeuristicKind::precomputed, GlobalHeuristicKind::obstacle_aware, GlobalHeuristicKind::per_leg}) {
    request.settings.heuristic = kind;
    GlobalPlanner planner;
    const GlobalPlanResult r = planner.plan(request, StopCondition::after_expansions(2'000'000));
    ASSERT_EQ(r.status, SearchStatus::found) << to_string(kind) << ": " << r.stats.expanded << " expanded";
    EXPECT_LT(r.stats.expanded, 20'000u) << to_string(kind);  // the plain lattice: > 2 M (benchmarks.md)
    // 66 layers, 22 cells across: helices of 10-19 layers climb what the straight moves cannot (the steep
    // leg's weighted search may trade a third helix for a longer climbing run).
    EXPECT_GE(r.helices, 2u);
    ASSERT_EQ(r.gate_waypoint_index.size(), 2u);
    EXPECT_LT((r.waypoints[r.gate_waypoint_index[1]] - r.geometry.centre(r.geometry.cell_containing(request.gates[1].position))).norm(), 1e-9);
    // Flyable: no segment steeper than mu_max (a helix chord is shorter than its arc by sin(x)/x, x =
    // pi / 24: 0.3 % steeper), nothing outside the world or too near its walls.
    const LatticeHelix helix = lattice_helix(VerticalPolicy::successive, r.geometry.cell_size);
    const double x = std::numbers::pi / kHelixSegments;
    const double chord_climb = std::atan(std::tan(request.limits.max_climb) * x / std::sin(x));
    double length = 0;
    for (std::size_t k = 1; k < r.waypoints.size(); ++k) {
      const Eigen::Vector3d d = r.waypoints[k] - r.waypoints[k - 1];
      EXPECT_LE(std::atan2(std::abs(d.z()), d.head<2>().norm()), chord_climb + 1e-9) << k;
      EXPECT_TRUE(world.sampled_segment_free(r.waypoints[k - 1], r.waypoints[k], 1.0)) << k;
      length += d.norm();
    }
    // The polyline is the path's cost less the helices' chord shortfall.
    EXPECT_LE(length, r.cost + 1e-6);
    EXPECT_GT(length, r.cost - 0.01 * r.helices * helix.length(helix.max_layers()));
  }
}

// A failed or stopped search says how far it got: the expansions it spent and the leg it was on.
TEST(GlobalPlanner, AFailedSearchReportsItsExpansionsAndLeg) {
  Course c;
  GlobalPlanner planner;
  const GlobalPlanResult full = planner.plan(c.request);
  ASSERT_EQ(full.status, SearchStatus::found);
  // One expansion short: stopped on the last leg, G2 -> G3, having spent all but one.
  const GlobalPlanResult stopped = planner.plan(c.request, StopCondition::after_expansions(full.stats.expanded - 1));
  EXPECT_EQ(stopped.status, SearchStatus::stopped);
  EXPECT_EQ(stopped.stats.expanded, full.stats.expanded - 1);
  EXPECT_EQ(stopped.gates_reached, 2u);
  EXPECT_TRUE(stopped.gate_path_index.empty());
  EXPECT_EQ(planner.plan(c.request, StopCondition::after_expansions(1)).gates_reached, 0u);
}

TEST(GlobalPlanner, SteppableThroughAContext) {
  Course c;
  GlobalPlanner planner;
  SearchTrace direct_trace;  // with a trace, plan() runs the one search the debugger steps
  const GlobalPlanResult direct = planner.plan(c.request, StopCondition::never(), &direct_trace);
  const GlobalPlanContext context(c.request, planner.table_for(c.request));
  SearchTrace trace;
  GlobalSearch search;
  search.set_trace(&trace);
  search.reset(context.problem());
  while (search.step().status == SearchStatus::running) {
  }
  const GlobalPlanResult stepped = global_plan_result(search, context.problem());
  EXPECT_EQ(stepped.status, SearchStatus::found);
  EXPECT_EQ(stepped.stats, direct.stats);
  EXPECT_EQ(stepped.path, direct.path);
  EXPECT_EQ(trace.back().kind, SearchEventKind::path);
  EXPECT_EQ(trace.size(), direct_trace.size());
  // Leg by leg (no trace) the same optimum, joined at the gates.
  c.request.settings.heuristic = GlobalHeuristicKind::precomputed_admissible;
  const GlobalPlanResult one = planner.plan(c.request, StopCondition::never(), &direct_trace);
  const GlobalPlanResult legs = planner.plan(c.request);
  ASSERT_EQ(legs.status, SearchStatus::found);
  EXPECT_NEAR(legs.cost, one.cost, 1e-6);
  EXPECT_EQ(legs.gate_path_index.size(), 3u);
  for (std::size_t g = 0; g < 3; ++g)
    EXPECT_EQ(legs.path[legs.gate_path_index[g]], context.problem().query().gates[g]);
  for (std::size_t k = 1; k < legs.path.size(); ++k)
    EXPECT_EQ(legs.path[k].cell, legs.path[k - 1].cell + legs.path[k].direction.offset());
}

}  // namespace
}  // namespace slalom::planning
