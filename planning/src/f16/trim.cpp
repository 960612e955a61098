#include "slalom/planning/f16/trim.hpp"

#include "slalom/planning/angle_constants.hpp"
#include "slalom/planning/f16/engine.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <numbers>

namespace slalom::planning::f16 {
namespace {

// Unknowns: throttle, elevator, aileron, rudder (deg), alpha, beta (rad).
using Unknowns = Eigen::Matrix<double, 6, 1>;
using Residual = Eigen::Matrix<double, 6, 1>;

constexpr std::array<double, 6> kLower{0.0, -25.0, -21.5, -30.0, -10.0 * kDegToRad, -30.0 * kDegToRad};
constexpr std::array<double, 6> kUpper{1.0, 25.0, 21.5, 30.0, 45.0 * kDegToRad, 30.0 * kDegToRad};
constexpr std::array<double, 6> kDifferenceStep{1e-7, 1e-5, 1e-5, 1e-5, 1e-7, 1e-7};

Unknowns clamp_to_bounds(Unknowns z) {
  for (int i = 0; i < 6; ++i) z[i] = std::clamp(z[i], kLower[i], kUpper[i]);
  return z;
}

Controls controls_of(const Unknowns& z) { return {z[0], z[1], z[2], z[3]}; }

// The book's constraints: bank from the coordinated-turn condition, pitch from the rate of climb, body
// rates from the turn rate (eqs. 3.6-5, 3.6-3 and the kinematics of a steady turn).
StateVector constrained_state(const TrimCondition& c, const Unknowns& z) {
  const double alpha = z[4], beta = z[5];
  const double g = c.turn_rate * c.vt_fps / kGravityFps2;
  const double sg = std::sin(c.gamma);
  double phi = 0.0;
  if (g != 0.0) {
    const double a = 1.0 - g * std::tan(alpha) * std::sin(beta);
    const double b = sg / std::cos(beta);
    const double cc = 1.0 + g * g * std::cos(beta) * std::cos(beta);
    const double root = std::sqrt(cc * (1.0 - b * b) + g * g * std::sin(beta) * std::sin(beta));
    const double num = (a - b * b) + b * std::tan(alpha) * root;
    const double den = a * a - b * b * (1.0 + cc * std::tan(alpha) * std::tan(alpha));
    phi = std::atan(g * std::cos(beta) / std::cos(alpha) * num / den);
  }
  const double a = std::cos(alpha) * std::cos(beta);
  const double b = std::sin(phi) * std::sin(beta) + std::cos(phi) * std::sin(alpha) * std::cos(beta);
  const double theta = std::atan((a * b + sg * std::sqrt(a * a - sg * sg + b * b)) / (a * a - sg * sg));

  StateVector x = StateVector::Zero();
  x[kVt] = c.vt_fps;
  x[kAlpha] = alpha;
  x[kBeta] = beta;
  x[kPhi] = phi;
  x[kTheta] = theta;
  x[kPsi] = c.psi;
  x[kP] = -c.turn_rate * std::sin(theta);
  x[kQ] = c.turn_rate * std::sin(phi) * std::cos(theta);
  x[kR] = c.turn_rate * std::cos(phi) * std::cos(theta);
  x[kAltitude] = c.altitude_ft;
  x[kPower] = throttle_gearing(z[0]);
  return x;
}

Residual residual(const TrimCondition& c, const Unknowns& z) {
  const StateVector xd = derivatives(constrained_state(c, z), controls_of(z), c.parameters).xdot;
  return {xd[kVt], xd[kAlpha], xd[kBeta], xd[kP], xd[kQ], xd[kR]};
}

double book_cost(const Residual& r) {
  return r[0] * r[0] + 100.0 * (r[1] * r[1] + r[2] * r[2]) + 10.0 * (r[3] * r[3] + r[4] * r[4] + r[5] * r[5]);
}

Unknowns initial_guess(const TrimCondition& c) {
  // Lift for the load factor of the turn at a lift-curve slope of about 0.07 per degree.
  const double qbar = 0.5 * 2.377e-3 * c.vt_fps * c.vt_fps;
  const double load_factor = std::sqrt(1.0 + std::pow(c.turn_rate * c.vt_fps / kGravityFps2, 2.0));
  const double lift_coefficient = load_factor * kWeightLbf / (qbar * 300.0);
  const double alpha_deg = std::clamp(lift_coefficient / 0.07, -5.0, 30.0);
  Unknowns z;
  z << 0.3, -1.0, 0.0, 0.0, alpha_deg * kDegToRad, 0.0;
  return z;
}

}  // namespace

TrimResult trim(const TrimCondition& condition) {
  Unknowns z = initial_guess(condition);
  Residual r = residual(condition, z);
  double cost = book_cost(r);
  constexpr int kMaxIterations = 100;
  for (int iteration = 0; iteration < kMaxIterations && cost > 1e-24; ++iteration) {
    Eigen::Matrix<double, 6, 6> jacobian;
    for (int i = 0; i < 6; ++i) {
      Unknowns zi = z;
      zi[i] += kDifferenceStep[i];
      jacobian.col(i) = (residual(condition, zi) - r) / kDifferenceStep[i];
    }
    const Unknowns step = jacobian.colPivHouseholderQr().solve(-r);
    // Backtrack on the cost: the tables are piecewise linear, so full steps can overshoot a kink.
    double fraction = 1.0;
    bool improved = false;
    for (int halving = 0; halving < 30 && !improved; ++halving, fraction *= 0.5) {
      const Unknowns candidate = clamp_to_bounds(z + fraction * step);
      const Residual candidate_residual = residual(condition, candidate);
      const double candidate_cost = book_cost(candidate_residual);
      if (candidate_cost < cost) {
        z = candidate;
        r = candidate_residual;
        cost = candidate_cost;
        improved = true;
      }
    }
    if (!improved) break;
  }
  TrimResult result;
  result.state = constrained_state(condition, z);
  result.controls = controls_of(z);
  result.cost = cost;
  result.converged = cost < 1e-12;
  return result;
}

TrimResult trim_banked(TrimCondition condition, double bank) {
  assert(std::abs(bank) < std::numbers::pi / 2);
  if (bank == 0.0) {
    condition.turn_rate = 0.0;
    return trim(condition);
  }
  // tan(phi) grows about linearly with the turn rate; rescale until the bank matches.
  condition.turn_rate = kGravityFps2 * std::tan(bank) / condition.vt_fps;
  TrimResult result = trim(condition);
  for (int iteration = 0; iteration < 20 && std::abs(result.state[kPhi] - bank) > 1e-10; ++iteration) {
    condition.turn_rate *= std::tan(bank) / std::tan(result.state[kPhi]);
    result = trim(condition);
  }
  return result;
}

}  // namespace slalom::planning::f16
