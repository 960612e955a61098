#pragma once

#include "slalom/scene/course.hpp"
#include "slalom/scene/course_flight.hpp"

#include "slalom/planning/aircraft_state.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace slalom::app {

// The folder `slalom plan --out DIR` writes (course-format.md), written and read back.

// Writes DIR/trajectory.csv, DIR/global_path.csv and DIR/report.json, creating DIR; returns the paths
// written. std::runtime_error naming the file when one cannot be written.
std::vector<std::filesystem::path> write_plan_dir(const std::filesystem::path& dir, const scene::Course& course,
                                                  const scene::CourseFlight& flight, const scene::FlightOptions& options);

struct PlanDirError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A plan read back: the flown trajectory as mission samples, and the report's verdict.
struct SavedPlan {
  std::vector<planning::AircraftState> states;
  bool flown = false;   // report.json's status is "ok"
  std::string reason;   // report.json's reason
};

// Reads DIR/report.json and DIR/trajectory.csv. Throws PlanDirError naming the file when one is missing
// or malformed, or when the report's course_hash is not that of `course` (the plan was made from another
// course file, or the course has changed since).
SavedPlan read_plan_dir(const std::filesystem::path& dir, const scene::Course& course);

}  // namespace slalom::app
