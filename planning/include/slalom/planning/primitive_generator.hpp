#pragma once

#include "slalom/planning/aircraft_model.hpp"
#include "slalom/planning/primitive_table.hpp"

namespace slalom::planning {

// How the table is built (docs/aircraft-and-primitives.md explains the defaults).
struct PrimitiveSettings {
  double duration = 3.0;     // s per primitive: 6 m at 2 m/s, a 17 degree turn at Rh,min = 20 m
  int lateral_targets = 9;   // columns of the waypoint grid (paper Fig. 5)
  int vertical_targets = 5;  // rows of the waypoint grid
  int middle_points = 5;     // stored between start and end: one every 0.5 s by default
  int roll_bins = 5;         // table bins over [-max_roll, max_roll]
  int pitch_bins = 9;        // table bins over [-mu_max, mu_max]: 11.25 degrees apart at mu_max = 45
  double control_step = 0.1; // s between guidance commands while generating
};

// Flies `model` from the centre state of every (roll, pitch) bin towards every waypoint of the grid
// ahead for `duration`, and keeps the distinct motions. Deterministic: the same model and settings give
// the same table, bit for bit.
PrimitiveTable generate_primitives(const AircraftModel& model, const PrimitiveSettings& settings = {});

}  // namespace slalom::planning
