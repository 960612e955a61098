// The F-16's evaluation is tuned for speed (shared table intervals, one trigonometric evaluation per
// angle, the load factor alone where only it is read). These tests hold it to what the straightforward
// evaluation computed: each manoeuvre's states, recorded from the code before that tuning (59d35bb),
// must come out the same to 1e-9 (at the step they were recorded at). A golden file, since sameness to
// the old model is the point.
#include "slalom/planning/analytic_shot.hpp"
#include "slalom/planning/f16/f16_aircraft_model.hpp"

#include "global_test_world.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace slalom::planning::f16 {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Model-unit state (x, y, z, yaw, pitch, roll, speed) then the full-scale 13 states.
using Recorded = std::array<double, 20>;

Recorded record(const F16AircraftModel& model) {
  const AircraftState s = model.state();
  Recorded r{s.position.x(), s.position.y(), s.position.z(), s.yaw, s.pitch, s.roll, s.speed};
  const StateVector& x = model.flight().full_scale_state();
  for (int i = 0; i < kStateCount; ++i) r[7 + static_cast<std::size_t>(i)] = x[i];
  return r;
}

void expect_same(const Recorded& actual, const Recorded& expected, const char* what) {
  for (std::size_t i = 0; i < actual.size(); ++i) {
    // Full-scale positions are thousands of feet: relative to the value's size.
    const double tolerance = 1e-9 * std::max(1.0, std::abs(expected[i]));
    EXPECT_NEAR(actual[i], expected[i], tolerance) << what << ", value " << i;
  }
  if (::testing::Test::HasFailure()) {
    std::printf("%s actual: {", what);
    for (const double v : actual) std::printf("%.17g, ", v);
    std::printf("}\n");
  }
}

// The recordings were made at an RK4 step (and autopilot period) of 0.02 s; the model flies at 0.05 s
// since session 7, held to them by TheDefaultStepFliesTheRecordedManoeuvres below.
F16ModelConfig recorded_config() {
  F16ModelConfig c;
  c.integration_step = 0.02;
  return c;
}

// The limits as the planner uses them; the measurement is the first thing every F-16 flight does.
const F16AircraftModel& model() {
  static const F16AircraftModel m(recorded_config(), 2.0);
  return m;
}

struct Leg {
  GuidanceCommand command;
  int steps;  // of 0.1 s, as the runtime commands
};

Recorded fly(const AircraftState& start, const std::vector<Leg>& legs, const F16AircraftModel& with = model()) {
  F16AircraftModel m = with;
  m.reset(start);
  for (const Leg& leg : legs)
    for (int i = 0; i < leg.steps; ++i) m.advance(leg.command, 0.1);
  return record(m);
}

TEST(F16RecordedFlight, TheMeasuredLimitsAreUnchanged) {
  const AircraftLimits l = model().limits();
  const Recorded actual{l.speed, l.min_turn_radius, l.min_vertical_turn_radius, l.max_climb};
  const Recorded expected{2, 18.994848696011235, 21.335067460795237, 0.17453292519943295};
  expect_same(actual, expected, "limits");
}

TEST(F16RecordedFlight, LevelTurnAndReversal) {
  const double roll = model().max_roll();
  const AircraftState start{Eigen::Vector3d(5.0, -3.0, 20.0), 0.4, 0.0, 0.0, 2.0, 0.0};
  const Recorded expected{
      54.492800917855952, -24.485547061089235, 19.734833195880974, 0.23797562199702316,
      -0.0037687021562541737, -0.021491243474567524, 1.9988666847378773, 655.79615641006467,
      0.055129498589560795, -1.3695292433047064e-06, -1.1353461498505444, 0.019501861685674901,
      1.2828406104105647, 0.0020582375491068347, 0.095468849641245912, -0.044494546382760181,
      -8033.3159649242889, 17878.215524230953, 6474.6828070475631, 19.573936401649387};
  expect_same(fly(start, {{{roll, 0.0, 2.0}, 150}, {{-roll, 0.0, 2.0}, 150}}), expected, "turn and reversal");
}

TEST(F16RecordedFlight, PullUpAndPushOver) {
  const double mu = model().limits().max_climb;
  const AircraftState start{Eigen::Vector3d(0.0, 0.0, 50.0), -2.0, 0.0, 0.0, 2.0, 3.0};
  const Recorded expected{
      -20.577151485197842, -44.961609554420491, 49.290812272061899, -1.9999997723313603,
      -0.17464616692130569, 9.8931239426747854e-11, 1.9919693045045417, 653.53323638600443,
      0.010914036513161248, -6.1571060709976763e-09, 9.8931239426747849e-09, -0.16373213040814452,
      3.5707961054881108, -5.5018632001855983e-09, 4.7972825892589209e-05, -2.99544680931683e-09,
      -14751.184237014595, -6751.0339518365608, 16171.526335978311, 1.5382663473333935};
  expect_same(fly(start, {{{0.0, mu, 2.0}, 100}, {{0.0, -mu, 2.0}, 150}}), expected, "pull-up and push-over");
}

