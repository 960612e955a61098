#pragma once

#include "slalom/planning/local_search.hpp"
#include "slalom/planning/runtime/planners.hpp"

#include <cstdint>

namespace slalom::planning::runtime {

// The local best-first search (local_search.hpp), with analytic shots flown by `model`, behind the
// runtime's LocalPathPlanner seam. The table and the model are borrowed and must outlive it.
class LocalSearchPlanner final : public LocalPathPlanner {
 public:
  // max_expansions bounds one search; an expansion count, not a deadline, keeps the flight deterministic.
  LocalSearchPlanner(const PrimitiveTable& table, const AircraftModel& model, const LocalSearchSettings& settings = {},
                     std::uint64_t max_expansions = 2500);

  LocalPlan plan(const AircraftState& from, const LocalGoal& goal, const SpaceQuery& known, double margin,
                 unsigned effort) override;
  LocalPlan plan_in_traffic(const AircraftState& from, const LocalGoal& goal, const SpaceQuery& known, double margin,
                            unsigned effort, const TrafficPrediction& traffic) override;

 private:
  const PrimitiveTable* table_;
  const AircraftModel* model_;
  LocalSearchSettings settings_;
  std::uint64_t max_expansions_;
};

}  // namespace slalom::planning::runtime
