#include "slalom/planning/f16/autopilot.hpp"

#include <algorithm>
#include <cmath>

namespace slalom::planning::f16 {
namespace {


// Gains (full scale; surfaces in degrees). Tuned on the book's aircraft at 600-700 ft/s, sea level.
constexpr double kPathGain = 0.8;            // flight-path error -> path rate, 1/s
constexpr double kLoadReferenceTime = 0.2;   // s, reference model of the load-factor demand
constexpr double kLoadProportional = 4.0;    // elevator deg per g of load-factor error
constexpr double kLoadIntegral = 4.0;        // elevator deg per g s
constexpr double kPitchDamping = 15.0;       // elevator deg per rad/s of pitch rate
constexpr double kBankGain = 2.0;            // bank error -> roll-rate demand, 1/s
constexpr double kRollProportional = 20.0;   // aileron deg per rad/s of roll-rate error
constexpr double kSideslipProportional = 57.3;  // rudder deg per rad of sideslip
constexpr double kSideslipIntegral = 115.0;     // rudder deg per rad s of sideslip
constexpr double kYawDamping = 20.0;            // rudder deg per rad/s of yaw-rate error
constexpr double kSpeedProportional = 0.005;    // throttle per ft/s
constexpr double kSpeedIntegral = 0.002;        // throttle per ft
// Throttle feed-forward from the trim throttle at 2 m/s (656 ft/s, sea level): the climb's share of the
// thrust, W sin(gamma), is 0.2 throttle per 10 degrees of flight-path angle; the induced drag of a banked
// turn grows with n^2, +0.06 at the 65-degree bank limit (2.37 g). Without it the PI loop lets the speed
// sag by several per cent at each pull-up into a climbing turn, and a slower aircraft turns tighter.
constexpr double kThrottlePerSinGamma = 1.16;
constexpr double kThrottlePerLoadSquared = 0.0128;

constexpr double kElevatorLimit = 25.0, kAileronLimit = 21.5, kRudderLimit = 30.0;

double flight_path_angle(const StateVector& x) {
  return std::asin(std::clamp(navigation_velocity(x).z() / x[kVt], -1.0, 1.0));
}

double throttle_feed_forward(double gamma, double load_factor) {
  return kThrottlePerSinGamma * std::sin(gamma) + kThrottlePerLoadSquared * (load_factor * load_factor - 1.0);
}

// Integrate unless the output is saturated and the error would push it further (anti-windup).
void integrate(double& integral, double rate, double dt, double output, double limit) {
  if ((output >= limit && rate > 0.0) || (output <= -limit && rate < 0.0)) return;
  integral += rate * dt;
}

double bank_limit_of_tan(double tan_max_bank, double gamma) { return std::atan(tan_max_bank * std::cos(gamma)); }

}  // namespace

double bank_limit(const AutopilotLimits& limits, double gamma) {
  return bank_limit_of_tan(std::tan(limits.max_bank), gamma);
}

double coordinated_yaw_rate(const StateVector& x) {
  return kGravityFps2 * std::sin(x[kPhi]) * std::cos(x[kTheta]) / x[kVt];
}

Autopilot::Autopilot(const AutopilotLimits& limits) : limits_(limits), tan_max_bank_(std::tan(limits.max_bank)) {}

void Autopilot::reset(const StateVector& trimmed, const Controls& trim_controls, double trim_load_factor) {
  load_reference_ = trim_load_factor;
  elevator_integral_deg_ = trim_controls.elevator_deg - kPitchDamping * trimmed[kQ];
  aileron_trim_deg_ = trim_controls.aileron_deg - kRollProportional * trimmed[kP];
  rudder_integral_deg_ = trim_controls.rudder_deg + kSideslipProportional * trimmed[kBeta] -
                         kYawDamping * (trimmed[kR] - coordinated_yaw_rate(trimmed));
  throttle_integral_ = trim_controls.throttle - throttle_feed_forward(flight_path_angle(trimmed), trim_load_factor);
}

Controls Autopilot::update(const StateVector& x, double normal_load_factor, const AutopilotCommand& command,
                           double dt) {
  const double vt = x[kVt];
  Controls u;

  // Flight path -> load factor -> elevator (positive elevator pitches nose down).
  const double gamma = flight_path_angle(x);
  // Overspeed protection: idle thrust cannot hold the speed in a dive steeper than about 12 degrees and
  // there is no speed brake, so the dive floor rises from -max_climb at 3 % overspeed to level at 15 %.
  const double overspeed = (vt - command.vt_fps) / command.vt_fps;
  const double dive_floor = -limits_.max_climb * std::clamp((0.15 - overspeed) / 0.12, 0.0, 1.0);
  const double gamma_command = std::clamp(command.gamma, dive_floor, limits_.max_climb);
  const double path_rate = kPathGain * (gamma_command - gamma);
  // Banked, the lift also curves the path horizontally, by n g sin(phi) / (V cos(gamma))^2: bound n so that
  // this never exceeds the level turn at the bank limit, g tan(max_bank) / V^2 (steady turns within the
  // bank limit are not affected; pull-ups while banked are).
  const double horizontal_bound =
      tan_max_bank_ * std::cos(gamma) * std::cos(gamma) / std::max(std::abs(std::sin(x[kPhi])), 1e-6);
  const double lowest = std::max(limits_.min_load_factor, -horizontal_bound);
  const double highest = std::min(limits_.max_load_factor, horizontal_bound);
  const double load_command = std::clamp(
      (vt * path_rate / kGravityFps2 + std::cos(gamma)) / std::max(std::cos(x[kPhi]), 0.2), lowest, highest);
  load_reference_ = std::clamp(load_reference_ + (load_command - load_reference_) * std::min(1.0, dt / kLoadReferenceTime),
                               lowest, highest);
  const double load_error = load_reference_ - normal_load_factor;
  u.elevator_deg = std::clamp(elevator_integral_deg_ - kLoadProportional * load_error + kPitchDamping * x[kQ],
                              -kElevatorLimit, kElevatorLimit);
  integrate(elevator_integral_deg_, -kLoadIntegral * load_error, dt, u.elevator_deg, kElevatorLimit);

  // Bank -> roll rate -> aileron (positive aileron rolls left).
  const double max_bank = bank_limit_of_tan(tan_max_bank_, gamma);
  const double bank_command = std::clamp(command.bank, -max_bank, max_bank);
  const double roll_rate_command =
      std::clamp(kBankGain * (bank_command - x[kPhi]), -limits_.max_roll_rate, limits_.max_roll_rate);
  const double roll_rate_error = roll_rate_command - x[kP];
  u.aileron_deg =
      std::clamp(aileron_trim_deg_ - kRollProportional * roll_rate_error, -kAileronLimit, kAileronLimit);

  // Zero sideslip with yaw damping (positive rudder yaws nose left).
  const double yaw_rate_error = x[kR] - coordinated_yaw_rate(x);
  u.rudder_deg = std::clamp(rudder_integral_deg_ - kSideslipProportional * x[kBeta] + kYawDamping * yaw_rate_error,
                            -kRudderLimit, kRudderLimit);
  integrate(rudder_integral_deg_, -kSideslipIntegral * x[kBeta], dt, u.rudder_deg, kRudderLimit);

  // Airspeed -> throttle.
  const double speed_error = command.vt_fps - vt;
  const double feed_forward = throttle_feed_forward(gamma, load_reference_);
  u.throttle = std::clamp(throttle_integral_ + feed_forward + kSpeedProportional * speed_error, 0.0, 1.0);
  if (!((u.throttle >= 1.0 && speed_error > 0.0) || (u.throttle <= 0.0 && speed_error < 0.0))) {
    throttle_integral_ =
        std::clamp(throttle_integral_ + kSpeedIntegral * speed_error * dt, -feed_forward, 1.0 - feed_forward);
  }
  return u;
}

}  // namespace slalom::planning::f16
