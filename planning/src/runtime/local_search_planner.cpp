#include "slalom/planning/runtime/local_search_planner.hpp"

#include <algorithm>
#include <chrono>

namespace slalom::planning::runtime {

LocalSearchPlanner::LocalSearchPlanner(const PrimitiveTable& table, const AircraftModel& model,
                                       const LocalSearchSettings& settings, std::uint64_t max_expansions)
    : table_(&table), model_(&model), settings_(settings), max_expansions_(max_expansions) {}

LocalPlan LocalSearchPlanner::plan(const AircraftState& from, const LocalGoal& goal, const SpaceQuery& known, double margin,
                                   unsigned effort) {
  return plan_in_traffic(from, goal, known, margin, effort, TrafficPrediction());
}

LocalPlan LocalSearchPlanner::plan_in_traffic(const AircraftState& from, const LocalGoal& goal, const SpaceQuery& known,
                                              double margin, unsigned effort, const TrafficPrediction& traffic) {
  const auto t0 = std::chrono::steady_clock::now();
  LocalSearchSettings settings = settings_;
  settings.margin = margin;
  planning::LocalPlanner search(*table_, known, *model_, settings);
  search.set_traffic(&traffic);
  search.reset(from, goal);
  const SearchStatus status = search.run(StopCondition::after_expansions(max_expansions_ * std::max(effort, 1u)));
  LocalPlan out;
  out.found = status == SearchStatus::found;
  out.expanded = search.stats().expanded;
  const auto nodes = search.nodes();
  for (const auto& node : nodes)
    if (node.parent != SearchEvent::kNoNode) out.tree.push_back({nodes[node.parent].state.aircraft.position, node.state.aircraft.position});
  if (out.found) {
    out.states = search.path();
    out.points = search.path_points();
    const auto path = search.path_nodes();
    out.shot = !path.empty() && nodes[path.back()].state.shot != nullptr;
  }
  out.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace slalom::planning::runtime
