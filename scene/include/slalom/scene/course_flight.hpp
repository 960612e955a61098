#pragma once

#include "slalom/scene/course.hpp"
#include "slalom/scene/environment.hpp"

#include "slalom/planning/aircraft_limits.hpp"
#include "slalom/planning/aircraft_model.hpp"
#include "slalom/planning/global_planner.hpp"
#include "slalom/planning/local_search.hpp"
#include "slalom/planning/runtime/flight_runtime.hpp"

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slalom::scene {

// How `slalom plan`, `slalom export` and the GUI fly a course: planner settings on top of the course.
struct FlightOptions {
  planning::GlobalPlannerSettings global;
  planning::LocalSearchSettings local;  // the gate refinements' and detours' search (shots included)
  std::optional<std::string> aircraft_model;  // overrides the course's aircraft.model when set
  EnvironmentSettings environment;
  planning::runtime::RuntimeSettings runtime;
  // The GUI's Plan: set, the flag ends the flight between control steps and stops a global search in
  // progress, leaving the result unfinished; on_step is called after every control step (progress).
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const planning::runtime::FlightRuntime&)> on_step;
  // Called as the flight enters each phase ("building the map", "planning the global path", "flying"):
  // what the CLI names when a run fails or runs out of time or memory.
  std::function<void(const char* phase)> on_phase;
};

// A course flown end to end: the runtime's record and the first global plan (global_path.csv).
struct CourseFlight {
  planning::AircraftLimits limits;
  planning::runtime::RuntimeResult result;
  std::optional<planning::GlobalPlanResult> initial_global;
  // Every global search, found or not, in the order of the runtime's global plan events.
  std::vector<planning::GlobalPlanResult> global_plans;
  // What building the map had to say that does not stop the flight (an octomap clipped to the world).
  std::vector<std::string> warnings;
};

// The aircraft block's limits, as the point-mass model flies them.
planning::AircraftLimits aircraft_limits(const AircraftSpec& spec);
// The limits `model` flies: the block's for point-mass, measured for f16 (at the block's speed; the
// last speed's measurement is kept). A block with a non-positive speed gets aircraft_limits().
planning::AircraftLimits flown_limits(const std::string& model, const AircraftSpec& spec);
// The dynamics model named by `model` ("point-mass" | "f16"); std::invalid_argument for another name.
std::unique_ptr<planning::AircraftModel> make_aircraft_model(const std::string& model, const AircraftSpec& spec);
// The course's moving boxes and spheres as the runtime flies among them (id: the index in obstacles).
std::vector<planning::MovingObstacle> moving_obstacles(const Course& course);
// The course as it stands at time t: every moving obstacle where its motion has taken it (what
// `slalom render --at T` draws); its motion is kept.
Course course_at(const Course& course, double t);
planning::runtime::RuntimeProblem runtime_problem(const Course& course, planning::runtime::SensedWorld& world);

// Plans and flies `course` (validated) in simulation. Throws MeshImportError/OctomapLoadError naming a
// broken mesh or map, std::invalid_argument for a bad option.
CourseFlight fly_course(const Course& course, const std::filesystem::path& course_dir, const FlightOptions& options = {});

// The flown trajectory as the mission exporter's samples (mission_export.hpp), at the course's speed.
std::vector<planning::AircraftState> flown_states(const CourseFlight& flight);
// The same for any runtime record (the GUI's playback flies step by step), at `speed`.
std::vector<planning::AircraftState> flown_states(const planning::runtime::RuntimeResult& result, double speed);

// Why a global search found no route, for messages: "stopped after N expansions (T ms) on the leg
// start -> G1" (the leg from the last gate it got past to the next). Empty for a found route.
std::string global_search_failure(const Course& course, const planning::GlobalPlanResult& search);

// Identifies the course a report was made from (report.json's course_hash): FNV-1a 64 of the course as
// serialize_course() writes it, in hex. Formatting and field order of the file do not change it.
std::string course_hash(const Course& course);

// The files of course-format.md.
std::string trajectory_csv(const planning::runtime::RuntimeResult& result);
std::string flight_report_json(const Course& course, const CourseFlight& flight, const FlightOptions& options);

}  // namespace slalom::scene
