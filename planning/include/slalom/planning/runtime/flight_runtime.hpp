#pragma once

#include "slalom/planning/aircraft_limits.hpp"
#include "slalom/planning/aircraft_model.hpp"
#include "slalom/planning/aircraft_state.hpp"
#include "slalom/planning/moving_obstacle.hpp"
#include "slalom/planning/runtime/emergency_planner.hpp"
#include "slalom/planning/runtime/gate.hpp"
#include "slalom/planning/runtime/planners.hpp"
#include "slalom/planning/runtime/sensed_world.hpp"
#include "slalom/planning/traffic_prediction.hpp"
#include "slalom/planning/waypoint_guidance.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace slalom::planning::runtime {

// What to fly: planning-only inputs (scene/ builds it from a Course).
struct RuntimeProblem {
  AircraftState start;
  std::vector<Gate> gates;
  double align_tolerance = 20.0 * std::numbers::pi / 180;  // radians
  double sensor_range = 60.0;
  SensedWorld* world = nullptr;  // not owned; must outlive the flight
  // The moving obstacles of the simulated world (in no map): sensed and predicted as the flight goes.
  std::vector<MovingObstacle> traffic;
};

struct RuntimeSettings {
  double control_step = 0.1;       // s between guidance commands and sensing
  double sample_period = 0.5;      // s between trajectory samples (course-format: at most 0.5 s)
  double clearance_margin = 2.0;   // m every planned point keeps from known obstacles
  // m before a gate (along the path or the direct curve) at which the approach is first tried as one
  // analytic shot, without a search: the shot is near the Dubins-airplane path, the lattice route ~13 %
  // longer. A search from that far (refinement from 200 m) gave the same lengths but made the default
  // course's replan p99 64.7 ms of CPU instead of 1.5: far searches meet more blockages and run to their
  // budget, where one shot is a few milliseconds whatever it meets. 0: no far shot.
  double gate_shot_distance = 200.0;
  double gate_refine_distance = 100.0;  // m before a gate at which the local search refines the approach
  double subgoal_beyond = 40.0;    // m of free path past a blockage before the local subgoal (2 Rh,min)
  double emergency_period = 1.0;   // s between emergency-plan updates while nothing changes
  double traffic_drift = 0.1;      // m/s: how fast a moving obstacle's predicted position grows uncertain
};

enum class FlightStatus { running, ok, failed, emergency };
const char* to_string(FlightStatus status);

struct TrajectorySample {
  double t;
  Eigen::Vector3d position;
  double yaw, pitch, roll;
};

// How the path that led through a gate was made: the local refinement's search, its analytic shot, the
// runtime's come-around, or the global route as it was.
enum class GateApproach { route, refined, shot, come_around };
const char* to_string(GateApproach approach);

struct GatePassage {
  std::size_t gate;
  double t;
  Eigen::Vector3d point;
  double offset;  // from the gate centre, m
  double angle;   // between flight direction and gate normal, radians
  GateApproach approach = GateApproach::route;
  std::size_t misses = 0;  // times the gate was missed before this passage
};

// One planning call of the flight.
struct PlanEvent {
  // gate_shot: the approach tried as one analytic shot from gate_shot_distance, before any search.
  enum class Kind { global_initial, local_detour, local_gate, gate_shot, come_around, global_replan, emergency };
  Kind kind;
  double t;
  bool success;
  std::size_t expanded;  // search expansions (found or not); for a come-around, the control steps it simulated
  double time_ms;
  std::size_t gate;      // the next gate when it was made
  double cpu_ms = 0.0;   // this thread's CPU time of it: what it costs on a machine shared with others
};
const char* to_string(PlanEvent::Kind kind);

// One moving obstacle as the flight met it.
struct TrafficEncounter {
  std::size_t obstacle = 0;  // MovingObstacle::id
  double closest = std::numeric_limits<double>::infinity();  // m, from the aircraft to its surface
  double closest_t = 0.0;
  std::size_t detours = 0;  // local plans followed because its predicted position blocked the path
};

