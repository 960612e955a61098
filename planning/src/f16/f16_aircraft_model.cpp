#include "slalom/planning/f16/f16_aircraft_model.hpp"

#include "slalom/planning/angle_constants.hpp"
#include "slalom/planning/f16/trim.hpp"

#include <cmath>
#include <numbers>

namespace slalom::planning::f16 {
namespace {

constexpr double kSamplePeriod = 0.05;  // s
// The throttle a steady descent must leave the speed loop to cut (about 2 degrees of flight-path angle).
constexpr double kDescentThrottleMargin = 0.04;

double wrap_angle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Level turn at the bank limit: after the roll-in has settled, arc length over heading change.
double measure_turn(F16Flight flight, double speed, double& bank) {
  flight.reset({Eigen::Vector3d::Zero(), 0.0, 0.0, 0.0, speed, 0.0});
  const GuidanceCommand command{flight.config().autopilot.max_bank, 0.0, speed};
  for (double t = 0.0; t < 15.0; t += kSamplePeriod) flight.advance(command, kSamplePeriod);
  double arc = 0.0, turned = 0.0;
  AircraftState previous = flight.state();
  for (double t = 0.0; t < 30.0; t += kSamplePeriod) {
    flight.advance(command, kSamplePeriod);
    const AircraftState now = flight.state();
    arc += (now.position - previous.position).head<2>().norm();
    turned += wrap_angle(now.yaw - previous.yaw);
    previous = now;
  }
  bank = previous.roll;
  return arc / std::abs(turned);
}

// From level flight to the climb (or dive) limit: the path's mean radius of curvature in the vertical
// plane while the flight-path angle passes from 5 to 30 degrees (the load factor is at its limit there).
double measure_vertical(F16Flight flight, double speed, double direction) {
  flight.reset({Eigen::Vector3d::Zero(), 0.0, 0.0, 0.0, speed, 0.0});
  const GuidanceCommand command{0.0, direction * flight.config().autopilot.max_climb, speed};
  const double from = 5.0 * kDegToRad, to = 30.0 * kDegToRad;
  double arc = 0.0;
  double entered = 0.0, left = 0.0;
  AircraftState previous = flight.state();
  for (double t = 0.0; t < 60.0; t += kSamplePeriod) {
    flight.advance(command, kSamplePeriod);
    const AircraftState now = flight.state();
    const double climb = direction * now.pitch;
    if (climb >= from && entered == 0.0) entered = climb;
    if (entered != 0.0) arc += (now.position - previous.position).norm();
    previous = now;
    if (climb >= to) {
      left = climb;
      break;
    }
  }
  return left > entered ? arc / (left - entered) : 0.0;
}

// The steepest descent held at `speed`, in whole degrees: the last flight-path angle whose trim converges
// with at least kDescentThrottleMargin of throttle. Steeper, idle thrust cannot hold the speed.
double steepest_steady_descent(const F16ModelConfig& config, double speed) {
  TrimCondition condition;
  condition.vt_fps = speed * config.feet_per_model_metre();
  condition.altitude_ft = config.air_data_altitude_ft;
  condition.parameters = config.parameters();
  double steepest = 0.0;
  for (double deg = 1.0; deg * kDegToRad <= config.autopilot.max_climb + 1e-12; deg += 1.0) {
    condition.gamma = -deg * kDegToRad;
    const TrimResult r = trim(condition);
    if (!r.converged || r.controls.throttle < kDescentThrottleMargin) break;
    steepest = deg * kDegToRad;
  }
  return steepest;
}

}  // namespace

F16Envelope measure_f16_envelope(const F16ModelConfig& config, double speed) {
  const F16Flight flight(config);
  F16Envelope e;
  e.speed = speed;
  e.turn_radius = measure_turn(flight, speed, e.bank);
  e.pull_up_radius = measure_vertical(flight, speed, 1.0);
  e.push_over_radius = measure_vertical(flight, speed, -1.0);
  e.steepest_descent = steepest_steady_descent(config, speed);
  return e;
}

AircraftLimits f16_limits(const F16ModelConfig& config, double speed) {
  const F16Envelope e = measure_f16_envelope(config, speed);
  return {speed, e.turn_radius, std::max(e.pull_up_radius, e.push_over_radius),
          std::min(config.autopilot.max_climb, e.steepest_descent)};
}

F16AircraftModel::F16AircraftModel(const F16ModelConfig& config, double speed)
    : F16AircraftModel(config, f16_limits(config, speed)) {}

F16AircraftModel::F16AircraftModel(const F16ModelConfig& config, const AircraftLimits& limits)
    : flight_(config), limits_(limits) {
  flight_.reset({Eigen::Vector3d::Zero(), 0.0, 0.0, 0.0, limits.speed, 0.0});
}

double F16AircraftModel::planner_roll(double f16_bank) const {
  return std::atan(std::tan(f16_bank) * flight_.config().length_scale);
}

double F16AircraftModel::f16_bank(double planner_roll) const {
  return std::atan(std::tan(planner_roll) / flight_.config().length_scale);
}

void F16AircraftModel::reset(const AircraftState& state) {
  AircraftState f16 = state;
  f16.roll = f16_bank(state.roll);
  flight_.reset(f16);
}

AircraftState F16AircraftModel::state() const {
  AircraftState s = flight_.state();
  s.roll = planner_roll(s.roll);
  return s;
}

void F16AircraftModel::advance(const GuidanceCommand& command, double dt) {
  GuidanceCommand f16 = command;
  f16.roll = f16_bank(command.roll);
  flight_.advance(f16, dt);
}

}  // namespace slalom::planning::f16
