#pragma once

#include "slalom/planning/aircraft_state.hpp"
#include "slalom/planning/local_goal.hpp"
#include "slalom/planning/runtime/gate.hpp"
#include "slalom/planning/space_query.hpp"
#include "slalom/planning/traffic_prediction.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace slalom::planning::runtime {

// The two planners as the runtime uses them. Adapters put the lattice A* (global_planner.hpp) and the
// local best-first search (local_search.hpp) behind them; tests put scripted planners behind them.

// A global plan from the aircraft through the remaining gates, as a polyline to follow.
struct GlobalRoute {
  bool found = false;                    // false: no route over the known map (the rest but `expanded` empty)
  std::vector<Eigen::Vector3d> points;   // starts at or near the aircraft
  std::vector<std::size_t> gate_points;  // per remaining gate, in order: the index of its point in `points`
  std::size_t expanded = 0;
  std::size_t revisited = 0;
  double time_ms = 0.0;
};

class GlobalRoutePlanner {
 public:
  virtual ~GlobalRoutePlanner() = default;
  // Every route segment keeps `margin` from known obstacles (as LocalPathPlanner::plan). A failed search
  // still reports the expansions it spent.
  virtual GlobalRoute plan(const AircraftState& from, std::span<const Gate> gates, const SpaceQuery& known,
                           double margin) = 0;
};

struct LocalPlan {
  bool found = false;
  bool shot = false;                        // found: its last piece is an analytic shot to the goal
  std::vector<AircraftState> states;        // primitive end states from the start to the goal region
  std::vector<Eigen::Vector3d> points;      // the path to fly, densely (every primitive point), from the start
  std::vector<std::array<Eigen::Vector3d, 2>> tree;  // motion-tree edges (parent end, child end), for the GUI
  std::size_t expanded = 0;
  double time_ms = 0.0;
};

class LocalPathPlanner {
 public:
  virtual ~LocalPathPlanner() = default;
  // Every point of a found path keeps `margin` clearance in `known`. `effort` multiplies the planner's
  // own search budget (the runtime raises it for a gate it has missed).
  virtual LocalPlan plan(const AircraftState& from, const LocalGoal& goal, const SpaceQuery& known, double margin,
                         unsigned effort) = 0;
  // As plan(), every point also keeping `margin` from the moving obstacles as `traffic` predicts them at
  // the time the aircraft would be there (from.time onwards). A planner without time (the tests' stand-ins)
  // plans as plan() does.
  virtual LocalPlan plan_in_traffic(const AircraftState& from, const LocalGoal& goal, const SpaceQuery& known,
                                    double margin, unsigned effort, const TrafficPrediction& /*traffic*/) {
    return plan(from, goal, known, margin, effort);
  }
};

}  // namespace slalom::planning::runtime
