#pragma once

#include "slalom/planning/aircraft_limits.hpp"
#include "slalom/planning/cost_to_go_table.hpp"
#include "slalom/planning/global_heuristic.hpp"
#include "slalom/planning/global_search.hpp"
#include "slalom/planning/lattice_geometry.hpp"
#include "slalom/planning/pose.hpp"
#include "slalom/planning/space_query.hpp"
#include "slalom/planning/stop_condition.hpp"
#include "slalom/planning/vertical_policy.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace slalom::planning {

struct GlobalGate {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // the direction of passage
};

struct GlobalPlannerSettings {
  VerticalPolicy policy = VerticalPolicy::successive;
  GlobalHeuristicKind heuristic = GlobalHeuristicKind::per_leg;
  int region = 9;                 // edge of the precomputed cost-to-go cube, cells; odd
  double clearance_margin = 1.0;  // metres kept between a lattice segment and known obstacles
  // The helix move on steep legs (lattice_helix.hpp); off only to measure what it saves.
  bool helix_moves = true;
};

struct GlobalPlanRequest {
  Eigen::Vector3d world_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d world_max = Eigen::Vector3d::Zero();
  AircraftLimits limits;
  Pose start;
  std::vector<GlobalGate> gates;
  const SpaceQuery* space = nullptr;  // known obstacles; borrowed for the call (and the context's life)
  GlobalPlannerSettings settings;
};

struct GlobalPlanResult {
  SearchStatus status = SearchStatus::unreachable;
  // found: from the start node through every gate to the cell one move past the last gate;
  // otherwise the best partial path (to the node with the lowest heuristic).
  std::vector<LatticeNode> path;
  // The polyline to fly: the cell centres of `path`, each helix move (lattice_helix.hpp) drawn as its
  // turn's chords between the two centres it joins.
  std::vector<Eigen::Vector3d> waypoints;
  std::vector<std::size_t> gate_path_index;      // per gate, the index in `path` of its cell (found only)
  std::vector<std::size_t> gate_waypoint_index;  // per gate, the index in `waypoints` of its cell centre
  double cost = 0.0;                              // metres along `path`
  std::size_t helices = 0;                        // helix moves in `path`
  // The gates the search got past: on a failed or stopped search, the leg it could not finish is the one
  // to gate `gates_reached` (0: start to the first gate). Equal to the gate count when found.
  std::size_t gates_reached = 0;
  std::size_t gate_count = 0;  // gates in the request
  SearchStats stats;  // also when the search failed: the expansions it spent
  double time_ms = 0.0;  // lattice set-up and search; the cost-to-go table is precomputed once per planner
  LatticeGeometry geometry;
};

// Everything one query needs, owned together so that a debugger can step a GlobalSearch over problem()
// while the context lives.
class GlobalPlanContext {
 public:
  // Throws std::invalid_argument naming the request field that is wrong. `table` is needed by the
  // precomputed heuristics (see GlobalPlanner::table_for).
  GlobalPlanContext(const GlobalPlanRequest& request, std::shared_ptr<const CostToGoTable> table);

  const GlobalProblem& problem() const { return *problem_; }
  const LatticeGeometry& geometry() const { return occupancy_->geometry(); }

 private:
  std::unique_ptr<LatticeOccupancy> occupancy_;
  std::unique_ptr<SuccessorTable> successors_;
  std::unique_ptr<GlobalHeuristic> heuristic_;
  std::unique_ptr<GlobalProblem> problem_;
};

// The lattice query for a request: the start node is the cell holding the start position with the
// startable direction nearest its heading; each gate is the cell holding its centre with the passable
// direction nearest its normal (directions compared in metres, with the real cell sizes).
GlobalQuery global_query(const GlobalPlanRequest& request, const LatticeGeometry& geometry);

// The result of a finished (or stopped) search over `problem`.
GlobalPlanResult global_plan_result(const GlobalSearch& search, const GlobalProblem& problem);

// global_path.csv (course-format.md): header `i,j,k,dir,x,y,z`, one row per path node.
std::string global_path_csv(const GlobalPlanResult& result);

// The facade the CLI, runtime and GUI call. Owns the cost-to-go table (computed on first use, reused
// while the policy, region and cell size stay the same) and a search whose storage is reused across
// queries.
class GlobalPlanner {
 public:
  GlobalPlanResult plan(const GlobalPlanRequest& request, const StopCondition& stop = StopCondition::never(),
                        SearchTrace* trace = nullptr);
  // The table `request` needs (nullptr for the Euclidean heuristic).
  std::shared_ptr<const CostToGoTable> table_for(const GlobalPlanRequest& request);

 private:
  std::shared_ptr<const CostToGoTable> table_;
  GlobalSearch search_;
};

}  // namespace slalom::planning
