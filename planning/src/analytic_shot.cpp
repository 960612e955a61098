#include "slalom/planning/analytic_shot.hpp"

#include "slalom/planning/waypoint_guidance.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace slalom::planning {

namespace {
Pose pose_of(const AircraftState& s) { return {s.position, s.yaw, s.pitch}; }
}  // namespace

AnalyticShot fly_analytic_shot(const AircraftModel& model, const AircraftState& from, const LocalGoal& goal,
                               const SpaceQuery& space, double margin, const AnalyticShotSettings& settings,
                               const TrafficPrediction* traffic) {
  assert(settings.sample_step > 0 && settings.control_step > 0 && settings.check_every >= settings.control_step);
  const AircraftLimits limits = model.limits();
  AnalyticShot shot;
  // A goal pitched beyond mu_max (a 20 degree gate for the F-16's 10) is aimed at the nearest pitch the
  // aircraft can hold: the goal region may still take it.
  Pose target = goal.pose;
  target.pitch = std::clamp(target.pitch, -limits.max_climb, limits.max_climb);
  shot.path = dubins_airplane_path(pose_of(from), target, limits, VerticalProfile::match_pitch);
  shot.flown.push_back(from);
  shot.points.push_back(from.position);

  // The curve itself first: most rejected shots cross an obstacle, and that is found without flying.
  std::vector<Eigen::Vector3d> curve;
  for (const Pose& p : shot.path.sample(settings.sample_step)) curve.push_back(p.position);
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
  for (int step = 1; step <= max_steps; ++step) {
    aircraft->advance(follower.command(aircraft->state()), settings.control_step);
    const AircraftState s = aircraft->state();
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

}  // namespace slalom::planning
