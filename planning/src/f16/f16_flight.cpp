#include "slalom/planning/f16/f16_flight.hpp"

#include "slalom/planning/f16/trim.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace slalom::planning::f16 {
F16Flight::F16Flight(const F16ModelConfig& config) : config_(config), autopilot_(config.autopilot) {}

void F16Flight::reset(const AircraftState& state) {
  assert(state.speed > 0.0);
  const double to_feet = config_.feet_per_model_metre();
  const AutopilotLimits& limits = config_.autopilot;
  TrimCondition condition;
  condition.vt_fps = state.speed * to_feet;
  condition.altitude_ft = config_.air_data_altitude_ft;
  condition.gamma = std::clamp(state.pitch, -limits.max_climb, limits.max_climb);
  condition.parameters = config_.parameters();
  const double max_bank = bank_limit(limits, condition.gamma);
  const TrimResult trimmed = trim_banked(condition, std::clamp(state.roll, -max_bank, max_bank));

  x_ = trimmed.state;
  // Turn the trimmed aircraft so its velocity has the state's heading (yaw is CCW from east; psi and
  // the navigation heading are clockwise from north).
  const Eigen::Vector3d velocity = navigation_velocity(x_);
  const double heading_offset = std::atan2(velocity.y(), velocity.x());
  x_[kPsi] = std::numbers::pi / 2 - state.yaw - heading_offset;
  x_[kEast] = state.position.x() * to_feet;
  x_[kNorth] = state.position.y() * to_feet;
  x_[kAltitude] = state.position.z() * to_feet;
  controls_ = trimmed.controls;
  autopilot_.reset(x_, controls_, normal_load_factor());
  time_ = state.time;
}

AircraftState F16Flight::state() const {
  const double to_model = 1.0 / config_.feet_per_model_metre();
  const Eigen::Vector3d velocity = navigation_velocity(x_);  // north, east, up
  AircraftState s;
  s.position = Eigen::Vector3d(x_[kEast], x_[kNorth], x_[kAltitude]) * to_model;
  s.yaw = std::atan2(velocity.x(), velocity.y());
  s.pitch = std::asin(std::clamp(velocity.z() / x_[kVt], -1.0, 1.0));
  s.roll = x_[kPhi];
  s.speed = x_[kVt] * to_model;
  s.time = time_;
  return s;
}

double F16Flight::normal_load_factor() const {
  return f16::normal_load_factor(x_, controls_, config_.parameters());
}

void F16Flight::advance(const GuidanceCommand& command, double dt) {
  const Parameters p = config_.parameters();
  const AutopilotCommand full_scale{command.roll, command.pitch, command.speed * config_.feet_per_model_metre()};
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / config_.integration_step - 1e-9)));
  const double h = dt / steps;
  for (int i = 0; i < steps; ++i) {
    controls_ = autopilot_.update(x_, f16::normal_load_factor(x_, controls_, p), full_scale, h);
    // Classical RK4 with the controls held over the step.
    const StateVector k1 = derivatives(x_, controls_, p).xdot;
    const StateVector k2 = derivatives(x_ + 0.5 * h * k1, controls_, p).xdot;
    const StateVector k3 = derivatives(x_ + 0.5 * h * k2, controls_, p).xdot;
    const StateVector k4 = derivatives(x_ + h * k3, controls_, p).xdot;
    x_ += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  time_ += dt;
}

}  // namespace slalom::planning::f16