struct RuntimeResult {
  FlightStatus status = FlightStatus::running;
  std::string reason;  // why it failed or went to the emergency plan
  std::optional<std::size_t> failed_gate;  // the gate the flight ended at, when it did not pass them all
  std::vector<TrajectorySample> trajectory;
  std::vector<GatePassage> gates_passed;
  std::vector<PlanEvent> events;
  std::size_t replans = 0;       // local detours and global replans after the first plan
  std::size_t emergencies = 0;
  std::vector<GlobalRoute> global_routes;  // every global plan, in order
  std::vector<LocalPlan> local_plans;      // every local plan (found or not), in order
  std::vector<double> emergency_update_ms; // wall time of each emergency-plan update
  std::optional<LoiterPlan> emergency;     // the plan flown, when it took over
  std::vector<TrafficEncounter> traffic;   // per moving obstacle, in the problem's order
  double global_time_ms = 0.0, local_time_ms = 0.0;
  std::size_t global_expanded = 0, global_revisited = 0, local_expanded = 0;
};

// The two-phase runtime (paper Fig. 2): follows the global route with the waypoint guidance in fixed
// control steps, senses unknown obstacles, detours around blockages with the local planner (falling back
// to a global replan, then to the emergency plan), refines each gate approach locally, and records the
// flight. Deterministic for given inputs: wall time is measured, never used to decide.
class FlightRuntime {
 public:
  FlightRuntime(const AircraftModel& model, GlobalRoutePlanner& global, LocalPathPlanner& local, RuntimeSettings settings = {});

  void reset(const RuntimeProblem& problem);  // plans the initial global route
  FlightStatus step();                        // one control step
  FlightStatus run();                         // steps until the status is no longer `running`
  // A moving obstacle that enters the simulated world now (the studio's inject tool): sensed and
  // predicted from the next step on like the problem's own traffic. Its id must be new.
  void add_traffic(const MovingObstacle& obstacle);

  const RuntimeResult& result() const { return result_; }
  AircraftState state() const { return model_->state(); }
  const std::vector<Eigen::Vector3d>& path() const { return f_.path; }  // what the guidance follows now
  std::size_t next_gate() const { return f_.next_gate; }
  const LoiterPlan& emergency_plan() const { return f_.emergency_plan; }

 private:
  // What the flight is doing. Every path the guidance follows leads through the next gate (or is the
  // emergency plan); the mode says how far its approach to that gate has been settled.
  enum class Mode {
    route,       // a global route: its predicted track is checked for straying; the gate approach is refined
    route_kept,  // a stray plan failed: the route is kept unchecked for straying until the next global route
    approach,    // a refined approach or a come-around leads to the next gate: nothing more to refine
    emergency,   // flying the emergency plan to its end
  };

  // The next gate's attempts; reset when it is passed.
  struct GateAttempt {
    int refinements = 0;   // refinement searches on the current path
    bool shot_tried = false;  // the far shot on the current path
    std::size_t misses = 0;
    std::size_t replans = 0;  // global replans since the previous gate
    GateApproach approach = GateApproach::route;  // of the current path
    std::string last_failure;  // why the last approach plan failed (for the report)
  };

  // The track the aircraft will fly on the current path: a copy of the model and the follower simulated
  // ahead. Exact while the path stays the same (the flight is deterministic), so it is only extended, and
  // recomputed when the path changes; its points are rechecked when the map changes.
  struct TrackPrediction {
    std::size_t path_version = 0;
    std::size_t first_step = 0;           // control step after which points.front() is reached
    std::vector<Eigen::Vector3d> points;  // predicted position after each control step
    std::vector<double> progress;         // the follower's progress on the path at each of them
    std::size_t checked = 0;              // leading points found clear of obstacles and close to the path
    std::unique_ptr<AircraftModel> model; // state at the last point
    std::optional<PathFollower> follower;
  };

