#pragma once

#include "slalom/ui/editor/plan_worker.hpp"

#include "slalom/planning/runtime/flight_runtime.hpp"

#include <vector>

namespace slalom::ui {

// The Plan action's job: the two-phase runtime as `slalom plan` runs it (scene::fly_course: the global
// lattice plan, then the simulated flight with sensing, local detours, replans and the emergency plan).
// Progress is the gates passed; Cancel stops the flight between control steps and a global search in
// progress. Drawn: the first global path and the flown trajectory; the outcome carries the flown states
// for File > Export Mission. A flight that did not pass every gate is a failed outcome with the reason.
PlanJob flight_plan_job();

// A flown trajectory as the editor draws a plan's: green when it passed every gate, orange when not,
// with the aircraft where it ended. Also the plan of a flight flown in the playback.
Overlays flown_overlays(const std::vector<planning::runtime::TrajectorySample>& trajectory, bool ok);

}  // namespace slalom::ui
