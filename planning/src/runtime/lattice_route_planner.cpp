#include "slalom/planning/runtime/lattice_route_planner.hpp"

namespace slalom::planning::runtime {

LatticeRoutePlanner::LatticeRoutePlanner(const Eigen::Vector3d& world_min, const Eigen::Vector3d& world_max,
                                         const AircraftLimits& limits, const GlobalPlannerSettings& settings,
                                         std::uint64_t max_expansions)
    : max_expansions_(max_expansions) {
  request_.world_min = world_min;
  request_.world_max = world_max;
  request_.limits = limits;
  request_.settings = settings;
}

GlobalRoute LatticeRoutePlanner::plan(const AircraftState& from, std::span<const Gate> gates, const SpaceQuery& known,
                                      double margin) {
  GlobalPlanRequest request = request_;
  request.settings.clearance_margin = margin;
  request.start = {from.position, from.yaw, from.pitch};
  request.space = &known;
  for (const Gate& g : gates) request.gates.push_back({g.position, g.normal});
  StopCondition stop = StopCondition::after_expansions(max_expansions_);
  stop.cancel = cancel_;
  results_.push_back(planner_.plan(request, stop));
  const GlobalPlanResult& result = results_.back();
  GlobalRoute route;
  route.expanded = result.stats.expanded;
  route.revisited = result.stats.revisited;
  route.time_ms = result.time_ms;
  route.found = result.status == SearchStatus::found;
  if (!route.found) return route;
  route.points = result.waypoints;
  route.gate_points = result.gate_waypoint_index;
  return route;
}

}  // namespace slalom::planning::runtime
