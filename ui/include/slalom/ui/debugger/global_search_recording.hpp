#pragma once

// The global A* run once with an event trace, for the debugger dock and `slalom render --mode
// search-global`. No Qt.

#include "slalom/planning/global_planner.hpp"
#include "slalom/planning/global_search.hpp"
#include "slalom/planning/search_trace.hpp"

#include <Eigen/Core>

#include <vector>

namespace slalom::ui {

struct RecordedGlobalSearch {
  planning::SearchTrace trace;
  std::vector<Eigen::Vector3f> positions;  // per node: its cell centre, where the debugger draws it
  double time_ms = 0.0;
};

// Runs `search` over the context's problem to the end, recording its trace.
RecordedGlobalSearch record_global_search(planning::GlobalSearch& search, const planning::GlobalPlanContext& context);

}  // namespace slalom::ui
