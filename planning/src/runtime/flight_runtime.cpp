#include "slalom/planning/runtime/flight_runtime.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <numbers>

namespace slalom::planning::runtime {
namespace {

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

std::vector<double> arc_lengths(const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> arc{0.0};
  for (std::size_t i = 1; i < points.size(); ++i) arc.push_back(arc.back() + (points[i] - points[i - 1]).norm());
  return arc;
}

Pose pose_along(const Eigen::Vector3d& position, const Eigen::Vector3d& direction) {
  return {position, std::atan2(direction.y(), direction.x()), std::asin(std::clamp(direction.normalized().z(), -1.0, 1.0))};
}

}  // namespace

const char* to_string(FlightStatus status) {
  switch (status) {
    case FlightStatus::running: return "running";
    case FlightStatus::ok: return "ok";
    case FlightStatus::failed: return "failed";
    case FlightStatus::emergency: return "emergency";
  }
  return "?";
}

const char* to_string(PlanEvent::Kind kind) {
  switch (kind) {
    case PlanEvent::Kind::global_initial: return "global_initial";
    case PlanEvent::Kind::local_detour: return "local_detour";
    case PlanEvent::Kind::local_gate: return "local_gate";
    case PlanEvent::Kind::global_replan: return "global_replan";
    case PlanEvent::Kind::emergency: return "emergency";
  }
  return "?";
}

FlightRuntime::FlightRuntime(const AircraftModel& model, GlobalRoutePlanner& global, LocalPathPlanner& local,
                             RuntimeSettings settings)
    : model_(model.clone()), global_(&global), local_(&local), settings_(settings), guidance_(model.limits()),
      emergency_planner_(model, settings.clearance_margin, 4.0 * model.limits().min_turn_radius) {
  assert(settings.control_step > 0 && settings.sample_period >= settings.control_step);
}

void FlightRuntime::reset(const RuntimeProblem& problem) {
  assert(problem.world != nullptr);
  problem_ = problem;
  result_ = {};
  model_->reset(problem.start);
  next_gate_ = 0;
  gate_approach_tries_ = 0;
  flying_emergency_ = false;
  path_.clear();
  path_arc_.clear();
  gate_tags_.clear();
  follower_.reset();
  step_index_ = 0;
  prediction_ = {};
  last_sample_time_ = model_->state().time;
  result_.trajectory.clear();
  record_sample();

  problem_.world->sense(model_->state().position, problem_.sensor_range);
  update_emergency();
  if (problem_.gates.empty()) {
    finish(FlightStatus::ok);
    return;
  }
  if (!plan_global(PlanEvent::Kind::global_initial)) {
    take_emergency("no global route over the known map");
    return;
  }
  max_time_ = model_->state().time + 4.0 * path_arc_.back() / model_->limits().speed + 300.0;
  handle_blockage();
}

FlightStatus FlightRuntime::run() {
  while (step() == FlightStatus::running) {
  }
  return result_.status;
}

FlightStatus FlightRuntime::step() {
  if (result_.status != FlightStatus::running) return result_.status;
  const double dt = settings_.control_step;
  const Eigen::Vector3d before = model_->state().position;

  const bool changed = problem_.world->sense(before, problem_.sensor_range);
  if (changed) prediction_.checked = 0;
  if (changed || model_->state().time - last_emergency_update_ >= settings_.emergency_period - 1e-9) update_emergency();
  // The path ahead is checked every step, not only when the map changes: an obstacle sensed at the edge of
  // the range may lie further along a curving path than the horizon, and comes into it later.
  if (!flying_emergency_ && handle_blockage()) refine_gate();

  model_->advance(follower_->command(model_->state()), dt);
  ++step_index_;
  const AircraftState now = model_->state();
  if (now.time - last_sample_time_ >= settings_.sample_period - 1e-9) record_sample();

  if (!known().point_free(now.position)) {
    finish(FlightStatus::failed, "collision with a known obstacle");
    return result_.status;
  }
  if (flying_emergency_) {
    if (now.time >= emergency_end_time_) finish(FlightStatus::emergency, result_.reason);
    return result_.status;
  }
  const Gate& gate = problem_.gates[next_gate_];
  const auto crossing = cross_gate(gate, before, now.position, problem_.align_tolerance, 3.0 * gate.radius);
  // Past the gate's point of the path without crossing its plane near the disc is a miss too (the
  // predicted track is checked up to that point only).
  const auto gate_arc = next_gate_arc();
  const bool went_past = !crossing && gate_arc && follower_->progress() > *gate_arc + 3.0 * gate.radius;
  if (crossing || went_past) {
    if (crossing && crossing->passed) {
      result_.gates_passed.push_back({next_gate_, now.time, crossing->point, crossing->offset, crossing->angle});
      ++next_gate_;
      gate_approach_tries_ = 0;
      if (next_gate_ == problem_.gates.size()) {
        finish(FlightStatus::ok);
        return result_.status;
      }
    } else if (!plan_global(PlanEvent::Kind::global_replan)) {  // missed it: come round again
      take_emergency("gate missed and no global route back to it");
    } else {
      handle_blockage();
    }
  } else if (follower_->finished() && !plan_global(PlanEvent::Kind::global_replan)) {
    take_emergency("route ended before the last gate and no global route");
  }
  if (result_.status == FlightStatus::running && now.time > max_time_) finish(FlightStatus::failed, "time limit");
  return result_.status;
}

void FlightRuntime::follow(std::vector<Eigen::Vector3d> points, std::vector<int> gate_tags) {
  assert(points.size() == gate_tags.size() && points.size() >= 2);
  path_ = std::move(points);
  path_arc_ = arc_lengths(path_);
  gate_tags_ = std::move(gate_tags);
  follower_.emplace(guidance_, path_);
  ++path_version_;
}

std::optional<double> FlightRuntime::next_gate_arc() const {
  for (std::size_t i = 0; i < path_.size(); ++i)
    if (gate_tags_[i] == static_cast<int>(next_gate_)) return path_arc_[i];
  return std::nullopt;
}

bool FlightRuntime::plan_global(PlanEvent::Kind kind) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::span<const Gate> remaining(problem_.gates.data() + next_gate_, problem_.gates.size() - next_gate_);
  // The local plans' margin: with thin layers (a shallow mu_max) the lattice's own 1 m would put route
  // cells over a roof inside the blockage check's margin, and every detour would end on them again.
  std::optional<GlobalRoute> route = global_->plan(model_->state(), remaining, known(), plan_margin());
  const double ms = elapsed_ms(t0);
  const bool ok = route && route->points.size() >= 2 && route->gate_points.size() == remaining.size();
  result_.events.push_back({kind, model_->state().time, ok, route ? route->expanded : 0, ms});
  result_.global_time_ms += ms;
  if (kind != PlanEvent::Kind::global_initial) ++result_.replans;
  if (!route) return false;
  result_.global_expanded += route->expanded;
  result_.global_revisited += route->revisited;
  result_.global_routes.push_back(*route);
  if (!ok) return false;
  std::vector<int> tags(route->points.size(), -1);
  for (std::size_t k = 0; k < route->gate_points.size(); ++k) tags[route->gate_points[k]] = static_cast<int>(next_gate_ + k);
  follow(route->points, std::move(tags));
  check_astray_ = true;
  gate_approach_tries_ = 0;
  return true;
}

