#include "slalom/planning/f16/dynamics.hpp"

#include "slalom/planning/f16/aerodynamics.hpp"
#include "slalom/planning/f16/atmosphere.hpp"
#include "slalom/planning/f16/engine.hpp"
#include "slalom/planning/f16/sin_cos.hpp"

#include <cmath>
#include <numbers>

namespace slalom::planning::f16 {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kMassSlug = kWeightLbf / kGravityFps2;
constexpr double kWingAreaFt2 = 300.0;
constexpr double kSpanFt = 30.0;
constexpr double kChordFt = 11.32;
constexpr double kEngineMomentum = 160.0;  // slug ft^2/s, along body x
// Inertia, slug ft^2.
constexpr double kJx = 9496.0, kJy = 55814.0, kJz = 63100.0, kJxz = 982.0;
constexpr double kGamma = kJx * kJz - kJxz * kJxz;
constexpr double kXpq = kJxz * (kJx - kJy + kJz);
constexpr double kXqr = kJz * (kJz - kJy) + kJxz * kJxz;
constexpr double kZpq = (kJx - kJy) * kJx + kJxz * kJxz;
constexpr double kYpr = kJz - kJx;

// Body-axis velocity components from airspeed and flow angles.
struct BodyVelocity {
  double u, v, w;
};
BodyVelocity body_velocity(const StateVector& x, const SinCos& alpha, const SinCos& beta) {
  return {x[kVt] * alpha.cos * beta.cos, x[kVt] * beta.sin, x[kVt] * alpha.sin * beta.cos};
}

// Sines and cosines of the Euler angles, each computed once per evaluation.
struct EulerTrig {
  double sph, cph, sth, cth, sps, cps;
};
EulerTrig euler_trig(const StateVector& x) {
  const SinCos phi = sin_cos(x[kPhi]), theta = sin_cos(x[kTheta]), psi = sin_cos(x[kPsi]);
  return {phi.sin, phi.cos, theta.sin, theta.cos, psi.sin, psi.cos};
}

Eigen::Vector3d to_navigation(const BodyVelocity& b, const EulerTrig& e) {
  const double north = b.u * e.cth * e.cps + b.v * (e.sph * e.sth * e.cps - e.cph * e.sps) +
                       b.w * (e.cph * e.sth * e.cps + e.sph * e.sps);
  const double east = b.u * e.cth * e.sps + b.v * (e.sph * e.sth * e.sps + e.cph * e.cps) +
                      b.w * (e.cph * e.sth * e.sps - e.sph * e.cps);
  const double up = b.u * e.sth - b.v * e.sph * e.cth - b.w * e.cph * e.cth;
  return {north, east, up};
}

double air_data_altitude(const StateVector& x, const Parameters& parameters) {
  return parameters.air_data_altitude_ft.value_or(x[kAltitude]);
}

AirData air_data_of(const StateVector& x, const Parameters& parameters) {
  if (parameters.air && parameters.air_data_altitude_ft) return air_data(x[kVt], *parameters.air);
  return air_data(x[kVt], air_data_altitude(x, parameters));
}

}  // namespace

Eigen::Vector3d navigation_velocity(const StateVector& x) {
  return to_navigation(body_velocity(x, sin_cos(x[kAlpha]), sin_cos(x[kBeta])), euler_trig(x));
}

double normal_load_factor(const StateVector& x, const Controls& u, const Parameters& parameters) {
  const double vt = x[kVt];
  const double qs = air_data_of(x, parameters).qbar_psf * kWingAreaFt2;
  const double cz = normal_force_coefficient(vt, x[kAlpha] * kRadToDeg, x[kBeta] * kRadToDeg, x[kQ], u.elevator_deg);
  return -(qs * cz / kMassSlug) / kGravityFps2;
}

Derivatives derivatives(const StateVector& x, const Controls& u, const Parameters& parameters) {
  const double vt = x[kVt];
  const double altitude = air_data_altitude(x, parameters);
  const AirData air = air_data_of(x, parameters);

  Derivatives out;
  StateVector& xd = out.xdot;
  xd[kPower] = power_rate(x[kPower], throttle_gearing(u.throttle));
  const double thrust = thrust_lbf(x[kPower], altitude, air.mach);

  const AeroCoefficients c = aero_coefficients({vt, x[kAlpha] * kRadToDeg, x[kBeta] * kRadToDeg, x[kP], x[kQ],
                                                x[kR], u.elevator_deg, u.aileron_deg, u.rudder_deg, parameters.xcg});

  const double p = x[kP], q = x[kQ], r = x[kR];
  const SinCos beta = sin_cos(x[kBeta]);
  const double cb = beta.cos;
  const BodyVelocity body = body_velocity(x, sin_cos(x[kAlpha]), beta);
  const double bu = body.u, bv = body.v, bw = body.w;
  const EulerTrig e = euler_trig(x);
  const double sth = e.sth, cth = e.cth, sph = e.sph, cph = e.cph;
  const double qs = air.qbar_psf * kWingAreaFt2;
  const double ay = qs * c.cy / kMassSlug;
  const double az = qs * c.cz / kMassSlug;

  // Force equations, in body axes, then to airspeed and flow angles.
  const double udot = r * bv - q * bw - kGravityFps2 * sth + (qs * c.cx + thrust) / kMassSlug;
  const double vdot = p * bw - r * bu + kGravityFps2 * cth * sph + ay;
  const double wdot = q * bu - p * bv + kGravityFps2 * cth * cph + az;
  const double uw2 = bu * bu + bw * bw;
  xd[kVt] = (bu * udot + bv * vdot + bw * wdot) / vt;
  xd[kAlpha] = (bu * wdot - bw * udot) / uw2;
  xd[kBeta] = (vt * vdot - bv * xd[kVt]) * cb / uw2;

  // Euler-angle kinematics.
  xd[kPsi] = (q * sph + r * cph) / cth;
  xd[kTheta] = q * cph - r * sph;
  xd[kPhi] = p + sth * xd[kPsi];

  // Moment equations (with the engine's angular momentum).
  const double roll = qs * kSpanFt * c.cl;
  const double pitch = qs * kChordFt * c.cm;
  const double yaw = qs * kSpanFt * c.cn;
  xd[kP] = (kXpq * p * q - kXqr * q * r + kJz * roll + kJxz * (yaw + q * kEngineMomentum)) / kGamma;
  xd[kQ] = (kYpr * p * r - kJxz * (p * p - r * r) + pitch - r * kEngineMomentum) / kJy;
  xd[kR] = (kZpq * p * q - kXpq * q * r + kJxz * roll + kJx * (yaw + q * kEngineMomentum)) / kGamma;

  const Eigen::Vector3d nav = to_navigation(body, e);
  xd[kNorth] = nav.x();
  xd[kEast] = nav.y();
  xd[kAltitude] = nav.z();

  out.normal_load_factor = -az / kGravityFps2;
  out.lateral_load_factor = ay / kGravityFps2;
  return out;
}

}  // namespace slalom::planning::f16
