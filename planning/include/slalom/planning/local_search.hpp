#pragma once

#include "slalom/planning/aircraft_limits.hpp"
#include "slalom/planning/aircraft_model.hpp"
#include "slalom/planning/analytic_shot.hpp"
#include "slalom/planning/local_goal.hpp"
#include "slalom/planning/local_heuristics.hpp"
#include "slalom/planning/motion_primitive.hpp"
#include "slalom/planning/primitive_table.hpp"
#include "slalom/planning/search/best_first_search.hpp"
#include "slalom/planning/space_query.hpp"
#include "slalom/planning/traffic_prediction.hpp"

#include <cstdint>
#include <optional>
#include <memory>
#include <span>
#include <vector>

namespace slalom::planning {

// How the local planner searches (docs/local-planner.md).
struct LocalSearchSettings {
  LocalHeuristic heuristic = LocalHeuristic::h2;
  SearchWeights weights{.g = 0.0, .h = 1.0};  // greedy best-first (the paper); {1, 1} A*, {1, w} weighted A*
  // Duplicate detection: states in the same C-space cell are the same node (roll is not part of it).
  double cell_size = 1.0;     // m, for x, y and z
  double yaw_bin_deg = 5.0;   // yaw bins over a full turn
  double pitch_bin_deg = 5.0; // pitch bins over [-90, 90] degrees
  double margin = 0.0;        // m of clearance every primitive segment must keep from obstacles
  // Analytic expansion (analytic_shot.hpp): a shot to the goal pose from the root and from every
  // `shot_interval`-th expanded node after it that is nearer the goal (h below shot_progress times the
  // h of the last shot's start); 0: none. Needs the planner built with a model. A shot flies the model
  // (the F-16's costs ~2.5 ms of CPU per 100 m), so shots from where one failed before are not repeated.
  int shot_interval = 10;
  double shot_progress = 0.9;
  // A search still without a path after this many expansions flies its blocked shots the wider way too
  // (AnalyticShotSettings::wider_when_blocked), the next one due whatever the progress. Searches that
  // find a path sooner (nearly all) keep the shorter shots.
  std::uint64_t wide_shots_after = 250;
};

// A node of the motion tree: the aircraft state at the end of the primitive (or of the analytic shot)
// that led there.
struct LocalState {
  AircraftState aircraft;
  const MotionPrimitive* primitive = nullptr;  // into the table; nullptr at the root and after a shot
  const AnalyticShot* shot = nullptr;          // the problem's accepted shot

  Pose pose() const { return {aircraft.position, aircraft.yaw, aircraft.pitch}; }
};

// The graph BestFirstSearch walks: successors are the table's primitives for the state's roll and pitch,
// placed at its position and yaw, kept when every segment between consecutive points is free; and, every
// shot_interval expansions (the root first), the analytic shot to the goal when `model` flies it there
// clear of obstacles. The shot's end lies in the goal region, so the search ends when it is expanded.
class LocalProblem {
 public:
  using State = LocalState;

  // `model` (nullptr: no shots) and `traffic` (nullptr: no moving obstacles) are borrowed. With traffic,
  // every primitive point also keeps the margin from the moving obstacles as predicted at the time the
  // aircraft is there: the node's time (the start's time plus the durations of the primitives that led
  // there), interpolated along the primitive by arc length.
  LocalProblem(const PrimitiveTable& table, const SpaceQuery& space, const AircraftLimits& limits,
               const LocalSearchSettings& settings, const AircraftState& start, const LocalGoal& goal,
               const AircraftModel* model = nullptr, const TrafficPrediction* traffic = nullptr);

  State start() const { return {start_, nullptr}; }
  bool start_valid() const { return space_->point_free(start_.position); }
  bool is_goal(const State& s) const { return goal_.contains(s.pose()); }
  // Zero inside the goal region: the Dubins lengths jump to a full loop just past the goal pose (the
  // paper's reason for a goal region), and the goal test runs when a node is expanded.
  double heuristic(const State& s) const {
    return is_goal(s) ? 0.0 : local_heuristic(settings_.heuristic, s.pose(), goal_.pose, limits_);
  }
  std::uint64_t key(const State& s) const;

  template <class Sink>
  void for_each_successor(const State& s, Sink&& sink) const {
    if (shot_due(s)) {
      if (const AnalyticShot* shot = try_shot(s.aircraft)) sink(State{shot->end(), nullptr, shot}, shot->flown_length());
    }
    const PrimitivePlacement place(s.aircraft);
    const auto& primitives = table_->at(s.aircraft.roll, s.aircraft.pitch);
    // Every point of a primitive lies within its length of the start: one clearance query clears them
    // all when the nearest obstacle is further (the common case away from obstacles).
    const bool all_free = space_->clearance(s.aircraft.position, reach_) >= reach_;
    for (const MotionPrimitive& m : primitives) {
      if ((all_free || primitive_free(place, m, s.aircraft.position)) && clear_of_traffic(place, m, s.aircraft))
        sink(State{place.end(m), &m}, m.length);
    }
  }

