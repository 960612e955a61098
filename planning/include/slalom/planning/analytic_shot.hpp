#pragma once

#include "slalom/planning/aircraft_model.hpp"
#include "slalom/planning/aircraft_state.hpp"
#include "slalom/planning/dubins_airplane.hpp"
#include "slalom/planning/local_goal.hpp"
#include "slalom/planning/space_query.hpp"
#include "slalom/planning/traffic_prediction.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <string_view>
#include <vector>

namespace slalom::planning {

// An analytic expansion (Nav2 Smac's tryAnalyticExpansion): the Dubins-airplane path from a state to a
// goal pose, flown by the aircraft model and its path follower, kept only when the flight is clear of
// obstacles and ends in the goal region. The local search tries it from its nodes; the runtime flies it
// as a come-around.
struct AnalyticShotSettings {
  double sample_step = 1.0;   // m between the points of the Dubins-airplane path the follower tracks
  double control_step = 0.1;  // s between guidance commands, as the runtime flies
  double check_every = 0.5;   // s of flight between collision-checked points (as the primitives' middle points)
  // The wider second try (below) also when the first path is blocked, not only when its flight missed: a
  // path on wider turns passes some obstacles the first does not, but is longer where another shot, a
  // few expansions on, would have got through the first way.
  bool wider_when_blocked = false;
};

enum class ShotOutcome : std::uint8_t {
  accepted,
  blocked,      // the Dubins-airplane path or the flight meets an obstacle (with the margin) or leaves the world
  missed_goal,  // the flight passed the end of the path without entering the goal region
};

constexpr std::string_view to_string(ShotOutcome o) {
  switch (o) {
    case ShotOutcome::accepted: return "accepted";
    case ShotOutcome::blocked: return "blocked";
    case ShotOutcome::missed_goal: return "missed_goal";
  }
  return "?";
}

struct AnalyticShot {
  ShotOutcome outcome = ShotOutcome::blocked;
  DubinsAirplanePath path;             // what the follower tracked
  std::vector<AircraftState> flown;    // every control step from the start to the end (or the rejection)
  std::vector<Eigen::Vector3d> points; // the flown positions every check_every, from the start to the end:
                                       // what the runtime follows (LocalPlan::points) and the debugger draws

  bool accepted() const { return outcome == ShotOutcome::accepted; }
  const AircraftState& end() const { return flown.back(); }
  double flown_length() const { return (end().time - flown.front().time) * end().speed; }  // metres
};

// Flies the Dubins-airplane path from `from` to `goal.pose` (its pitch, clamped to +-mu_max, matched
// where the climb limit allows: VerticalProfile::match_pitch) with a clone of `model` following it; accepted at the first
// control step inside `goal`, every checked stretch of the flight keeping `margin` from `space`. A flight
// that misses the goal is flown once more on a wider path (turns at 1.2 Rh,min, a straight final run of
// Rh,min / 2), which an aircraft that cannot turn and pitch at its limits together can follow (and, with
// `wider_when_blocked`, a shot whose first path is blocked). With
// `traffic`, the curve's points (at their arc over the speed) and the flight's checked points (at their
// times) also keep `margin` from the predicted moving obstacles: a shot through traffic is rejected
// before it is flown, or as soon as the flight meets it. (The caller checks every flown state.)
// Deterministic: the same inputs give the same shot.
AnalyticShot fly_analytic_shot(const AircraftModel& model, const AircraftState& from, const LocalGoal& goal,
                               const SpaceQuery& space, double margin, const AnalyticShotSettings& settings = {},
                               const TrafficPrediction* traffic = nullptr);

}  // namespace slalom::planning