bool FlightRuntime::plan_local(const LocalGoal& goal, PlanEvent::Kind kind, double resume_arc,
                               const Eigen::Vector3d& exit_direction) {
  const auto t0 = std::chrono::steady_clock::now();
  LocalPlan plan = local_->plan(model_->state(), goal, known(), plan_margin());
  const double ms = elapsed_ms(t0);
  result_.events.push_back({kind, model_->state().time, plan.found, plan.expanded, ms});
  result_.local_time_ms += ms;
  result_.local_expanded += plan.expanded;
  if (kind == PlanEvent::Kind::local_detour) ++result_.replans;
  const bool usable = plan.found && plan.points.size() >= 2;
  std::vector<Eigen::Vector3d> points = plan.points;
  result_.local_plans.push_back(std::move(plan));
  if (!usable) return false;

  // The local path, a short run along the goal direction (for a gate: through its centre, the approach
  // ends that run before it), then the old path beyond the goal.
  std::vector<int> tags(points.size(), -1);
  const double run = 0.5 * model_->limits().min_turn_radius;
  if (kind == PlanEvent::Kind::local_gate) {
    points.push_back(problem_.gates[next_gate_].position);
    tags.push_back(static_cast<int>(next_gate_));
  }
  points.push_back(points.back() + exit_direction.normalized() * run);
  tags.push_back(-1);
  for (std::size_t i = 0; i < path_.size(); ++i) {
    if (path_arc_[i] <= resume_arc + run) continue;
    points.push_back(path_[i]);
    tags.push_back(gate_tags_[i] == static_cast<int>(next_gate_) && kind == PlanEvent::Kind::local_gate ? -1 : gate_tags_[i]);
  }
  if (points.size() < 2) return false;
  follow(std::move(points), std::move(tags));
  return true;
}

