#include "slalom/ui/editor/flight_plan_job.hpp"

#include "slalom/scene/course_flight.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace slalom::ui {
namespace {

const Eigen::Vector4f kGlobalPath(0.2f, 0.6f, 1.0f, 1.0f);
const Eigen::Vector4f kFlown(0.3f, 1.0f, 0.45f, 1.0f);
const Eigen::Vector4f kFlownFailed(1.0f, 0.5f, 0.1f, 1.0f);

// Progress every this many control steps (10 s of flight at 0.1 s), besides each gate passed: the GUI
// thread gets a few dozen updates per flight, not thousands.
constexpr std::size_t kProgressSteps = 100;

std::string summary(const scene::Course& course, const scene::CourseFlight& flight) {
  const auto& r = flight.result;
  char text[512];
  std::snprintf(text, sizeof text, "%s (%s): %zu/%zu gates, %zu replans, %zu emergencies, %.0f s of flight; global %zu expanded (%.0f ms)%s%s",
                r.status == planning::runtime::FlightStatus::ok ? "flown" : "not flown", course.aircraft.model.c_str(),
                r.gates_passed.size(),
                course.gates.size(), r.replans, r.emergencies, r.trajectory.empty() ? 0.0 : r.trajectory.back().t,
                r.global_expanded, r.global_time_ms, r.reason.empty() ? "" : ": ", r.reason.c_str());
  return text;
}

}  // namespace

PlanJob flight_plan_job() {
  return [](const scene::Course& course, const std::string& course_dir, const planning::StopCondition& stop,
            const PlanProgress& progress) {
    progress(-1, "global lattice search");
    scene::FlightOptions options;
    options.cancel = stop.cancel;
    std::size_t steps = 0, gates_reported = 0;
    const double gates = static_cast<double>(std::max<std::size_t>(course.gates.size(), 1));
    options.on_step = [&](const planning::runtime::FlightRuntime& runtime) {
      const std::size_t passed = runtime.result().gates_passed.size();
      if (++steps % kProgressSteps != 0 && passed == gates_reported) return;
      gates_reported = passed;
      char stage[96];
      std::snprintf(stage, sizeof stage, "flying: %zu/%zu gates, t = %.0f s", passed, course.gates.size(),
                    runtime.state().time);
      progress(static_cast<double>(passed) / gates, stage);
    };
    const scene::CourseFlight flight = scene::fly_course(course, course_dir, options);

    PlanOutcome outcome;
    const bool cancelled = stop.cancel != nullptr && stop.cancel->load();
    outcome.ok = !cancelled && flight.result.status == planning::runtime::FlightStatus::ok;
    outcome.message = cancelled ? "planning cancelled" : summary(course, flight);
    outcome.overlays = flown_overlays(flight.result.trajectory, outcome.ok);
    if (flight.initial_global && !flight.initial_global->waypoints.empty()) {
      Polyline path{{}, kGlobalPath};
      for (const auto& p : flight.initial_global->waypoints) path.points.push_back(p.cast<float>());
      outcome.overlays.polylines.insert(outcome.overlays.polylines.begin(), std::move(path));  // under the flown path
    }
    if (!cancelled) outcome.flown = scene::flown_states(flight);
    progress(1, "done");
    return outcome;
  };
}

Overlays flown_overlays(const std::vector<planning::runtime::TrajectorySample>& trajectory, bool ok) {
  Overlays out;
  if (trajectory.empty()) return out;
  Polyline flown{{}, ok ? kFlown : kFlownFailed};
  for (const auto& s : trajectory) flown.points.push_back(s.position.cast<float>());
  out.polylines.push_back(std::move(flown));
  const auto& last = trajectory.back();
  out.aircraft_position = last.position;
  out.aircraft_direction = {std::cos(last.pitch) * std::cos(last.yaw), std::cos(last.pitch) * std::sin(last.yaw),
                            std::sin(last.pitch)};
  return out;
}

}  // namespace slalom::ui
