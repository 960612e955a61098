#include "slalom/planning/analytic_shot.hpp"

#include "slalom/planning/waypoint_guidance.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace slalom::planning {

namespace {
Pose pose_of(const AircraftState& s) { return {s.position, s.yaw, s.pitch}; }

// How a shot that missed its goal is flown again. An aircraft whose lift both turns and pitches it (the
// F-16: at its bank limit no load factor is left to pull up or push over) cannot follow a turn at Rh,min
// that changes pitch at the same time, and arrives metres off the path with the pitch lagging: the
// second try turns at 1.2 Rh,min, leaving bank to spare, and ends with a straight run of Rh,min / 2 at
// the goal's pose, on which heading and pitch settle before the goal region. (Of the F-16's root shots
// to the 200 gate poses of `slalom-bench local gate_poses`, 158 reach the goal the first way, 190 when
// every shot is flown the second way, but 7 % longer on average: hence only after a miss.)
struct ShotGeometry {
  double turn_radius_scale = 1.0;
  double final_run_rh = 0.0;
};
constexpr ShotGeometry kFirstShot{1.0, 0.0}, kSecondShot{1.2, 0.5};

AnalyticShot fly_shot(const AircraftModel& model, const AircraftState& from, const LocalGoal& goal,
                      const SpaceQuery& space, double margin, const AnalyticShotSettings& settings,
                      const TrafficPrediction* traffic, ShotGeometry geometry) {
  const AircraftLimits limits = model.limits();
  AnalyticShot shot;
  // A goal pitched beyond mu_max (a 20 degree gate for the F-16's 10) is aimed at the nearest pitch the
  // aircraft can hold: the goal region may still take it.
  Pose target = goal.pose;
  target.pitch = std::clamp(target.pitch, -limits.max_climb, limits.max_climb);
  const double run = geometry.final_run_rh * limits.min_turn_radius;
  Pose before = target;
  before.position -= run * target.direction();
  AircraftLimits path_limits = limits;
  path_limits.min_turn_radius *= geometry.turn_radius_scale;
  shot.path = dubins_airplane_path(pose_of(from), before, path_limits, VerticalProfile::match_pitch);
  shot.flown.push_back(from);
  shot.points.push_back(from.position);

  // The curve itself first: most rejected shots cross an obstacle, and that is found without flying.
  std::vector<Eigen::Vector3d> curve;
  for (const Pose& p : shot.path.sample(settings.sample_step)) curve.push_back(p.position);
  if (run > 0.0) curve.push_back(target.position);
  for (std::size_t i = 1; i < curve.size(); ++i)
    if (!space.segment_free(curve[i - 1], curve[i], margin)) return shot;
  const auto in_traffic = [&](const Eigen::Vector3d& p, double t) {
    return traffic != nullptr && !traffic->empty() && traffic->clearance(p, t) <= margin;
  };
  double arc = 0.0;
  for (std::size_t i = 1; i < curve.size(); ++i) {
    arc += (curve[i] - curve[i - 1]).norm();
    if (in_traffic(curve[i], from.time + arc / limits.speed)) return shot;
  }
  if (curve.front() == curve.back()) curve.back() += from.direction() * 1e-3;  // the follower needs a length

  const auto aircraft = model.clone();
  aircraft->reset(from);
  PathFollower follower(WaypointGuidance(limits), std::move(curve));
  const int check = std::max(1, static_cast<int>(std::lround(settings.check_every / settings.control_step)));
  // Past the end by the goal's radius the flight can no longer enter it; the time bound only guards the
  // loop (a follower that falls behind a tight curve flies on, further than the path).
  const double give_up = follower.length() + goal.position_tolerance;
  const auto max_steps = static_cast<int>(std::ceil(2.0 * (give_up + 4 * limits.min_turn_radius) / limits.speed /
                                                    settings.control_step));
  AircraftState s = aircraft->state();
  for (int step = 1; step <= max_steps; ++step) {
    aircraft->advance(follower.command(s), settings.control_step);
    s = aircraft->state();
    shot.flown.push_back(s);
    const bool arrived = goal.contains(pose_of(s));
    if (step % check == 0 || arrived) {
      if (!space.segment_free(shot.points.back(), s.position, margin) || in_traffic(s.position, s.time)) return shot;
      shot.points.push_back(s.position);
    }
    if (arrived) {
      shot.outcome = ShotOutcome::accepted;
      return shot;
    }
    if (follower.progress() > give_up) break;
  }
  shot.outcome = ShotOutcome::missed_goal;
  return shot;
}
}  // namespace

AnalyticShot fly_analytic_shot(const AircraftModel& model, const AircraftState& from, const LocalGoal& goal,
                               const SpaceQuery& space, double margin, const AnalyticShotSettings& settings,
                               const TrafficPrediction* traffic) {
  assert(settings.sample_step > 0 && settings.control_step > 0 && settings.check_every >= settings.control_step);
  AnalyticShot shot = fly_shot(model, from, goal, space, margin, settings, traffic, kFirstShot);
  if (shot.accepted() || (shot.outcome == ShotOutcome::blocked && !settings.wider_when_blocked)) return shot;
  return fly_shot(model, from, goal, space, margin, settings, traffic, kSecondShot);
}

}  // namespace slalom::planning