TEST(F16RecordedFlight, ClimbingTurnFromABankedTrim) {
  const double roll = model().max_roll();
  const AircraftState start{Eigen::Vector3d(1.0, 2.0, 30.0), 1.0, 0.1, 0.6 * roll, 2.0, 0.0};
  const Recorded expected{
      -23.771832001049866, 43.71978039060906, 29.645186537030529, 2.5632621545770999, 0.080065722388106692,
      0.0063945283300843817, 2.1585323700265349, 708.17991142602841, 0.010775146206752304,
      -2.655914862730104e-05, 0.56893110912630762, 0.089130694846861216, -0.98661988935098144,
      -0.002587177578730141, 0.01535038953888182, 0.024379346511723497, 14343.759970672261,
      -7799.1574806594035, 9726.1110685795684, 29.624100211135733};
  expect_same(fly(start, {{{-roll, -0.05, 2.0}, 200}, {{0.3 * roll, 0.08, 2.1}, 100}}), expected, "banked trim");
}

TEST(F16RecordedFlight, AnalyticShotFliesTheSameStates) {
  const testing::BoxWorld space({-500, -500, -500}, {500, 500, 500});
  const AircraftState start{Eigen::Vector3d(0.0, 0.0, 50.0), 0.0, 0.0, 0.0, 2.0, 0.0};
  LocalGoal goal;
  goal.pose = {Eigen::Vector3d(70.0, 40.0, 58.0), 100.0 * kDeg, 5.0 * kDeg};
  const AnalyticShot shot = fly_analytic_shot(model(), start, goal, space, 2.0);
  const AircraftState& end = shot.end();
  const Recorded actual{static_cast<double>(shot.outcome), static_cast<double>(shot.flown.size()), end.position.x(),
                        end.position.y(), end.position.z(), end.yaw, end.pitch, end.roll, end.speed, end.time};
  const Recorded expected{
      0, 428, 70.491106929599539, 37.761165752906372, 57.801580785285545, 1.5785912266642554,
      0.093307850675006729, -0.016399476364561332, 2.0025797470953202, 42.700000000000337};
  expect_same(actual, expected, "shot");
}

// The model's own step (0.05 s) against the 0.02 s recordings above: the same manoeuvres, 25-30 s at the
// limits of bank and climb, end within 0.36 m (the banked trim's 65 m; the others 2-3 cm) and 0.42
// degrees of them, and the measured limits within 0.1 %. The autopilot runs once a step, so the flight
// changes with the step at first order: 0.01 s ends 0.12 m from the 0.02 s recording too. One step per
// control step (0.1 s) is where the loops stop settling: the level turn ends 11.6 m and 3.6 degrees off,
// the banked trim 14.6 m and 22 degrees.
TEST(F16RecordedFlight, TheDefaultStepFliesTheRecordedManoeuvres) {
  const F16AircraftModel coarse(F16ModelConfig{}, 2.0);
  ASSERT_EQ(F16ModelConfig{}.integration_step, 0.05);
  const AircraftLimits a = coarse.limits(), b = model().limits();
  EXPECT_NEAR(a.min_turn_radius, b.min_turn_radius, 1e-3 * b.min_turn_radius);
  EXPECT_NEAR(a.min_vertical_turn_radius, b.min_vertical_turn_radius, 1e-3 * b.min_vertical_turn_radius);
  EXPECT_EQ(a.max_climb, b.max_climb);
  const double roll = model().max_roll(), mu = model().limits().max_climb;
  struct Manoeuvre {
    const char* name;
    AircraftState start;
    std::vector<Leg> legs;
  };
  const std::vector<Manoeuvre> manoeuvres{
      {"turn and reversal", {Eigen::Vector3d(5.0, -3.0, 20.0), 0.4, 0.0, 0.0, 2.0, 0.0},
       {{{roll, 0.0, 2.0}, 150}, {{-roll, 0.0, 2.0}, 150}}},
      {"pull-up and push-over", {Eigen::Vector3d(0.0, 0.0, 50.0), -2.0, 0.0, 0.0, 2.0, 3.0},
       {{{0.0, mu, 2.0}, 100}, {{0.0, -mu, 2.0}, 150}}},
      {"banked trim", {Eigen::Vector3d(1.0, 2.0, 30.0), 1.0, 0.1, 0.6 * roll, 2.0, 0.0},
       {{{-roll, -0.05, 2.0}, 200}, {{0.3 * roll, 0.08, 2.1}, 100}}},
  };
  for (const Manoeuvre& m : manoeuvres) {
    const Recorded fine = fly(m.start, m.legs), actual = fly(m.start, m.legs, coarse);
    const Eigen::Vector3d off(actual[0] - fine[0], actual[1] - fine[1], actual[2] - fine[2]);
    std::printf("%s: position %.4f m, yaw %.4f, pitch %.4f, roll %.4f deg, speed %.5f m/s\n", m.name, off.norm(),
                std::remainder(actual[3] - fine[3], 2 * std::numbers::pi) / kDeg, (actual[4] - fine[4]) / kDeg,
                (actual[5] - fine[5]) / kDeg, actual[6] - fine[6]);
    EXPECT_LT(off.norm(), 0.5) << m.name;
    EXPECT_LT(std::abs(std::remainder(actual[3] - fine[3], 2 * std::numbers::pi)), 0.5 * kDeg) << m.name;
    EXPECT_LT(std::abs(actual[4] - fine[4]), 0.3 * kDeg) << m.name;
    EXPECT_LT(std::abs(actual[5] - fine[5]), 0.3 * kDeg) << m.name;
    EXPECT_LT(std::abs(actual[6] - fine[6]), 1e-3) << m.name;
  }
}

}  // namespace
}  // namespace slalom::planning::f16
