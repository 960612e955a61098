#include "slalom/planning/global_planner.hpp"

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
  ASSERT_EQ(r.waypoints.size(), r.path.size());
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
                                           GlobalHeuristicKind::obstacle_aware, GlobalHeuristicKind::precomputed}) {
      c.request.settings.policy = policy;
      c.request.settings.heuristic = kind;
      const GlobalPlanResult r = planner.plan(c.request);
      ASSERT_EQ(r.status, SearchStatus::found) << to_string(policy) << " " << to_string(kind);
      if (kind == GlobalHeuristicKind::euclidean) optimum = r.cost;
      if (kind == GlobalHeuristicKind::precomputed_admissible || kind == GlobalHeuristicKind::obstacle_aware) {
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

TEST(GlobalPlanner, SteppableThroughAContext) {
  Course c;
  GlobalPlanner planner;
  const GlobalPlanResult direct = planner.plan(c.request);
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
}

}  // namespace
}  // namespace slalom::planning