std::optional<FlightRuntime::Blockage> FlightRuntime::predicted_trouble() {
  TrackPrediction& p = prediction_;
  if (p.path_version != path_version_ || !p.model) {
    p = {};
    p.path_version = path_version_;
    p.first_step = step_index_;
    p.model = model_->clone();
    p.follower = *follower_;
  }
  const std::size_t flown = std::min(step_index_ - p.first_step, p.points.size());
  p.points.erase(p.points.begin(), p.points.begin() + static_cast<std::ptrdiff_t>(flown));
  p.progress.erase(p.progress.begin(), p.progress.begin() + static_cast<std::ptrdiff_t>(flown));
  p.checked -= std::min(p.checked, flown);
  p.first_step = step_index_;
  // As far ahead as the sensor sees; the path past its end is extended straight on.
  const double dt = settings_.control_step;
  const auto steps = static_cast<std::size_t>(std::ceil(problem_.sensor_range / model_->limits().speed / dt));
  while (p.points.size() < steps) {
    p.model->advance(p.follower->command(p.model->state()), dt);
    p.points.push_back(p.model->state().position);
    p.progress.push_back(p.follower->progress());
  }
  // Too close: half the margin of the plans (the prediction is exact, the margin is for the map's
  // resolution). Astray: a turn radius from the path, where the guidance no longer tracks it (an aircraft
  // that cannot climb as steeply as the lattice route while turning circles below it); a local plan of
  // the model's own primitives is tried once, else the route is kept. Up to the next gate only: the
  // approach is refined there, and the path beyond is checked once the gate is passed.
  const double near = 0.5 * settings_.clearance_margin;
  const double astray = model_->limits().min_turn_radius;
  const double gate_arc = next_gate_arc().value_or(path_arc_.back());
  for (; p.checked < p.points.size() && p.progress[p.checked] <= gate_arc; ++p.checked) {
    const Eigen::Vector3d& x = p.points[p.checked];
    const double s = p.progress[p.checked];
    if (known().clearance(x, near) < near) return Blockage{s, s};
    if (check_astray_ && (x - follower_->point_at(s)).norm() > astray) return Blockage{s, s, true};
  }
  return std::nullopt;
}

std::optional<FlightRuntime::Blockage> FlightRuntime::blocked_ahead() {
  // Walk the path ahead in pieces of at most kPiece metres, so the blockage is located to that precision
  // however long the path's segments are.
  constexpr double kPiece = 4.0;
  const double margin = settings_.clearance_margin;
  const double s0 = follower_->progress();
  const double horizon = s0 + problem_.sensor_range;
  const double end = path_arc_.back();
  std::optional<Blockage> blocked;
  for (double s = s0; s < end; s += kPiece) {
    if (!blocked && s > horizon) break;
    const double next = std::min(s + kPiece, end);
    if (!known().segment_free(follower_->point_at(s), follower_->point_at(next), margin)) {
      if (!blocked) blocked = Blockage{s, next};
      blocked->last = next;
    } else if (blocked) {
      break;
    }
  }
  if (const auto trouble = predicted_trouble(); trouble && (!blocked || trouble->first < blocked->first)) {
    blocked = trouble;
    blocked->first = blocked->last = std::max(trouble->first, s0);
  }
  return blocked;
}

bool FlightRuntime::handle_blockage() {
  // Detour locally as often as new blockages come into view (each detour is checked like the path it
  // replaced); the first local failure, or a chain of detours that never clears the path, falls back to
  // one global replan, a second one to the emergency plan.
  constexpr int kMaxDetours = 8;
  bool replanned = false;
  int detours = 0;
  for (;;) {
    const auto blocked = blocked_ahead();
    if (!blocked) return true;
    if (detours == kMaxDetours) {
      if (replanned || !plan_global(PlanEvent::Kind::global_replan)) break;
      replanned = true;
      detours = 0;
      continue;
    }
    ++detours;
    if (blocked->advisory) check_astray_ = false;
    if (plan_detour(*blocked) || blocked->advisory) continue;
    if (replanned || !plan_global(PlanEvent::Kind::global_replan)) break;
    replanned = true;
    detours = 0;
  }
  if (!blocked_ahead()) return true;
  take_emergency("local and global planners failed to get past a blockage");
  return false;
}