  // Everything that belongs to one flight; reset() starts from a fresh one.
  struct FlightState {
    Mode mode = Mode::route;
    std::size_t next_gate = 0;
    GateAttempt gate;
    std::vector<Eigen::Vector3d> path;  // what the guidance follows
    std::vector<double> path_arc;       // arc length at each path point
    std::vector<int> gate_tags;         // per path point: the gate it is the centre of, or -1
    std::optional<PathFollower> follower;
    std::size_t path_version = 0;  // counts follow() calls
    std::size_t step_index = 0;    // control steps flown
    TrackPrediction prediction;
    struct {
      double time = 0.0, progress = 0.0;
    } watch;  // where the follower was on the path at the start of the stall check's window
    double emergency_end_time = 0.0;
    double max_time = 0.0;
    double last_sample_time = 0.0;
    double last_emergency_update = 0.0;
    LoiterPlan emergency_plan;
    TrafficPrediction traffic;
    double traffic_retry_time = 0.0;  // a blockage by a moving obstacle no plan cleared is kept until then
  };

  const SpaceQuery& known() const { return problem_.world->known(); }
  // Half a metre more than the blockage check demands: a fresh plan must not be blocked itself (the check
  // walks 4 m chords of the dense path; voxel edges), or the same detour would be planned again and again.
  double plan_margin() const { return settings_.clearance_margin + 0.5; }
  const Gate& next_gate_ref() const { return problem_.gates[f_.next_gate]; }
  void follow(std::vector<Eigen::Vector3d> points, std::vector<int> gate_tags);
  bool plan_global(PlanEvent::Kind kind);
  // A global replan from here; if none is found the emergency plan takes over with `reason`.
  bool replan_or_emergency(const std::string& reason);
  bool plan_local(const LocalGoal& goal, PlanEvent::Kind kind, double resume_arc, const Eigen::Vector3d& exit_direction,
                  unsigned effort = 1);
  // The first blocked stretch of path ahead: the path itself, or where the predicted track comes too close
  // to an obstacle, or strays from the path (advisory: worth a local plan, not a replan).
  struct Blockage {
    double first, last;  // arc lengths on the path
    bool advisory = false;
    std::optional<std::size_t> moving = std::nullopt;  // the moving obstacle whose predicted position blocks it
  };
  std::optional<Blockage> blocked_ahead();
  std::optional<Blockage> predicted_trouble();
  bool handle_blockage();
  // One local plan past the blockage (a second, further subgoal if the first is not reached); true if one is followed.
  bool plan_detour(const Blockage& blocked);
  LocalGoal gate_goal(const Gate& gate, double before_rh) const;
  void refine_gate();
  // The far shot to the gate's approach goal; true if it is followed.
  bool shoot_gate(const LocalGoal& goal, double gate_arc);
  // Follows `points` to a local goal, a short run along `exit_direction` (for a gate: through its centre),
  // then the old path beyond `resume_arc`.
  void follow_local(std::vector<Eigen::Vector3d> points, bool to_gate, double resume_arc,
                    const Eigen::Vector3d& exit_direction);
  // Out along the gate axis and back in: a Dubins-airplane path to a pose on the axis before the gate,
  // flown by a copy of the model and checked (clear of known obstacles, passes the gate) before it is
  // followed. True if one is followed.
  bool come_around();
  // A missed gate: escalates from a global replan to a larger refinement budget to the come-around, and
  // ends the flight naming the gate when nothing gets through it.
  void handle_miss();
  bool stalled();
  void fail_gate(const std::string& why);
  void take_emergency(const std::string& reason);
  void update_emergency();
  // Records how close each moving obstacle is to the aircraft now; false when one touches it.
  bool meet_traffic(const AircraftState& now);
  void record_event(PlanEvent::Kind kind, bool success, std::size_t expanded, double time_ms, double cpu_ms);
  void record_sample();
  void finish(FlightStatus status, std::string reason = {});
  std::optional<double> next_gate_arc() const;
  // The moving obstacles (MovingObstacle::id) whose predictions the way to the next gate, as it would be
  // flown without them, comes too close to.
  std::vector<std::size_t> traffic_on_way_to_gate(const LocalGoal& goal) const;
  // One more detour for the moving obstacle `id` (MovingObstacle::id).
  void count_detour(std::size_t id);

  std::unique_ptr<AircraftModel> model_;
  GlobalRoutePlanner* global_;
  LocalPathPlanner* local_;
  RuntimeSettings settings_;
  WaypointGuidance guidance_;
  EmergencyPlanner emergency_planner_;

  RuntimeProblem problem_;
  RuntimeResult result_;
  FlightState f_;
};

}  // namespace slalom::planning::runtime
