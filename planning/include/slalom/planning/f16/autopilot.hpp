#pragma once

#include "slalom/planning/f16/dynamics.hpp"

#include <numbers>

namespace slalom::planning::f16 {

// The envelope the autopilot keeps the aircraft in; guidance commands are clamped to it.
struct AutopilotLimits {
  // Level-flight bank limit; climbing or diving at gamma the limit is atan(tan(max_bank) cos(gamma)), so
  // the horizontal turn radius V^2 cos(gamma) / (g tan(phi)) never drops below the level one.
  double max_bank = 65.0 * std::numbers::pi / 180.0;
  double max_climb = std::numbers::pi / 4;  // |flight-path angle| command
  double max_load_factor = 3.0;             // normal load factor, g
  double min_load_factor = -1.0;
  double max_roll_rate = 1.5;               // rad/s
};

// What the waypoint guidance asks, at full scale.
struct AutopilotCommand {
  double bank = 0.0;
  double gamma = 0.0;  // flight-path angle
  double vt_fps = 656.0;
};

// Inner loops of the waypoint guidance, at full scale:
// - flight path: the flight-path error sets a path-curvature demand, turned into a normal load factor
//   (clamped to the limits, which is what bounds the pull-up radius, and while banked to what keeps the
//   horizontal turn radius at or above the level one), smoothed by a first-order reference
//   model and tracked by the elevator with proportional-integral action and pitch-rate damping;
// - bank: a roll-rate demand from the bank error, tracked by the ailerons (proportional: an integrator
//   wound up during full-rate rolls and overshot the bank limit);
// - coordination: the rudder drives sideslip to zero with a yaw damper about the turn's yaw rate;
// - airspeed: proportional-integral throttle plus a feed-forward of the thrust a climb and a turn need.
// The integrators start at the trim controls, so a trimmed aircraft stays trimmed.
class Autopilot {
 public:
  explicit Autopilot(const AutopilotLimits& limits = {});

  void reset(const StateVector& trimmed, const Controls& trim_controls, double trim_load_factor);
  // `normal_load_factor` is the current AN (from the derivative evaluation); dt the control period.
  Controls update(const StateVector& x, double normal_load_factor, const AutopilotCommand& command, double dt);

  const AutopilotLimits& limits() const { return limits_; }

 private:
  AutopilotLimits limits_;
  double tan_max_bank_;  // of limits_.max_bank, read every step
  double load_reference_ = 1.0;
  double elevator_integral_deg_ = 0.0;
  double aileron_trim_deg_ = 0.0;  // proportional roll-rate loop about the trim aileron
  double rudder_integral_deg_ = 0.0;
  double throttle_integral_ = 0.0;
};

// The bank limit at flight-path angle gamma.
double bank_limit(const AutopilotLimits& limits, double gamma);

// The yaw rate of a coordinated turn at this bank, pitch and airspeed (body axis), rad/s.
double coordinated_yaw_rate(const StateVector& x);

}  // namespace slalom::planning::f16
