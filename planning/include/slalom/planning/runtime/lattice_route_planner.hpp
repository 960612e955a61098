#pragma once

#include "slalom/planning/global_planner.hpp"
#include "slalom/planning/runtime/planners.hpp"

#include <atomic>
#include <cstdint>
#include <vector>

namespace slalom::planning::runtime {

// The lattice A* (global_planner.hpp) behind the runtime's GlobalRoutePlanner seam. It keeps every
// result, so the caller can write global_path.csv of the first plan or draw all of them.
class LatticeRoutePlanner final : public GlobalRoutePlanner {
 public:
  // max_expansions bounds one search; an expansion count, not a deadline, keeps the flight deterministic.
  LatticeRoutePlanner(const Eigen::Vector3d& world_min, const Eigen::Vector3d& world_max, const AircraftLimits& limits,
                      const GlobalPlannerSettings& settings = {}, std::uint64_t max_expansions = 2'000'000);

  // `margin` replaces settings.clearance_margin.
  GlobalRoute plan(const AircraftState& from, std::span<const Gate> gates, const SpaceQuery& known,
                   double margin) override;

  const std::vector<GlobalPlanResult>& results() const { return results_; }

  // A flag (owned by the caller, e.g. the GUI's Cancel) that stops a search in progress; the plan then fails.
  void set_cancel(const std::atomic<bool>* cancel) { cancel_ = cancel; }

 private:
  GlobalPlanRequest request_;
  std::uint64_t max_expansions_;
  const std::atomic<bool>* cancel_ = nullptr;
  GlobalPlanner planner_;
  std::vector<GlobalPlanResult> results_;
};

}  // namespace slalom::planning::runtime
