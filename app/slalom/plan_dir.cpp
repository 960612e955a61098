#include "plan_dir.hpp"

#include "slalom/planning/global_planner.hpp"
#include "slalom/planning/angle_constants.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <fstream>
#include <numbers>
#include <sstream>

namespace slalom::app {

namespace fs = std::filesystem;

namespace {

using planning::kDegToRad;
constexpr const char* kTrajectoryHeader = "t,x,y,z,yaw_deg,pitch_deg,roll_deg";

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PlanDirError(path.string() + ": cannot open (not a folder written by `slalom plan --out`?)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<planning::AircraftState> read_trajectory(const fs::path& path, double speed) {
  std::istringstream in(read_file(path));
  std::string line;
  if (!std::getline(in, line) || line != kTrajectoryHeader)
    throw PlanDirError(path.string() + ": line 1: expected the header " + kTrajectoryHeader);
  std::vector<planning::AircraftState> states;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    double v[7] = {};
    const char* p = line.data();
    const char* end = line.data() + line.size();
    for (int i = 0; i < 7; ++i) {
      const auto [next, ec] = std::from_chars(p, end, v[i]);
      const bool last = i == 6;
      if (ec != std::errc() || (last ? next != end : (next == end || *next != ',')))
        throw PlanDirError(path.string() + ": line " + std::to_string(number) + ": expected 7 numbers " + kTrajectoryHeader);
      p = last ? next : next + 1;
    }
    planning::AircraftState s;
    s.time = v[0];
    s.position = {v[1], v[2], v[3]};
    s.yaw = v[4] * kDegToRad;
    s.pitch = v[5] * kDegToRad;
    s.roll = v[6] * kDegToRad;
    s.speed = speed;
    states.push_back(s);
  }
  if (states.empty()) throw PlanDirError(path.string() + ": no trajectory samples");
  return states;
}

}  // namespace

std::vector<fs::path> write_plan_dir(const fs::path& dir, const scene::Course& course, const scene::CourseFlight& flight,
                                     const scene::FlightOptions& options) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
  const std::vector<fs::path> files{dir / "trajectory.csv", dir / "global_path.csv", dir / "report.json"};
  write_file(files[0], scene::trajectory_csv(flight.result));
  write_file(files[1], flight.initial_global ? planning::global_path_csv(*flight.initial_global) : "i,j,k,dir,x,y,z\n");
  write_file(files[2], scene::flight_report_json(course, flight, options));
  return files;
}

SavedPlan read_plan_dir(const fs::path& dir, const scene::Course& course) {
  const fs::path report_path = dir / "report.json";
  nlohmann::json report;
  try {
    report = nlohmann::json::parse(read_file(report_path));
  } catch (const nlohmann::json::exception& e) {
    throw PlanDirError(report_path.string() + ": not a report: " + e.what());
  }
  if (!report.is_object() || !report.contains("course_hash") || !report["course_hash"].is_string())
    throw PlanDirError(report_path.string() + ": has no course_hash (written by an older slalom?); plan the course again");
  if (report["course_hash"] != scene::course_hash(course))
    throw PlanDirError(report_path.string() + ": the plan was made from another course (course_hash " +
                       report["course_hash"].get<std::string>() + ", this course's is " + scene::course_hash(course) +
                       "); plan the course again");
  const auto text = [&](const char* key) {
    return report.contains(key) && report[key].is_string() ? report[key].get<std::string>() : std::string();
  };
  SavedPlan plan;
  plan.flown = text("status") == "ok";
  plan.reason = text("reason");
  plan.states = read_trajectory(dir / "trajectory.csv", course.aircraft.speed);
  return plan;
}

}  // namespace slalom::app
