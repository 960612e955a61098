#pragma once

#include "slalom/planning/f16/atmosphere.hpp"

#include <Eigen/Core>

#include <optional>

namespace slalom::planning::f16 {

// The 13 states of the book's F-16 (Stevens & Lewis subroutine F), full scale, British units:
// airspeed ft/s; alpha, beta, phi, theta, psi rad; body rates P, Q, R rad/s; north, east, altitude ft;
// engine power percent (0..100).
enum StateIndex : int { kVt, kAlpha, kBeta, kPhi, kTheta, kPsi, kP, kQ, kR, kNorth, kEast, kAltitude, kPower, kStateCount };
using StateVector = Eigen::Matrix<double, kStateCount, 1>;

// Throttle 0..1; surfaces in degrees (elevator +-25, aileron +-21.5, rudder +-30; book sign conventions:
// positive elevator pitches nose down, positive aileron rolls left, positive rudder yaws nose left).
struct Controls {
  double throttle = 0.0;
  double elevator_deg = 0.0;
  double aileron_deg = 0.0;
  double rudder_deg = 0.0;
};

struct Parameters {
  double xcg = 0.35;  // c.g. as a fraction of the MAC (the book's nominal; 0.3 is its other case)
  // When set, air data and thrust use this altitude instead of the altitude state: the scaled model
  // flies a course a few tens of metres high in one air mass (docs/f16-model.md).
  std::optional<double> air_data_altitude_ft;

  // The air mass at air_data_altitude_ft, found once (with_air_data_altitude), not at each evaluation.
  std::optional<AirMass> air;
  static Parameters with_air_data_altitude(double xcg, double altitude_ft) {
    return {xcg, altitude_ft, air_mass(altitude_ft)};
  }
};

// Mass properties of the book's aircraft.
inline constexpr double kWeightLbf = 20500.0;
inline constexpr double kGravityFps2 = 32.17;

struct Derivatives {
  StateVector xdot = StateVector::Zero();
  double normal_load_factor = 0.0;   // AN: aerodynamic normal acceleration (body -z) in g
  double lateral_load_factor = 0.0;  // ALAT: body y acceleration in g
};

Derivatives derivatives(const StateVector& x, const Controls& u, const Parameters& parameters);
// derivatives(x, u, parameters).normal_load_factor, without the rest.
double normal_load_factor(const StateVector& x, const Controls& u, const Parameters& parameters);

// Velocity in the navigation frame (north, east, up), ft/s.
Eigen::Vector3d navigation_velocity(const StateVector& x);

}  // namespace slalom::planning::f16
