#pragma once

// A course flown step by step for the playback dock, with obstacles injected while it flies: the same
// planners and runtime as scene::fly_course, stepped to a simulated time instead of run to the end. No Qt.

#include "slalom/scene/course.hpp"
#include "slalom/scene/course_flight.hpp"
#include "slalom/ui/playback/injectable_world.hpp"
#include "slalom/ui/playback/injected_traffic.hpp"

#include "slalom/planning/primitive_table.hpp"
#include "slalom/planning/runtime/flight_runtime.hpp"
#include "slalom/planning/runtime/lattice_route_planner.hpp"
#include "slalom/planning/runtime/local_search_planner.hpp"

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace slalom::ui {

// What the view needs of the flight so far, copied out of the runtime so another thread can draw it.
struct FlightSnapshot {
  planning::runtime::FlightStatus status = planning::runtime::FlightStatus::running;
  std::string reason;
  double time = 0.0;  // simulated time the runtime has reached
  double speed = 0.0;  // the aircraft's airspeed (m/s), for exporting the flight
  planning::runtime::RuntimeResult flown;  // trajectory and events (plans are in the fields below)
  std::vector<Eigen::Vector3d> path;       // what the guidance follows now
  std::vector<Eigen::Vector3d> global_route;           // the latest global plan
  std::optional<planning::runtime::LocalPlan> local;   // the latest local plan
  planning::runtime::LoiterPlan emergency;             // the emergency plan kept up to date
  std::vector<InjectedObstacle> injected;
  std::vector<InjectedTraffic> traffic;  // injected moving obstacles the runtime has taken in, in order
  std::vector<std::size_t> unsensed;  // the course's unknown obstacles not sensed yet
  std::vector<double> sensed_at;      // times at which unknown obstacles (course or injected) were sensed
};

class FlightSession {
 public:
  // Throws what scene::Environment and scene::make_aircraft_model throw. The course should be valid.
  FlightSession(const scene::Course& course, const std::filesystem::path& course_dir,
                const scene::FlightOptions& options = {});
  FlightSession(const FlightSession&) = delete;
  FlightSession& operator=(const FlightSession&) = delete;

  // Steps the runtime until its time reaches `t` or the flight ends; returns the status.
  planning::runtime::FlightStatus advance_to(double t);
  planning::runtime::FlightStatus step();  // one control step; notes when it sensed an obstacle
  double time() const { return runtime_.state().time; }
  bool finished() const { return runtime_.result().status != planning::runtime::FlightStatus::running; }

  // Thread-safe (the world's queue): sensed by the runtime within range, as the course's unknown obstacles.
  void inject(const InjectedShape& shape) { world_->inject(shape); }
  // Thread-safe: a moving obstacle entering the world, taken in by the runtime before its next step
  // (its id in the runtime's traffic: after the course's obstacles, in injection order).
  void inject(const InjectedTraffic& traffic);

  FlightSnapshot snapshot() const;
  const planning::runtime::FlightRuntime& runtime() const { return runtime_; }
  const scene::Course& course() const { return course_; }

 private:
  scene::Course course_;
  std::unique_ptr<planning::AircraftModel> model_;
  planning::PrimitiveTable table_;
  std::unique_ptr<InjectableWorld> world_;
  planning::runtime::LatticeRoutePlanner global_;
  planning::runtime::LocalSearchPlanner local_;
  planning::runtime::FlightRuntime runtime_;
  std::vector<double> sensed_at_;
  std::size_t sensed_ = 0;
  std::vector<InjectedTraffic> traffic_;  // taken in (the runtime's thread)
  mutable std::mutex traffic_mutex_;      // guards traffic_queue_
  std::vector<InjectedTraffic> traffic_queue_;
};

// The point `distance` metres along `path` past the point of it nearest to `position` (the path's end
// when it is shorter). `path` must not be empty.
Eigen::Vector3d point_ahead(const std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& position, double distance);

}  // namespace slalom::ui
