#include "slalom/scene/course_flight.hpp"
#include "slalom/planning/angle_constants.hpp"

#include "slalom/scene/course_io.hpp"
#include "slalom/scene/course_validation.hpp"
#include "slalom/scene/sensed_environment.hpp"

#include "slalom/planning/f16/f16_aircraft_model.hpp"
#include "slalom/planning/point_mass_model.hpp"
#include "slalom/planning/primitive_generator.hpp"
#include "slalom/planning/runtime/lattice_route_planner.hpp"
#include "slalom/planning/runtime/local_search_planner.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <variant>

namespace slalom::scene {

namespace {

using planning::kDegToRad;

}  // namespace

planning::AircraftLimits aircraft_limits(const AircraftSpec& spec) {
  return {.speed = spec.speed,
          .min_turn_radius = spec.min_turn_radius,
          .min_vertical_turn_radius = spec.min_vertical_turn_radius,
          .max_climb = spec.max_climb_deg * kDegToRad};
}

planning::AircraftLimits flown_limits(const std::string& model, const AircraftSpec& spec) {
  if (model != "f16" || !(spec.speed > 0.0)) return aircraft_limits(spec);
  // The measurement flies the model for several milliseconds, and the editor's checks ask on every
  // change (a gate drag): the last speed's limits are kept.
  static std::mutex mutex;
  static std::optional<std::pair<double, planning::AircraftLimits>> last;
  const std::lock_guard lock(mutex);
  if (!last || last->first != spec.speed)
    last.emplace(spec.speed, planning::f16::f16_limits(planning::f16::F16ModelConfig{}, spec.speed));
  return last->second;
}

std::unique_ptr<planning::AircraftModel> make_aircraft_model(const std::string& model, const AircraftSpec& spec) {
  if (model == "point-mass") return std::make_unique<planning::PointMassModel>(aircraft_limits(spec));
  // The paper's 1/100 F-16 flies at the course's speed; its limits are measured, not taken from the file.
  if (model == "f16") {
    const planning::AircraftLimits limits = flown_limits(model, spec);
    // Far from the book's speeds (hundreds of ft/s) the model neither trims nor turns steadily.
    const auto usable = [](double v) { return std::isfinite(v) && v > 0.0; };
    if (!usable(limits.min_turn_radius) || !usable(limits.min_vertical_turn_radius) || !usable(limits.max_climb))
      throw std::invalid_argument("aircraft.speed: the f16 model has no steady flight envelope at " +
                                  format_number(spec.speed) + " m/s (it is measured flying near 2 m/s)");
    return std::make_unique<planning::f16::F16AircraftModel>(planning::f16::F16ModelConfig{}, limits);
  }
  throw std::invalid_argument("aircraft.model: unknown model '" + model + "' (expected point-mass or f16)");
}

std::vector<planning::MovingObstacle> moving_obstacles(const Course& course) {
  std::vector<planning::MovingObstacle> out;
  for (std::size_t i = 0; i < course.obstacles.size(); ++i) {
    const Obstacle& o = course.obstacles[i];
    if (!o.motion) continue;
    planning::MovingShape shape;
    Eigen::Vector3d centre;
    if (const auto* sphere = std::get_if<SphereShape>(&o.shape)) {
      shape = planning::MovingShape::sphere(sphere->radius);
      centre = sphere->center;
    } else if (const auto* box = std::get_if<BoxShape>(&o.shape)) {
      shape = planning::MovingShape::box(0.5 * (box->max - box->min));
      centre = 0.5 * (box->min + box->max);
    } else {
      continue;  // validate() refuses a moving mesh
    }
    out.push_back({i, shape, planning::ObstacleMotion(centre, o.motion->waypoints, o.motion->speed, o.motion->loop), o.known});
  }
  return out;
}

Course course_at(const Course& course, double t) {
  Course out = course;
  for (const planning::MovingObstacle& m : moving_obstacles(course)) {
    const Eigen::Vector3d shift = m.motion.position_at(t) - m.motion.start();
    std::visit(
        [&](auto& shape) {
          using S = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<S, SphereShape>) shape.center += shift;
          else if constexpr (std::is_same_v<S, BoxShape>) shape.min += shift, shape.max += shift;
        },
        out.obstacles[m.id].shape);
  }
  return out;
}