bool FlightRuntime::plan_detour(const Blockage& blocked) {
  // The subgoal: free path `subgoal_beyond` past the blockage, or the next gate if that comes first. If no
  // plan reaches it, a second one `subgoal_beyond` further: a subgoal on a steep stretch of the lattice
  // route (45 degree climbs with corners) can lie just beyond what the aircraft can climb in that distance
  // (the F-16 from a level start needs some 9000 expansions for one 40 m up a 45 degree climb, 100 for
  // one 10 m further), and keeping the route instead leaves it circling below the climb.
  const double end = path_arc_.back();
  const double margin = settings_.clearance_margin;
  double s = blocked.last;
  for (int attempt = 0; attempt < 2; ++attempt) {
    s += settings_.subgoal_beyond;
    while (s < end && known().clearance(follower_->point_at(s), 2 * margin) < 2 * margin) s += 2.0;
    const auto gate_arc = next_gate_arc();
    if (gate_arc && *gate_arc <= s) {
      const Gate& gate = problem_.gates[next_gate_];
      gate_approach_tries_ = kGateApproachTries;
      return plan_local(gate_goal(gate), PlanEvent::Kind::local_gate, *gate_arc, gate.normal);
    }
    const Eigen::Vector3d direction = follower_->point_at(s + 1.0) - follower_->point_at(s - 1.0);
    LocalGoal goal;
    goal.pose = pose_along(follower_->point_at(s), direction);
    if (plan_local(goal, PlanEvent::Kind::local_detour, s, direction)) return true;
  }
  return false;
}

LocalGoal FlightRuntime::gate_goal(const Gate& gate) const {
  // Half a turn radius before the gate, on its axis: the straight run from there through the centre
  // passes the disc well inside and aligned even when the aircraft lags the curve of its approach.
  const double angle = 0.5 * problem_.align_tolerance;
  const Eigen::Vector3d before = gate.position - 0.5 * model_->limits().min_turn_radius * gate.normal;
  return {pose_along(before, gate.normal), 0.4 * gate.radius, angle, angle};
}

void FlightRuntime::refine_gate() {
  // From gate_refine_distance the route still has room to line up with a gate it curls into (a lattice
  // route meets a gate whose heading lies between two lattice directions up to 22.5 degrees off). A
  // search to so far a goal can fail where one from closer succeeds: a failure is tried once more from
  // 60 % of the distance. On a second failure the route still leads through the gate.
  constexpr double kSecondTry = 0.6;
  if (gate_approach_tries_ >= kGateApproachTries) return;
  const auto gate_arc = next_gate_arc();
  const double distance = settings_.gate_refine_distance * (gate_approach_tries_ == 0 ? 1.0 : kSecondTry);
  if (!gate_arc || *gate_arc - follower_->progress() > distance) return;
  ++gate_approach_tries_;
  const Gate& gate = problem_.gates[next_gate_];
  if (plan_local(gate_goal(gate), PlanEvent::Kind::local_gate, *gate_arc, gate.normal))
    gate_approach_tries_ = kGateApproachTries;
}

void FlightRuntime::update_emergency() {
  const auto t0 = std::chrono::steady_clock::now();
  emergency_plan_ = emergency_planner_.plan(model_->state(), known());
  result_.emergency_update_ms.push_back(elapsed_ms(t0));
  last_emergency_update_ = model_->state().time;
}

void FlightRuntime::take_emergency(const std::string& reason) {
  result_.reason = reason;
  ++result_.emergencies;
  result_.events.push_back({PlanEvent::Kind::emergency, model_->state().time, emergency_plan_.safe, 0, 0.0});
  result_.emergency = emergency_plan_;
  flying_emergency_ = true;
  std::vector<int> tags(emergency_plan_.path.size(), -1);
  follow(emergency_plan_.path, std::move(tags));
  // Fly to the loiter and once round it.
  const double circle = 2 * std::numbers::pi * emergency_plan_.radius;
  emergency_end_time_ = model_->state().time + (emergency_plan_.approach_length + circle) / model_->limits().speed;
}

void FlightRuntime::record_sample() {
  const AircraftState s = model_->state();
  result_.trajectory.push_back({s.time, s.position, s.yaw, s.pitch, s.roll});
  last_sample_time_ = s.time;
}

void FlightRuntime::finish(FlightStatus status, std::string reason) {
  if (result_.trajectory.empty() || result_.trajectory.back().t < model_->state().time) record_sample();
  result_.status = status;
  if (!reason.empty()) result_.reason = std::move(reason);
}

}  // namespace slalom::planning::runtime
