#pragma once

#include "slalom/planning/aircraft_model.hpp"
#include "slalom/planning/space_query.hpp"
#include "slalom/planning/traffic_prediction.hpp"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace slalom::planning::runtime {

// The emergency stop plan (paper §III): a motion to the safest loiter reachable from here.
struct LoiterPlan {
  AircraftState from;                 // the state it was planned from
  std::vector<Eigen::Vector3d> path;  // level-off, straight run, then the loiter circle twice
  double approach_length = 0.0;       // metres of `path` before the circle starts
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;                // >= Rh,min
  bool left = true;                   // turn direction
  double clearance = 0.0;             // the smallest clearance along the path (capped)
  bool safe = false;                  // clearance > margin everywhere
  std::size_t queries = 0;            // clearance queries spent
};

// Candidates: level off (the model flies it), run straight 0 to 4 Rh,min, then circle left or right at
// 1.25 or 2 Rh,min. The plan is the candidate with the largest smallest clearance; a candidate is dropped
// as soon as its running minimum falls below the best so far, so an update costs a bounded number of
// clearance queries (a few thousand at most). With `traffic`, a point's clearance is also its distance
// from the moving obstacles as predicted at the time the aircraft would get there (at its speed along the
// plan), up to the end of the first lap of the circle: the runtime flies to the loiter and once round.
class EmergencyPlanner {
 public:
  EmergencyPlanner(const AircraftModel& model, double margin, double clearance_cap);

  LoiterPlan plan(const AircraftState& from, const SpaceQuery& known, const TrafficPrediction* traffic = nullptr) const;

 private:
  std::unique_ptr<AircraftModel> model_;
  double margin_;
  double cap_;
};

}  // namespace slalom::planning::runtime
