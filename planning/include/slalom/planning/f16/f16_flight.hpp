#pragma once

#include "slalom/planning/aircraft_model.hpp"
#include "slalom/planning/aircraft_state.hpp"
#include "slalom/planning/f16/autopilot.hpp"
#include "slalom/planning/f16/dynamics.hpp"

namespace slalom::planning::f16 {

// How the full-scale F-16 is shown to the planner (docs/f16-model.md): every length is multiplied by
// `length_scale` and time is unchanged, so speeds and accelerations scale by the same factor and a
// turn of radius R at full scale is a turn of radius length_scale * R in the model.
struct F16ModelConfig {
  double length_scale = 0.01;
  double xcg = 0.35;
  // Air data and thrust are evaluated at this altitude: the course's few tens of metres are a few
  // thousand feet at full scale, and the planner's limits assume one air mass.
  double air_data_altitude_ft = 0.0;
  double integration_step = 0.05;  // s: RK4 step, and the autopilot's control period
  AutopilotLimits autopilot;

  // Full-scale feet (or ft/s) per model metre (or m/s).
  double feet_per_model_metre() const { return 1.0 / (length_scale * 0.3048); }
  // What the dynamics and the trim read: this c.g. and the one air-data altitude.
  Parameters parameters() const { return Parameters::with_air_data_altitude(xcg, air_data_altitude_ft); }
};

// The full-scale F-16 under its autopilot, read and commanded in model (scaled, ENU) terms.
class F16Flight {
 public:
  explicit F16Flight(const F16ModelConfig& config = {});

  // Trims for steady flight at the state's speed, flight-path angle and bank (clamped to the autopilot's
  // limits) and places it at the state's position and velocity heading. Dives steeper than about 12 deg
  // at 2 m/s cannot be trimmed (idle cannot hold the speed): the aircraft then starts at idle, balanced
  // in moments and flow angles, and accelerates.
  void reset(const AircraftState& state);
  AircraftState state() const;
  void advance(const GuidanceCommand& command, double dt);

  const F16ModelConfig& config() const { return config_; }
  const StateVector& full_scale_state() const { return x_; }
  const Controls& controls() const { return controls_; }
  double normal_load_factor() const;

 private:
  F16ModelConfig config_;
  Autopilot autopilot_;
  StateVector x_ = StateVector::Zero();
  Controls controls_;
  double time_ = 0.0;
};

}  // namespace slalom::planning::f16
