#include "slalom/planning/f16/f16_aircraft_model.hpp"

#include "slalom/planning/coordinated_turn.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slalom::planning::f16 {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// The book's g (32.17 ft/s^2) at model scale.
constexpr double kModelGravity = 32.17 * 0.3048 * 0.01;

AircraftState level(double speed = 2.0) { return {Eigen::Vector3d(5.0, -3.0, 20.0), 0.4, 0.0, 0.0, speed, 0.0}; }

// One measurement shared by the tests (it flies about a minute of manoeuvres).
const F16Envelope& envelope() {
  static const F16Envelope e = measure_f16_envelope();
  return e;
}

TEST(F16Flight, ResetTrimsAtTheRequestedStateAndHoldsIt) {
  F16Flight flight;
  const AircraftState start{Eigen::Vector3d(1.0, 2.0, 30.0), 1.0, 0.1, 0.3, 2.0, 4.0};
  flight.reset(start);
  const AircraftState s = flight.state();
  EXPECT_NEAR((s.position - start.position).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.yaw, start.yaw, 1e-9);
  EXPECT_NEAR(s.pitch, start.pitch, 1e-6);
  EXPECT_NEAR(s.roll, start.roll, 1e-9);
  EXPECT_NEAR(s.speed, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.time, 4.0);
  // Held command = the trim: nothing changes but position and heading (a steady climbing turn); the
  // autopilot's load-factor demand ignores the thrust's small lift share, hence a tiny bank settling.
  flight.advance({start.roll, start.pitch, 2.0}, 2.0);
  const AircraftState later = flight.state();
  EXPECT_NEAR(later.roll, start.roll, 0.1 * kDeg);
  EXPECT_NEAR(later.pitch, start.pitch, 1e-4);
  EXPECT_NEAR(later.speed, 2.0, 1e-4);
  EXPECT_NEAR(later.position.z() - start.position.z(), 2.0 * 2.0 * std::sin(start.pitch), 1e-3);
  EXPECT_LT(later.yaw, start.yaw);  // right bank turns clockwise seen from above
  EXPECT_DOUBLE_EQ(later.time, 6.0);
}

TEST(F16Flight, AutopilotTracksABankCommand) {
  F16Flight flight;
  flight.reset(level());
  const GuidanceCommand command{-40.0 * kDeg, 0.0, 2.0};
  flight.advance(command, 2.0);
  EXPECT_NEAR(flight.state().roll, -40.0 * kDeg, 2.0 * kDeg);
  flight.advance(command, 6.0);
  const AircraftState s = flight.state();
  EXPECT_NEAR(s.roll, -40.0 * kDeg, 0.2 * kDeg);
  EXPECT_NEAR(s.pitch, 0.0, 0.2 * kDeg);  // level turn: the load factor loop holds the flight path
  EXPECT_NEAR(s.speed, 2.0, 0.02);
  EXPECT_NEAR(flight.full_scale_state()[kBeta], 0.0, 0.1 * kDeg);  // coordinated
}

TEST(F16Flight, AutopilotTracksAFlightPathAngleCommand) {
  F16Flight flight;
  flight.reset(level());
  const GuidanceCommand command{0.0, 15.0 * kDeg, 2.0};
  flight.advance(command, 5.0);
  EXPECT_NEAR(flight.state().pitch, 15.0 * kDeg, 1.0 * kDeg);
  flight.advance(command, 10.0);
  const AircraftState s = flight.state();
  EXPECT_NEAR(s.pitch, 15.0 * kDeg, 0.1 * kDeg);
  EXPECT_NEAR(s.roll, 0.0, 0.01 * kDeg);
  EXPECT_NEAR(s.speed, 2.0, 0.02);
  // Commands beyond the envelope are clamped to it.
  flight.advance({0.0, 80.0 * kDeg, 2.0}, 20.0);
  EXPECT_NEAR(flight.state().pitch, 45.0 * kDeg, 0.2 * kDeg);
  EXPECT_NEAR(flight.state().speed, 2.0, 0.05);  // max afterburner holds 2 m/s in the 45 deg climb
}

TEST(F16Envelope, TurnRadiusIsTheCoordinatedTurnAtTheBankLimit) {
  const F16Envelope& e = envelope();
  EXPECT_NEAR(e.bank, 65.0 * kDeg, 0.5 * kDeg);
  // R = V^2 / (g tan(phi)) with V and g both scaled by 1/100.
  const double expected = e.speed * e.speed / (kModelGravity * std::tan(e.bank));
  EXPECT_NEAR(e.turn_radius, expected, 0.02 * expected);
  // The paper measured 20 m for both radii.
  EXPECT_NEAR(e.turn_radius, 20.0, 1.5);
  EXPECT_NEAR(e.pull_up_radius, 20.0, 2.0);
  EXPECT_NEAR(e.push_over_radius, 20.0, 2.0);
}

