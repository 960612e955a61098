#include "slalom/planning/runtime/flight_runtime.hpp"

#include "slalom/planning/analytic_shot.hpp"
#include "slalom/planning/dubins_airplane.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>

namespace slalom::planning::runtime {
namespace {

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// Wall time (what the aircraft waits for) and this thread's CPU time since construction.
struct CallClock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = thread_cpu_ms();
  double wall_ms() const { return elapsed_ms(wall); }
  double cpu_ms() const { return thread_cpu_ms() - cpu; }
};

std::vector<double> arc_lengths(const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> arc{0.0};
  for (std::size_t i = 1; i < points.size(); ++i) arc.push_back(arc.back() + (points[i] - points[i - 1]).norm());
  return arc;
}

// Every state of a flown stretch keeps `margin` from the moving obstacles as predicted at its time.
bool clear_of(const TrafficPrediction& traffic, const std::vector<AircraftState>& flown, double margin) {
  return traffic.empty() || std::all_of(flown.begin(), flown.end(), [&](const AircraftState& x) {
           return traffic.clearance(x.position, x.time) > margin;
         });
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

const char* to_string(GateApproach approach) {
  switch (approach) {
    case GateApproach::route: return "route";
    case GateApproach::refined: return "refined";
    case GateApproach::shot: return "shot";
    case GateApproach::come_around: return "come_around";
  }
  return "?";
}

const char* to_string(PlanEvent::Kind kind) {
  switch (kind) {
    case PlanEvent::Kind::global_initial: return "global_initial";
    case PlanEvent::Kind::local_detour: return "local_detour";
    case PlanEvent::Kind::local_gate: return "local_gate";
    case PlanEvent::Kind::gate_shot: return "gate_shot";
    case PlanEvent::Kind::come_around: return "come_around";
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
  f_ = {};
  model_->reset(problem.start);
  f_.last_sample_time = model_->state().time;
  f_.traffic = TrafficPrediction(settings_.traffic_drift);
  for (const MovingObstacle& o : problem_.traffic) result_.traffic.push_back({.obstacle = o.id});
  record_sample();

  problem_.world->sense(model_->state().position, problem_.sensor_range);
  sense_traffic(problem_.traffic, model_->state().position, problem_.sensor_range, model_->state().time, f_.traffic);
  if (!meet_traffic(model_->state())) return;
  update_emergency();
  if (problem_.gates.empty()) {
    finish(FlightStatus::ok);
    return;
  }
  if (!plan_global(PlanEvent::Kind::global_initial)) {
    take_emergency("no global route over the known map");
    return;
  }
  f_.max_time = model_->state().time + 4.0 * f_.path_arc.back() / model_->limits().speed + 300.0;
  handle_blockage();
}

void FlightRuntime::add_traffic(const MovingObstacle& obstacle) {
  assert(std::none_of(problem_.traffic.begin(), problem_.traffic.end(),
                      [&](const MovingObstacle& o) { return o.id == obstacle.id; }));
  problem_.traffic.push_back(obstacle);
  result_.traffic.push_back({.obstacle = obstacle.id});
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
  // Moving obstacles are sensed every step: each sensing corrects their prediction, and the blockage
  // check below rechecks the predicted track against it, so a detour that no longer holds is replanned.
  sense_traffic(problem_.traffic, before, problem_.sensor_range, model_->state().time, f_.traffic);
  if (changed) f_.prediction.checked = 0;
  if (changed || model_->state().time - f_.last_emergency_update >= settings_.emergency_period - 1e-9) update_emergency();
  // The path ahead is checked every step, not only when the map changes: an obstacle sensed at the edge of
  // the range may lie further along a curving path than the horizon, and comes into it later.
  if (f_.mode != Mode::emergency && handle_blockage()) refine_gate();

  model_->advance(f_.follower->command(model_->state()), dt);
  ++f_.step_index;
  const AircraftState now = model_->state();
  if (now.time - f_.last_sample_time >= settings_.sample_period - 1e-9) record_sample();

  if (!known().point_free(now.position)) {
    finish(FlightStatus::failed, "collision with a known obstacle");
    return result_.status;
  }
  if (!meet_traffic(now)) return result_.status;
  if (f_.mode == Mode::emergency) {
    if (now.time >= f_.emergency_end_time) finish(FlightStatus::emergency, result_.reason);
    return result_.status;
  }
  const Gate& gate = next_gate_ref();
  const auto crossing = cross_gate(gate, before, now.position, problem_.align_tolerance, 3.0 * gate.radius);
  // Past the gate's point of the path without crossing its plane near the disc is a miss too (the
  // predicted track is checked up to that point only), and so is the end of a path that led through it.
  const auto gate_arc = next_gate_arc();
  const bool went_past =
      !crossing && gate_arc && (f_.follower->progress() > *gate_arc + 3.0 * gate.radius || f_.follower->finished());
  if (crossing && crossing->passed) {
    result_.gates_passed.push_back(
        {f_.next_gate, now.time, crossing->point, crossing->offset, crossing->angle, f_.gate.approach, f_.gate.misses});
    ++f_.next_gate;
    f_.gate = {};
    if (f_.mode != Mode::route_kept) f_.mode = Mode::route;
    if (f_.next_gate == problem_.gates.size()) finish(FlightStatus::ok);
  } else if (crossing || went_past || stalled()) {
    handle_miss();
  } else if (f_.follower->finished()) {
    replan_or_emergency("route ended before the last gate and no global route");
  }
  // Replanning that never gets the aircraft through the gate is not progress either.
  constexpr std::size_t kMaxReplansPerGate = 12;
  if (result_.status == FlightStatus::running && f_.gate.replans > kMaxReplansPerGate)
    fail_gate(std::to_string(f_.gate.replans) + " global replans without passing it" +
              (f_.gate.last_failure.empty() ? "" : "; " + f_.gate.last_failure));
  if (result_.status == FlightStatus::running && now.time > f_.max_time) finish(FlightStatus::failed, "time limit");
  return result_.status;
}

void FlightRuntime::handle_miss() {
  // The first miss comes round on a global replan, whose approach is refined again with four times the
  // search budget from further back; from the second miss the come-around is tried first. A gate missed
  // kMaxMisses times cannot be flown from here: the flight ends at once, naming it.
  constexpr std::size_t kMaxMisses = 4;
  GateAttempt& g = f_.gate;
  ++g.misses;
  if (g.misses >= kMaxMisses) {
    fail_gate("missed " + std::to_string(g.misses) + " times" + (g.last_failure.empty() ? "" : "; " + g.last_failure));
    return;
  }
  if (!replan_or_emergency("gate missed and no global route back to it")) return;
  if (g.misses >= 2 && come_around()) return;
  handle_blockage();
}

bool FlightRuntime::stalled() {
  // Two full turns' worth of flight that got less than a quarter of it along the path: the aircraft circles
  // below or beside a path it cannot fly (a climb too steep while banked), which no check above sees.
  const double window = 4 * std::numbers::pi * model_->limits().min_turn_radius;
  const double flown = (model_->state().time - f_.watch.time) * model_->limits().speed;
  if (flown < window) return false;
  const bool stuck = f_.follower->progress() - f_.watch.progress < 0.25 * window;
  f_.watch = {model_->state().time, f_.follower->progress()};
  if (stuck) f_.gate.last_failure = "the aircraft circled without making progress along its path";
  return stuck;
}

void FlightRuntime::fail_gate(const std::string& why) {
  finish(FlightStatus::failed, "gate " + std::to_string(f_.next_gate + 1) + " cannot be flown: " + why);
}

void FlightRuntime::follow(std::vector<Eigen::Vector3d> points, std::vector<int> gate_tags) {
  assert(points.size() == gate_tags.size() && points.size() >= 2);
  f_.path = std::move(points);
  f_.path_arc = arc_lengths(f_.path);
  f_.gate_tags = std::move(gate_tags);
  f_.follower.emplace(guidance_, f_.path);
  ++f_.path_version;
  f_.watch = {model_->state().time, 0.0};
}

std::optional<double> FlightRuntime::next_gate_arc() const {
  for (std::size_t i = 0; i < f_.path.size(); ++i)
    if (f_.gate_tags[i] == static_cast<int>(f_.next_gate)) return f_.path_arc[i];
  return std::nullopt;
}

bool FlightRuntime::plan_global(PlanEvent::Kind kind) {
  const CallClock clock;
  const std::span<const Gate> remaining(problem_.gates.data() + f_.next_gate, problem_.gates.size() - f_.next_gate);
  // The local plans' margin: with thin layers (a shallow mu_max) the lattice's own 1 m would put route
  // cells over a roof inside the blockage check's margin, and every detour would end on them again.
  GlobalRoute route = global_->plan(model_->state(), remaining, known(), plan_margin());
  const double ms = clock.wall_ms();
  const bool ok = route.found && route.points.size() >= 2 && route.gate_points.size() == remaining.size();
  record_event(kind, ok, route.expanded, ms, clock.cpu_ms());
  result_.global_time_ms += ms;
  result_.global_expanded += route.expanded;
  result_.global_revisited += route.revisited;
  if (kind != PlanEvent::Kind::global_initial) {
    ++result_.replans;
    ++f_.gate.replans;
  }
  if (!ok) {
    f_.gate.last_failure = "no global route to it (" + std::to_string(route.expanded) + " expansions)";
    return false;
  }
  result_.global_routes.push_back(route);
  std::vector<int> tags(route.points.size(), -1);
  for (std::size_t k = 0; k < route.gate_points.size(); ++k)
    tags[route.gate_points[k]] = static_cast<int>(f_.next_gate + k);
  follow(std::move(route.points), std::move(tags));
  f_.mode = Mode::route;
  f_.gate.refinements = 0;
  f_.gate.shot_tried = false;
  f_.gate.approach = GateApproach::route;
  return true;
}

bool FlightRuntime::replan_or_emergency(const std::string& reason) {
  if (plan_global(PlanEvent::Kind::global_replan)) return true;
  take_emergency(reason);
  return false;
}

bool FlightRuntime::plan_local(const LocalGoal& goal, PlanEvent::Kind kind, double resume_arc,
                               const Eigen::Vector3d& exit_direction, unsigned effort) {
  const CallClock clock;
  LocalPlan plan = local_->plan_in_traffic(model_->state(), goal, known(), plan_margin(), effort, f_.traffic);
  const double ms = clock.wall_ms();
  record_event(kind, plan.found, plan.expanded, ms, clock.cpu_ms());
  result_.local_time_ms += ms;
  result_.local_expanded += plan.expanded;
  if (kind == PlanEvent::Kind::local_detour) ++result_.replans;
  const bool usable = plan.found && plan.points.size() >= 2;
  const bool shot = plan.shot;
  std::vector<Eigen::Vector3d> points = plan.points;
  if (!usable && kind == PlanEvent::Kind::local_gate)
    f_.gate.last_failure = "the approach search failed (" + std::to_string(plan.expanded) + " expansions)";
  result_.local_plans.push_back(std::move(plan));
  if (!usable) return false;

  const bool to_gate = kind == PlanEvent::Kind::local_gate;
  if (to_gate) {
    // An approach planned round traffic that the old path or the direct curve would have met is a detour
    // for that traffic, though no blockage asked for it (the search sees the predictions before it does).
    for (const std::size_t id : traffic_on_way_to_gate(goal)) count_detour(id);
  }
  follow_local(std::move(points), to_gate, resume_arc, exit_direction);
  if (to_gate) f_.gate.approach = shot ? GateApproach::shot : GateApproach::refined;
  return true;
}

void FlightRuntime::follow_local(std::vector<Eigen::Vector3d> points, bool to_gate, double resume_arc,
                                 const Eigen::Vector3d& exit_direction) {
  // For a gate the approach ends the run before its centre, so the run passes through it.
  std::vector<int> tags(points.size(), -1);
  const double run = 0.5 * model_->limits().min_turn_radius;
  if (to_gate) {
    points.push_back(next_gate_ref().position);
    tags.push_back(static_cast<int>(f_.next_gate));
  }
  points.push_back(points.back() + exit_direction.normalized() * run);
  tags.push_back(-1);
  for (std::size_t i = 0; i < f_.path.size(); ++i) {
    if (f_.path_arc[i] <= resume_arc + run) continue;
    points.push_back(f_.path[i]);
    tags.push_back(f_.gate_tags[i] == static_cast<int>(f_.next_gate) && to_gate ? -1 : f_.gate_tags[i]);
  }
  follow(std::move(points), std::move(tags));
  if (to_gate) f_.mode = Mode::approach;
}

void FlightRuntime::count_detour(std::size_t id) {
  for (TrafficEncounter& e : result_.traffic)
    if (e.obstacle == id) ++e.detours;
}

std::vector<std::size_t> FlightRuntime::traffic_on_way_to_gate(const LocalGoal& goal) const {
  // Two ways the aircraft would have flown without the traffic: the path up to the gate, and the direct
  // Dubins-airplane curve to the approach's goal (the shot a search tries first). Each is timed at the
  // cruise speed, an estimate of the follower's timing, and held against the predictions with the margin
  // the local plans keep.
  std::vector<std::size_t> met;
  if (f_.traffic.empty() || !f_.follower) return met;
  const double near = plan_margin();
  const double speed = model_->limits().speed;
  const double now = model_->state().time;
  const auto check = [&](const Eigen::Vector3d& p, double arc) {
    const double t = now + arc / speed;
    if (f_.traffic.clearance(p, t) >= near) return;
    if (const auto id = f_.traffic.nearest_id(p, t); id && std::find(met.begin(), met.end(), *id) == met.end()) met.push_back(*id);
  };
  constexpr double kStep = 2.0;
  const double s0 = f_.follower->progress();
  const double end = next_gate_arc().value_or(f_.path_arc.back());
  for (double s = s0; s <= end; s += kStep) check(f_.follower->point_at(s), s - s0);
  const AircraftState& from = model_->state();
  const DubinsAirplanePath direct =
      dubins_airplane_path({from.position, from.yaw, from.pitch}, goal.pose, model_->limits(), VerticalProfile::match_pitch);
  double arc = 0.0;
  Eigen::Vector3d previous = from.position;
  for (const Pose& p : direct.sample(kStep)) {
    arc += (p.position - previous).norm();
    previous = p.position;
    check(p.position, arc);
  }
  return met;
}

std::optional<FlightRuntime::Blockage> FlightRuntime::predicted_trouble() {
  TrackPrediction& p = f_.prediction;
  if (p.path_version != f_.path_version || !p.model) {
    p = {};
    p.path_version = f_.path_version;
    p.first_step = f_.step_index;
    p.model = model_->clone();
    p.follower = *f_.follower;
  }
  const std::size_t flown = std::min(f_.step_index - p.first_step, p.points.size());
  p.points.erase(p.points.begin(), p.points.begin() + static_cast<std::ptrdiff_t>(flown));
  p.progress.erase(p.progress.begin(), p.progress.begin() + static_cast<std::ptrdiff_t>(flown));
  p.checked -= std::min(p.checked, flown);
  p.first_step = f_.step_index;
  // As far ahead as the sensor sees; the path past its end is extended straight on.
  const double dt = settings_.control_step;
  const auto steps = static_cast<std::size_t>(std::ceil(problem_.sensor_range / model_->limits().speed / dt));
  while (p.points.size() < steps) {
    p.model->advance(p.follower->command(p.model->state()), dt);
    p.points.push_back(p.model->state().position);
    p.progress.push_back(p.follower->progress());
  }
  // Too close: half the margin of the plans (the prediction is exact, the margin is for the map's
  // resolution). Astray (on a global route only): a turn radius from the path, where the guidance no
  // longer tracks it (an aircraft that cannot climb as steeply as the lattice route while turning circles
  // below it); a local plan of the model's own primitives is tried once, else the route is kept. Up to the
  // next gate only: the approach is refined there, and the path beyond is checked once the gate is passed.
  const double near = 0.5 * settings_.clearance_margin;
  const double astray = model_->limits().min_turn_radius;
  const double gate_arc = next_gate_arc().value_or(f_.path_arc.back());
  std::optional<Blockage> trouble;
  for (; p.checked < p.points.size() && p.progress[p.checked] <= gate_arc; ++p.checked) {
    const Eigen::Vector3d& x = p.points[p.checked];
    const double s = p.progress[p.checked];
    if (known().clearance(x, near) < near) {
      trouble = Blockage{s, s};
      break;
    }
    if (f_.mode == Mode::route && (x - f_.follower->point_at(s)).norm() > astray) {
      trouble = Blockage{s, s, true};
      break;
    }
  }
  // The moving obstacles' predictions change with every sensing: the whole track is checked against them
  // each step, each point at the time the aircraft will be there, with the same margin (the predictions'
  // own uncertainty, growing with how far ahead they reach, is part of their clearance).
  const double now = model_->state().time;
  for (std::size_t k = 0; !f_.traffic.empty() && k < p.points.size(); ++k) {
    const double s = p.progress[k];
    if (s > gate_arc || (trouble && s >= trouble->first)) break;
    const double t = now + static_cast<double>(k + 1) * dt;
    if (f_.traffic.clearance(p.points[k], t) < near) {
      trouble = Blockage{s, s, false, f_.traffic.nearest_id(p.points[k], t)};
      break;
    }
  }
  return trouble;
}

std::optional<FlightRuntime::Blockage> FlightRuntime::blocked_ahead() {
  // Walk the path ahead in pieces of at most kPiece metres, so the blockage is located to that precision
  // however long the path's segments are.
  constexpr double kPiece = 4.0;
  const double margin = settings_.clearance_margin;
  const double s0 = f_.follower->progress();
  const double horizon = s0 + problem_.sensor_range;
  const double end = f_.path_arc.back();
  std::optional<Blockage> blocked;
  for (double s = s0; s < end; s += kPiece) {
    if (!blocked && s > horizon) break;
    const double next = std::min(s + kPiece, end);
    if (!known().segment_free(f_.follower->point_at(s), f_.follower->point_at(next), margin)) {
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
  // replaced). The first local failure, or a chain of detours that never clears the path, falls back to
  // one global replan; the second time, to the emergency plan.
  constexpr int kMaxDetours = 8;
  for (int round = 0; round < 2; ++round) {
    if (round == 1 && !plan_global(PlanEvent::Kind::global_replan)) break;
    for (int detours = 0;; ++detours) {
      const auto blocked = blocked_ahead();
      if (!blocked) return true;
      if (detours == kMaxDetours) break;
      if (blocked->moving) {
        // A moving obstacle: the global route ignores it, so only a local plan can help. When none clears
        // it (two detours, as for a second obstacle behind the first), the path is kept and planned
        // again a second later against the corrected prediction, instead of replanning globally.
        const double now = model_->state().time;
        if (now < f_.traffic_retry_time) return true;
        const bool detoured = detours < 2 && plan_detour(*blocked);
        if (!detoured) {
          f_.traffic_retry_time = now + 1.0;
          return true;
        }
        count_detour(*blocked->moving);
        continue;
      }
      if (blocked->advisory) f_.mode = Mode::route_kept;
      if (!plan_detour(*blocked) && !blocked->advisory) break;
    }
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
  const double end = f_.path_arc.back();
  const double margin = settings_.clearance_margin;
  // Among traffic the subgoal must also be clear of the predicted obstacles while the aircraft may get
  // there: from its distance along the path at the cruise speed to half as long again plus 5 s (a detour
  // is longer). A subgoal that an obstacle moving along the path occupies then cost a search its whole
  // budget (2500 expansions, 50-90 ms) before the next one, 40 m further, was found in a few dozen.
  const double s0 = f_.follower->progress(), now = model_->state().time, speed = model_->limits().speed;
  const auto clear_then = [&](double arc) {
    if (f_.traffic.empty()) return true;
    const Eigen::Vector3d p = f_.follower->point_at(arc);
    const double eta = (arc - s0) / speed;
    for (double t = eta; t <= 1.5 * eta + 5.0; t += 1.0)
      if (f_.traffic.clearance(p, now + t) < 2 * margin) return false;
    return true;
  };
  double s = blocked.last;
  for (int attempt = 0; attempt < 2; ++attempt) {
    s += settings_.subgoal_beyond;
    while (s < end && (known().clearance(f_.follower->point_at(s), 2 * margin) < 2 * margin || !clear_then(s))) s += 2.0;
    const auto gate_arc = next_gate_arc();
    if (gate_arc && *gate_arc <= s) {
      const Gate& gate = next_gate_ref();
      return plan_local(gate_goal(gate, 0.5), PlanEvent::Kind::local_gate, *gate_arc, gate.normal);
    }
    const Eigen::Vector3d direction = f_.follower->point_at(s + 1.0) - f_.follower->point_at(s - 1.0);
    LocalGoal goal;
    goal.pose = pose_along(f_.follower->point_at(s), direction);
    if (plan_local(goal, PlanEvent::Kind::local_detour, s, direction)) return true;
  }
  return false;
}

LocalGoal FlightRuntime::gate_goal(const Gate& gate, double before_rh) const {
  // On the gate's axis, `before_rh` turn radii before it: the straight run from there through the centre
  // passes the disc well inside and aligned even when the aircraft lags the curve of its approach. A gate
  // pitched beyond mu_max (20 degrees for the F-16's 10) is approached at the pitch the aircraft can hold,
  // within what is left of the alignment tolerance: a goal pitch band that only touches mu_max is reached
  // by chance.
  const double align = problem_.align_tolerance, mu = model_->limits().max_climb;
  const Eigen::Vector3d before = gate.position - before_rh * model_->limits().min_turn_radius * gate.normal;
  Pose pose = pose_along(before, gate.normal);
  const double excess = std::abs(pose.pitch) - mu;
  double pitch_tolerance = 0.5 * align;
  if (excess > 0) {
    pose.pitch = std::clamp(pose.pitch, -mu, mu);
    pitch_tolerance = std::max(0.5 * align - excess, 0.25 * align);
  }
  return {pose, 0.4 * gate.radius, 0.5 * align, pitch_tolerance};
}

void FlightRuntime::refine_gate() {
  // The approach is refined once the gate is gate_refine_distance ahead, along the path or along the
  // shortest Dubins-airplane path to the approach pose, whichever comes first: a lattice route meets a
  // gate whose heading lies between two lattice directions (up to 22.5 degrees off the nearest) by curling
  // into it, and at 100 m of such a path the aircraft can be 35 m from the gate heading away from it. A
  // failure is tried once more from 60 % of the distance (a far goal can be out of the search's reach
  // where a nearer one is not), then by the come-around; if that fails too the route, which leads through
  // the gate on the lattice, is kept. After a miss the search gets four times the budget, from further back.
  constexpr int kTries = 2;
  constexpr double kSecondTry = 0.6;
  if (f_.mode == Mode::approach || f_.gate.refinements >= kTries) return;
  const auto gate_arc = next_gate_arc();
  if (!gate_arc) return;
  const bool missed = f_.gate.misses > 0;
  const Gate& gate = next_gate_ref();
  const LocalGoal goal = gate_goal(gate, 0.5);
  const AircraftState now = model_->state();
  // Asked every control step, for the far shot's distance and the search's: the direct curve's length
  // is found once.
  std::optional<double> direct;
  const auto within = [&](double distance) {
    if (*gate_arc - f_.follower->progress() <= distance) return true;
    if (!direct) direct = dubins_airplane_length({now.position, now.yaw, now.pitch}, goal.pose, model_->limits()).length;
    return *direct <= distance;
  };
  // After a miss the far shot, which is what the first pass flew or could not, is not tried again.
  if (settings_.gate_shot_distance > 0 && !missed && !f_.gate.shot_tried && f_.gate.refinements == 0 &&
      within(settings_.gate_shot_distance)) {
    f_.gate.shot_tried = true;
    if (shoot_gate(goal, *gate_arc)) return;
  }
  const double distance =
      settings_.gate_refine_distance * (f_.gate.refinements == 0 ? 1.0 : kSecondTry) * (missed ? 1.5 : 1.0);
  if (!within(distance)) return;
  ++f_.gate.refinements;
  if (plan_local(goal, PlanEvent::Kind::local_gate, *gate_arc, gate.normal, missed ? 4u : 1u)) return;
  if (f_.gate.refinements == kTries) come_around();
}

bool FlightRuntime::shoot_gate(const LocalGoal& goal, double gate_arc) {
  const CallClock clock;
  AnalyticShotSettings shot_settings;
  shot_settings.control_step = settings_.control_step;
  const AnalyticShot shot =
      fly_analytic_shot(*model_, model_->state(), goal, known(), plan_margin(), shot_settings, &f_.traffic);
  const bool ok = shot.accepted() && clear_of(f_.traffic, shot.flown, plan_margin());
  if (!ok && !f_.traffic.empty()) {
    // A shot turned down for the traffic alone leaves the aircraft on a way round it: a detour for the
    // traffic the direct curve would have met.
    const std::vector<std::size_t> met = traffic_on_way_to_gate(goal);
    if (!met.empty() && fly_analytic_shot(*model_, model_->state(), goal, known(), plan_margin(), shot_settings).accepted())
      for (const std::size_t id : met) count_detour(id);
  }
  record_event(PlanEvent::Kind::gate_shot, ok, shot.flown.size(), clock.wall_ms(), clock.cpu_ms());
  result_.local_time_ms += result_.events.back().time_ms;
  if (!ok) return false;
  follow_local(shot.points, true, gate_arc, next_gate_ref().normal);
  f_.gate.approach = GateApproach::shot;
  return true;
}

bool FlightRuntime::come_around() {
  // Candidates, in order: straight on for 0 or 2 Rh,min (out along the axis when the gate was just
  // missed), then the analytic shot (fly_analytic_shot: a Dubins-airplane path flown by a copy of the
  // model, kept when the flight keeps the plans' margin) to the gate axis 2, 3.5 or 5 Rh,min before the
  // gate, aligned and on the axis as closely as the refinement's goal; from there straight through the
  // centre and Rh,min/2 beyond, a stretch that must be free too. The first candidate that gets there is
  // followed, with the old path beyond the gate.
  const CallClock clock;
  const Gate& gate = next_gate_ref();
  const double rh = model_->limits().min_turn_radius;
  const AircraftState start = model_->state();
  AnalyticShotSettings shot_settings;
  shot_settings.control_step = settings_.control_step;
  std::size_t flown = 0;
  std::optional<std::vector<Eigen::Vector3d>> found;
  for (const double run_out : {0.0, 2.0}) {
    std::vector<Eigen::Vector3d> points{start.position};
    AircraftState from = start;
    if (run_out > 0.0) {
      const Eigen::Vector3d end = start.position + run_out * rh * Pose{start.position, start.yaw, 0.0}.direction();
      if (!known().segment_free(start.position, end, plan_margin())) continue;
      const auto model = model_->clone();
      PathFollower straight(guidance_, {start.position, end});
      while (!straight.finished() && flown < 100'000) {
        model->advance(straight.command(model->state()), settings_.control_step);
        points.push_back(model->state().position);
        ++flown;
      }
      from = model->state();
    }
    for (const double before : {2.0, 3.5, 5.0}) {
      const LocalGoal goal = gate_goal(gate, before);
      const Eigen::Vector3d beyond = gate.position + 0.5 * rh * gate.normal;
      if (!known().segment_free(goal.pose.position, beyond, plan_margin())) continue;
      const AnalyticShot shot = fly_analytic_shot(*model_, from, goal, known(), plan_margin(), shot_settings, &f_.traffic);
      flown += shot.flown.size();
      if (!shot.accepted() || !clear_of(f_.traffic, shot.flown, plan_margin())) continue;
      points.insert(points.end(), shot.points.begin() + 1, shot.points.end());
      points.push_back(gate.position);
      points.push_back(beyond);
      found = std::move(points);
      break;
    }
    if (found) break;
  }
  record_event(PlanEvent::Kind::come_around, found.has_value(), flown, clock.wall_ms(), clock.cpu_ms());
  result_.local_time_ms += result_.events.back().time_ms;
  if (!found) {
    f_.gate.last_failure = "no come-around is clear of obstacles and reaches its axis";
    return false;
  }
  std::vector<Eigen::Vector3d> points = std::move(*found);
  std::vector<int> tags(points.size(), -1);
  tags[tags.size() - 2] = static_cast<int>(f_.next_gate);
  if (const auto gate_arc = next_gate_arc())
    for (std::size_t i = 0; i < f_.path.size(); ++i) {
      if (f_.path_arc[i] <= *gate_arc + 0.5 * rh) continue;
      points.push_back(f_.path[i]);
      tags.push_back(f_.gate_tags[i] == static_cast<int>(f_.next_gate) ? -1 : f_.gate_tags[i]);
    }
  follow(std::move(points), std::move(tags));
  f_.mode = Mode::approach;
  f_.gate.approach = GateApproach::come_around;
  return true;
}

bool FlightRuntime::meet_traffic(const AircraftState& now) {
  for (std::size_t i = 0; i < problem_.traffic.size(); ++i) {
    const MovingObstacle& o = problem_.traffic[i];
    const double d = o.shape.distance(now.position, o.motion.position_at(now.time));
    TrafficEncounter& e = result_.traffic[i];
    if (d < e.closest) e.closest = d, e.closest_t = now.time;
    if (d <= 0.0) {
      finish(FlightStatus::failed, "collision with moving obstacle " + std::to_string(o.id));
      return false;
    }
  }
  return true;
}

void FlightRuntime::update_emergency() {
  const auto t0 = std::chrono::steady_clock::now();
  f_.emergency_plan = emergency_planner_.plan(model_->state(), known(), &f_.traffic);
  result_.emergency_update_ms.push_back(elapsed_ms(t0));
  f_.last_emergency_update = model_->state().time;
}

void FlightRuntime::take_emergency(const std::string& reason) {
  result_.reason = reason;
  ++result_.emergencies;
  record_event(PlanEvent::Kind::emergency, f_.emergency_plan.safe, 0, 0.0, 0.0);
  result_.emergency = f_.emergency_plan;
  f_.mode = Mode::emergency;
  std::vector<int> tags(f_.emergency_plan.path.size(), -1);
  follow(f_.emergency_plan.path, std::move(tags));
  // Fly to the loiter and once round it.
  const double circle = 2 * std::numbers::pi * f_.emergency_plan.radius;
  f_.emergency_end_time =
      model_->state().time + (f_.emergency_plan.approach_length + circle) / model_->limits().speed;
}

void FlightRuntime::record_event(PlanEvent::Kind kind, bool success, std::size_t expanded, double time_ms,
                                 double cpu_ms) {
  result_.events.push_back({kind, model_->state().time, success, expanded, time_ms, f_.next_gate, cpu_ms});
}

void FlightRuntime::record_sample() {
  const AircraftState s = model_->state();
  result_.trajectory.push_back({s.time, s.position, s.yaw, s.pitch, s.roll});
  f_.last_sample_time = s.time;
}

void FlightRuntime::finish(FlightStatus status, std::string reason) {
  if (result_.trajectory.empty() || result_.trajectory.back().t < model_->state().time) record_sample();
  result_.status = status;
  if (!reason.empty()) result_.reason = std::move(reason);
  if (f_.next_gate < problem_.gates.size()) result_.failed_gate = f_.next_gate;
}

}  // namespace slalom::planning::runtime