planning::runtime::RuntimeProblem runtime_problem(const Course& course, planning::runtime::SensedWorld& world) {
  planning::runtime::RuntimeProblem problem;
  problem.start.position = course.start.position;
  problem.start.yaw = course.start.yaw_deg * kDegToRad;
  problem.start.pitch = course.start.pitch_deg * kDegToRad;
  problem.start.speed = course.aircraft.speed;
  for (const Gate& g : course.gates)
    problem.gates.push_back({.position = g.position, .normal = direction_from_deg(g.yaw_deg, g.pitch_deg), .radius = g.radius});
  problem.align_tolerance = course.align_tolerance_deg * kDegToRad;
  problem.sensor_range = course.aircraft.sensor_range;
  problem.world = &world;
  problem.traffic = moving_obstacles(course);
  return problem;
}

CourseFlight fly_course(const Course& course, const std::filesystem::path& course_dir, const FlightOptions& options) {
  CourseFlight flight;
  const auto phase = [&](const char* name) {
    if (options.on_phase) options.on_phase(name);
  };
  phase("building the map");
  const auto model = make_aircraft_model(options.aircraft_model.value_or(course.aircraft.model), course.aircraft);
  flight.limits = model->limits();
  const planning::PrimitiveTable table = planning::generate_primitives(*model);

  Environment environment(course, course_dir, options.environment);
  flight.warnings = environment.warnings();
  SensedEnvironment world(std::move(environment));

  planning::runtime::LatticeRoutePlanner global(course.world.min, course.world.max, model->limits(), options.global);
  global.set_cancel(options.cancel);
  planning::runtime::LocalSearchPlanner local(table, *model, options.local);
  planning::runtime::FlightRuntime runtime(*model, global, local, options.runtime);
  phase("planning the global path");
  runtime.reset(runtime_problem(course, world));
  phase("flying");
  while (runtime.step() == planning::runtime::FlightStatus::running) {
    if (options.on_step) options.on_step(runtime);
    if (options.cancel != nullptr && options.cancel->load()) break;
  }

  flight.result = runtime.result();
  flight.global_plans = global.results();
  if (!global.results().empty()) flight.initial_global = global.results().front();
  return flight;
}

namespace {

// The leg a failed search was on, in course terms: the search planned the last `gate_count` gates.
std::string failed_leg(const Course& course, const planning::GlobalPlanResult& search) {
  const std::size_t first = course.gates.size() - std::min(search.gate_count, course.gates.size());
  const std::size_t to = std::min(first + search.gates_reached, course.gates.size() - 1);
  const std::string from = to == first ? (first == 0 ? std::string("start") : "the aircraft")
                                       : course.gates[to - 1].id;
  return from + " -> " + course.gates[to].id;
}

}  // namespace

std::string global_search_failure(const Course& course, const planning::GlobalPlanResult& search) {
  if (search.status == planning::SearchStatus::found || course.gates.empty()) return "";
  char time[32];
  std::snprintf(time, sizeof time, "%.0f", search.time_ms);
  return "global search " + std::string(planning::to_string(search.status)) + " after " +
         std::to_string(search.stats.expanded) + " expansions (" + time + " ms) on the leg " + failed_leg(course, search);
}

std::vector<planning::AircraftState> flown_states(const CourseFlight& flight) {
  return flown_states(flight.result, flight.limits.speed);
}

std::vector<planning::AircraftState> flown_states(const planning::runtime::RuntimeResult& result, double speed) {
  std::vector<planning::AircraftState> flown;
  for (const auto& t : result.trajectory) {
    planning::AircraftState s;
    s.position = t.position;
    s.yaw = t.yaw;
    s.pitch = t.pitch;
    s.roll = t.roll;
    s.time = t.t;
    s.speed = speed;
    flown.push_back(s);
  }
  return flown;
}