  const LocalGoal& goal() const { return goal_; }
  std::uint64_t shots_tried() const { return shots_tried_; }

 private:
  bool primitive_free(const PrimitivePlacement& place, const MotionPrimitive& m, const Eigen::Vector3d& from) const;
  bool clear_of_traffic(const PrimitivePlacement& place, const MotionPrimitive& m, const AircraftState& from) const;
  // Counts the expansion; true when a shot is due at it (none once one was accepted: the search ends when
  // it expands that goal node, and a second shot would only cost time).
  bool shot_due(const State& s) const;
  const AnalyticShot* try_shot(const AircraftState& from) const;

  const PrimitiveTable* table_;
  const SpaceQuery* space_;
  AircraftLimits limits_;
  LocalSearchSettings settings_;
  AircraftState start_;
  LocalGoal goal_;
  double reach_;  // radius around a start holding every primitive point, plus the margin
  const AircraftModel* model_;
  const TrafficPrediction* traffic_;
  // The search calls for_each_successor once per expansion: the shot schedule and the accepted shot (a
  // state points to it) are per-query bookkeeping of that const call.
  mutable std::uint64_t expansions_ = 0;
  mutable std::uint64_t shots_tried_ = 0;
  mutable double last_shot_h_ = 0.0;
  mutable std::optional<AnalyticShot> shot_;
};

// The local runtime planner (paper §V): a best-first search over motion primitives from the aircraft's
// state to a goal region. Steppable and observable: reset/step/run, the motion tree (nodes with parents
// and the primitive that reached each), the open queue, stats and an event trace. On failure path() is
// the best partial path (the node of lowest heuristic). The table, the space and the model are borrowed.
class LocalPlanner {
 public:
  using Node = SearchNode<LocalState>;

  // Motion primitives only: no model to fly analytic shots.
  LocalPlanner(const PrimitiveTable& table, const SpaceQuery& space, const AircraftLimits& limits,
               const LocalSearchSettings& settings = {});
  // With analytic shots flown by `model` (settings.shot_interval); limits are the model's.
  LocalPlanner(const PrimitiveTable& table, const SpaceQuery& space, const AircraftModel& model,
               const LocalSearchSettings& settings = {});

  void reset(const AircraftState& start, const LocalGoal& goal);
  SearchStep step() { return search_.step(); }
  SearchStatus run(const StopCondition& stop = StopCondition::never()) { return search_.run(stop); }

  SearchStatus status() const { return search_.status(); }
  const SearchStats& stats() const { return search_.stats(); }
  std::span<const Node> nodes() const { return search_.nodes(); }
  std::vector<std::uint32_t> open_nodes() const { return search_.open_nodes(); }
  std::uint32_t best_node() const { return search_.best_node(); }
  const LocalSearchSettings& settings() const { return settings_; }
  std::uint64_t shots_tried() const { return problem_ ? problem_->shots_tried() : 0; }
  // The analytic shot that ends the found path, if one does.
  const AnalyticShot* goal_shot() const;
  // Moving obstacles to keep clear of in space and time (nullptr: none), borrowed, from the next reset() on.
  void set_traffic(const TrafficPrediction* traffic) { traffic_ = traffic; }
  // Record events into `trace` (nullptr: none) from the next reset() on.
  void set_trace(SearchTrace* trace) { search_.set_trace(trace); }

  // The world points of the primitive that reached `node`: its parent's position, the middle points,
  // its own position (just the position for the root; the flown points for a shot). What the GUI draws
  // for the motion tree.
  std::vector<Eigen::Vector3d> primitive_points(std::uint32_t node) const;

  // Root to goal when found, else root to the best partial end.
  std::vector<std::uint32_t> path_nodes() const { return search_.path(); }
  std::vector<AircraftState> path() const;
  std::vector<Eigen::Vector3d> path_points() const;  // the polyline through every primitive point
  double path_length() const;                        // metres flown along path()

 private:
  const PrimitiveTable* table_;
  const SpaceQuery* space_;
  AircraftLimits limits_;
  LocalSearchSettings settings_;
  const AircraftModel* model_ = nullptr;
  const TrafficPrediction* traffic_ = nullptr;
  std::unique_ptr<LocalProblem> problem_;  // the search keeps a pointer: a stable address
  BestFirstSearch<LocalProblem> search_;
};

}  // namespace slalom::planning
