// What `slalom plan` prints when the global search runs out (issue 13): the expansions it spent and the
// leg it was on, in course terms, not "expanded: 0".
#include "slalom/scene/course_flight.hpp"

#include <gtest/gtest.h>

namespace slalom::scene {
namespace {

Course three_gates() {
  Course c;
  c.world = {Eigen::Vector3d::Zero(), Eigen::Vector3d(600, 600, 200)};
  for (const char* id : {"G1", "G2", "G3"}) c.gates.push_back({id, {300, 300, 50}, 0.0, 0.0, 8.0});
  return c;
}

TEST(GlobalSearchFailure, NamesTheExpansionsAndTheLegFromStartOrGate) {
  const Course c = three_gates();
  planning::GlobalPlanResult r;
  r.status = planning::SearchStatus::stopped;
  r.stats.expanded = 2'000'000;
  r.time_ms = 1234.4;
  r.gate_count = 3;
  r.gates_reached = 0;
  EXPECT_EQ(global_search_failure(c, r), "global search stopped after 2000000 expansions (1234 ms) on the leg start -> G1");
  r.gates_reached = 2;
  EXPECT_EQ(global_search_failure(c, r), "global search stopped after 2000000 expansions (1234 ms) on the leg G2 -> G3");
  // A replan of the last two gates from where the aircraft is.
  r.status = planning::SearchStatus::unreachable;
  r.stats.expanded = 17;
  r.gate_count = 2;
  r.gates_reached = 0;
  EXPECT_EQ(global_search_failure(c, r).find("after 17 expansions"), std::string("global search unreachable ").size());
  EXPECT_NE(global_search_failure(c, r).find("on the leg the aircraft -> G2"), std::string::npos);
  r.status = planning::SearchStatus::found;
  EXPECT_EQ(global_search_failure(c, r), "");
}

}  // namespace
}  // namespace slalom::scene
