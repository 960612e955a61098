#pragma once

// The paper's Fig. 8 search (tests/support/fig8_scene.hpp) over an analytic space holding the wall, run to
// the end on construction; shared by `slalom-bench local` (its numbers) and `slalom-bench paper` (its
// pictures). The planner keeps the motion tree and the path.

#include "slalom/planning/local_search.hpp"
#include "slalom/scene/analytic_space.hpp"

#include "../support/fig8_scene.hpp"

namespace slalom::bench {

class Fig8Search {
 public:
  Fig8Search(const planning::PrimitiveTable& table, planning::LocalHeuristic heuristic)
      : space_(scene::WorldBounds{{-200, -200, 0}, {200, 200, 100}}),
        planner_(table, space_, test::fig8_limits(), settings(heuristic)) {
    space_.add(scene::BoxShape{scene_.wall_min, scene_.wall_max});
    planning::LocalGoal goal;
    goal.pose = {scene_.goal, 0.0, 0.0};
    planning::AircraftState start;
    start.position = scene_.start;
    planner_.reset(start, goal);
    found_ = planner_.run(planning::StopCondition::after_expansions(test::kFig8MaxExpansions)) ==
             planning::SearchStatus::found;
  }
  Fig8Search(const Fig8Search&) = delete;  // the planner borrows the space
  Fig8Search& operator=(const Fig8Search&) = delete;

  const test::Fig8Scene& scene() const { return scene_; }
  const planning::LocalPlanner& planner() const { return planner_; }
  bool found() const { return found_; }
  test::Fig8Passage passage() const { return test::fig8_passage(scene_, planner_.path_points(), planner_.path()); }

 private:
  static planning::LocalSearchSettings settings(planning::LocalHeuristic heuristic) {
    planning::LocalSearchSettings s;
    s.heuristic = heuristic;
    return s;
  }

  test::Fig8Scene scene_;
  scene::AnalyticSpace space_;
  planning::LocalPlanner planner_;
  bool found_ = false;
};

}  // namespace slalom::bench
