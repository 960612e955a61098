#include "slalom/ui/playback/flight_session.hpp"

#include "slalom/planning/primitive_generator.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace slalom::ui {

namespace rt = planning::runtime;

namespace {

// Unknown obstacles the runtime has sensed so far, the course's and the injected ones.
std::size_t sensed_count(const scene::Course& course, const InjectableWorld& world) {
  const auto unknown = static_cast<std::size_t>(
      std::count_if(course.obstacles.begin(), course.obstacles.end(), [](const scene::Obstacle& o) { return !o.known; }));
  const auto injected = world.injected();
  return unknown - world.environment().unsensed().size() +
         static_cast<std::size_t>(std::count_if(injected.begin(), injected.end(), [](const InjectedObstacle& o) { return o.sensed; }));
}

}  // namespace

FlightSession::FlightSession(const scene::Course& course, const std::filesystem::path& course_dir,
                             const scene::FlightOptions& options)
    : course_(course),
      model_(scene::make_aircraft_model(options.aircraft_model.value_or(course.aircraft.model), course.aircraft)),
      table_(planning::generate_primitives(*model_)),
      world_(std::make_unique<InjectableWorld>(scene::Environment(course, course_dir, options.environment))),
      global_(course.world.min, course.world.max, model_->limits(), options.global),
      local_(table_, *model_),
      runtime_(*model_, global_, local_, options.runtime) {
  runtime_.reset(scene::runtime_problem(course_, *world_));
  sensed_ = sensed_count(course_, *world_);  // what the first sensing at the start found
  if (sensed_ > 0) sensed_at_.push_back(0.0);
}


void FlightSession::inject(const InjectedTraffic& traffic) {
  const std::lock_guard lock(traffic_mutex_);
  traffic_queue_.push_back(traffic);
}

rt::FlightStatus FlightSession::step() {
  {
    const std::lock_guard lock(traffic_mutex_);
    for (const InjectedTraffic& t : traffic_queue_) {
      runtime_.add_traffic(t.as_traffic(course_.obstacles.size() + traffic_.size()));
      traffic_.push_back(t);
    }
    traffic_queue_.clear();
  }
  const double t = time();  // the runtime senses at the start of a step
  const rt::FlightStatus status = runtime_.step();
  const std::size_t sensed = sensed_count(course_, *world_);
  if (sensed > sensed_) sensed_at_.push_back(t);
  sensed_ = sensed;
  return status;
}

rt::FlightStatus FlightSession::advance_to(double t) {
  while (!finished() && time() < t) step();
  return runtime_.result().status;
}

FlightSnapshot FlightSession::snapshot() const {
  const rt::RuntimeResult& r = runtime_.result();
  FlightSnapshot s;
  s.status = r.status;
  s.reason = r.reason;
  s.time = time();
  s.speed = model_->limits().speed;
  s.flown.status = r.status;
  s.flown.reason = r.reason;
  s.flown.trajectory = r.trajectory;
  s.flown.events = r.events;
  s.flown.replans = r.replans;
  s.flown.emergencies = r.emergencies;
  s.flown.traffic = r.traffic;
  s.path = runtime_.path();
  if (!r.global_routes.empty()) s.global_route = r.global_routes.back().points;
  if (!r.local_plans.empty()) s.local = r.local_plans.back();
  s.emergency = r.emergency.value_or(runtime_.emergency_plan());
  s.injected = world_->injected();
  s.traffic = traffic_;
  s.unsensed = world_->environment().unsensed();
  s.sensed_at = sensed_at_;
  return s;
}

Eigen::Vector3d point_ahead(const std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& position, double distance) {
  assert(!path.empty());
  // The nearest point on any segment, then walk on from there.
  std::size_t segment = 0;
  double along = 0.0, best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector3d d = path[i + 1] - path[i];
    const double len2 = d.squaredNorm();
    const double s = len2 > 0 ? std::clamp((position - path[i]).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double dist = (path[i] + s * d - position).norm();
    if (dist < best) best = dist, segment = i, along = s * std::sqrt(len2);
  }
  double left = distance + along;
  for (std::size_t i = segment; i + 1 < path.size(); ++i) {
    const double len = (path[i + 1] - path[i]).norm();
    if (left <= len) return path[i] + (left / std::max(len, 1e-12)) * (path[i + 1] - path[i]);
    left -= len;
  }
  return path.back();
}

}  // namespace slalom::ui