TEST(F16Envelope, VerticalRadiiFollowFromTheLoadFactorLimits) {
  const F16Envelope& e = envelope();
  const AutopilotLimits limits;
  // Path curvature in the vertical plane is g (n - cos(gamma)) / V^2: between gamma = 5 and 30 deg the
  // radius lies between its values at the two ends (the speed changes a little on the way).
  const auto radius = [&](double load, double gamma) {
    return e.speed * e.speed / (kModelGravity * std::abs(load - std::cos(gamma)));
  };
  EXPECT_GT(e.pull_up_radius, 0.9 * radius(limits.max_load_factor, 30.0 * kDeg));
  EXPECT_LT(e.pull_up_radius, 1.05 * radius(limits.max_load_factor, 5.0 * kDeg));
  EXPECT_GT(e.push_over_radius, 0.95 * radius(limits.min_load_factor, 5.0 * kDeg));
  EXPECT_LT(e.push_over_radius, 1.1 * radius(limits.min_load_factor, 30.0 * kDeg));
}

// Below about 12 deg of descent idle thrust and drag no longer balance gravity at 2 m/s (the book's aircraft
// has no speed brake): the steepest steady descent is the last whole degree that trims with throttle left.
TEST(F16Envelope, SteepestDescentIsTheLastOneTheSpeedLoopCanHold) {
  const F16Envelope& e = envelope();
  EXPECT_NEAR(e.steepest_descent, 10.0 * kDeg, 1e-12);
  F16Flight flight;
  flight.reset(level());
  flight.advance({0.0, -e.steepest_descent, 2.0}, 60.0);
  EXPECT_NEAR(flight.state().pitch, -e.steepest_descent, 0.1 * kDeg);
  EXPECT_NEAR(flight.state().speed, 2.0, 0.01);
  EXPECT_GT(flight.controls().throttle, 0.0);
  // Twice as steep, it gathers speed until the overspeed protection levels it off.
  F16Flight steep;
  steep.reset(level());
  double fastest = 0.0;
  for (int k = 0; k < 600; ++k) {
    steep.advance({0.0, -2.0 * e.steepest_descent, 2.0}, 0.1);
    fastest = std::max(fastest, steep.state().speed);
  }
  EXPECT_GT(fastest, 2.06);
  EXPECT_LT(steep.controls().throttle, 1e-9);
}

TEST(F16AircraftModel, LimitsComeFromTheMeasurement) {
  const F16AircraftModel model;
  const AircraftLimits limits = model.limits();
  const F16Envelope& e = envelope();
  EXPECT_DOUBLE_EQ(limits.speed, 2.0);
  EXPECT_DOUBLE_EQ(limits.min_turn_radius, e.turn_radius);
  EXPECT_DOUBLE_EQ(limits.min_vertical_turn_radius, std::max(e.pull_up_radius, e.push_over_radius));
  EXPECT_DOUBLE_EQ(limits.max_climb, e.steepest_descent);
  // In the planner's (real-gravity) roll convention the 65 deg bank limit is the bank of the minimum-radius
  // turn: the guidance's max_bank(limits, 0) (docs/f16-model.md).
  EXPECT_DOUBLE_EQ(model.max_roll(), std::atan(std::tan(65.0 * kDeg) * 0.01));
  EXPECT_NEAR(model.max_roll(), max_bank(limits, 0.0), 0.01 * model.max_roll());
  EXPECT_DOUBLE_EQ(model.f16_bank(model.max_roll()), 65.0 * kDeg);
}

TEST(F16AircraftModel, SpeaksThePlannersRollConvention) {
  F16AircraftModel model(F16ModelConfig{}, AircraftLimits{});
  const double roll = bank_for_curvature(2.0, 0.0, -1.0 / 25.0);  // a 25 m right turn
  model.reset({Eigen::Vector3d::Zero(), 0.0, 0.0, roll, 2.0, 0.0});
  EXPECT_NEAR(model.state().roll, roll, 1e-12);
  EXPECT_NEAR(model.flight().state().roll, model.f16_bank(roll), 1e-9);
  // Held, that bank flies the 25 m circle: heading turns at V / R.
  model.advance({roll, 0.0, 2.0}, 10.0);
  EXPECT_NEAR(model.state().yaw, -10.0 * 2.0 / 25.0, 0.01);
}

TEST(F16AircraftModel, CloneIsIndependentAndDeterministic) {
  F16AircraftModel model(F16ModelConfig{}, AircraftLimits{});
  AircraftModel& base = model;
  base.reset(level());
  base.advance({0.01, 0.1, 2.0}, 1.0);
  const std::unique_ptr<AircraftModel> copy = base.clone();
  const AircraftState at_clone = copy->state();

  base.advance({-0.01, -0.1, 2.0}, 3.0);
  EXPECT_EQ(copy->state().position, at_clone.position);  // the original's flight does not move the clone

  copy->advance({-0.01, -0.1, 2.0}, 3.0);
  const AircraftState a = base.state(), b = copy->state();
  EXPECT_EQ(a.position, b.position);  // same hidden state (rates, engine, integrators) -> same flight
  EXPECT_EQ(a.roll, b.roll);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(copy->limits(), base.limits());
}

}  // namespace
}  // namespace slalom::planning::f16