std::string trajectory_csv(const planning::runtime::RuntimeResult& result) {
  std::string out = "t,x,y,z,yaw_deg,pitch_deg,roll_deg\n";
  char row[256];
  for (const auto& s : result.trajectory) {
    std::snprintf(row, sizeof row, "%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", s.t, s.position.x(), s.position.y(),
                  s.position.z(), s.yaw / kDegToRad, s.pitch / kDegToRad, s.roll / kDegToRad);
    out += row;
  }
  return out;
}

std::string course_hash(const Course& course) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : serialize_course(course)) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string flight_report_json(const Course& course, const CourseFlight& flight, const FlightOptions& options) {
  using nlohmann::json;
  const auto& r = flight.result;
  json events = json::array();
  const auto gate_id = [&](std::size_t k) { return k < course.gates.size() ? json(course.gates[k].id) : json(nullptr); };
  std::size_t global_search = 0;
  for (const auto& e : r.events) {
    json event = {{"kind", planning::runtime::to_string(e.kind)}, {"t", e.t}, {"success", e.success},
                  {"expanded", e.expanded}, {"time_ms", e.time_ms}, {"gate", gate_id(e.gate)}};
    const bool global = e.kind == planning::runtime::PlanEvent::Kind::global_initial ||
                        e.kind == planning::runtime::PlanEvent::Kind::global_replan;
    // The runtime sees only routes; a failed search's leg comes from its result.
    if (global && global_search < flight.global_plans.size()) {
      const planning::GlobalPlanResult& search = flight.global_plans[global_search++];
      event["expanded"] = search.stats.expanded;
      if (search.status != planning::SearchStatus::found && !course.gates.empty()) {
        event["search"] = std::string(planning::to_string(search.status));
        event["failed_leg"] = failed_leg(course, search);
      }
    }
    events.push_back(event);
  }
  json gates = json::array();
  for (const auto& p : r.gates_passed)
    gates.push_back({{"gate", course.gates[p.gate].id}, {"t", p.t}, {"offset", p.offset},
                     {"angle_deg", p.angle / kDegToRad}, {"approach", planning::runtime::to_string(p.approach)},
                     {"misses", p.misses}});
  // Per moving obstacle: how close the flight came to it, and whether a detour was flown for it.
  json traffic = json::array();
  for (const auto& e : r.traffic)
    traffic.push_back({{"obstacle", e.obstacle}, {"closest_m", std::isfinite(e.closest) ? json(e.closest) : json(nullptr)},
                       {"closest_t", e.closest_t}, {"detours", e.detours}, {"detoured", e.detours > 0}});
  json report = {
      {"status", planning::runtime::to_string(r.status)},
      {"reason", r.reason},
      {"failed_gate", r.failed_gate ? gate_id(*r.failed_gate) : json(nullptr)},
      {"course", course.name},
      {"course_hash", course_hash(course)},
      {"gates_total", course.gates.size()},
      {"gates_passed", r.gates_passed.size()},
      {"replans", r.replans},
      {"emergencies", r.emergencies},
      {"flight_time_s", r.trajectory.empty() ? 0.0 : r.trajectory.back().t},
      {"global",
       {{"expanded", r.global_expanded},
        {"revisited", r.global_revisited},
        {"time_ms", r.global_time_ms},
        {"heuristic", planning::to_string(options.global.heuristic)},
        {"region", options.global.region},
        {"vertical_policy", planning::to_string(options.global.policy)},
        {"path_nodes", flight.initial_global ? flight.initial_global->path.size() : 0}}},
      {"local", {{"expanded", r.local_expanded}, {"time_ms", r.local_time_ms}, {"plans", r.local_plans.size()}}},
      {"aircraft", {{"model", options.aircraft_model.value_or(course.aircraft.model)}}},
      {"passages", gates},
      {"warnings", flight.warnings},
      {"events", events},
      {"moving_obstacles", traffic},
  };
  return report.dump(2) + "\n";
}

}  // namespace slalom::scene
