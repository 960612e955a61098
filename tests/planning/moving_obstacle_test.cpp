#include "slalom/planning/moving_obstacle.hpp"

#include <gtest/gtest.h>

#include <random>

namespace slalom::planning {
namespace {

void expect_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-9) {
  EXPECT_LT((a - b).norm(), tol) << "got (" << a.transpose() << "), expected (" << b.transpose() << ")";
}

TEST(ObstacleMotion, MovesThroughTheWaypointsAtItsSpeedThenStops) {
  // 0 -> (30,0,0): 10 s at 3 m/s; -> (30,40,0): 40 m, 13.33 s more.
  const ObstacleMotion m({0, 0, 0}, {{30, 0, 0}, {30, 40, 0}}, 3.0, false);
  expect_near(m.position_at(0.0), {0, 0, 0});
  expect_near(m.position_at(-5.0), {0, 0, 0});
  expect_near(m.position_at(5.0), {15, 0, 0});
  expect_near(m.position_at(10.0), {30, 0, 0});
  expect_near(m.position_at(12.0), {30, 6, 0});
  expect_near(m.velocity_at(5.0), {3, 0, 0});
  expect_near(m.velocity_at(12.0), {0, 3, 0});
  // Stopped at the last waypoint, for good.
  expect_near(m.position_at(70.0 / 3.0 + 0.01), {30, 40, 0});
  expect_near(m.position_at(1e6), {30, 40, 0});
  expect_near(m.velocity_at(1e6), {0, 0, 0});
}

TEST(ObstacleMotion, LoopsBackToItsStartAndRepeats) {
  // A 3-4-5 triangle: 30 + 40 + 50 = 120 m, 60 s a lap at 2 m/s.
  const ObstacleMotion m({0, 0, 10}, {{30, 0, 10}, {30, 40, 10}}, 2.0, true);
  expect_near(m.position_at(60.0), {0, 0, 10});
  expect_near(m.position_at(7.5), {15, 0, 10});
  expect_near(m.position_at(67.5), {15, 0, 10});
  // On the way home, along the hypotenuse: 10 s past (30, 40) is 20 m towards the start.
  expect_near(m.position_at(45.0), {18, 24, 10});
  expect_near(m.velocity_at(45.0), {-1.2, -1.6, 0});
  expect_near(m.position_at(600.0 + 45.0), {18, 24, 10}, 1e-6);
}

TEST(ObstacleMotion, PositionIsContinuousAndMovesAtItsSpeedOnRandomPaths) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> coord(-100, 100), speed(0.2, 5.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Eigen::Vector3d> waypoints;
    for (int k = 0; k < 1 + trial % 4; ++k) waypoints.emplace_back(coord(rng), coord(rng), coord(rng));
    const double v = speed(rng);
    const ObstacleMotion m({coord(rng), coord(rng), coord(rng)}, waypoints, v, trial % 2 == 0);
    Eigen::Vector3d previous = m.position_at(0.0);
    for (double t = 0.05; t < 300.0; t += 0.05) {
      const Eigen::Vector3d p = m.position_at(t);
      // Straight legs at constant speed: never further than speed x dt between samples.
      ASSERT_LE((p - previous).norm(), v * 0.05 + 1e-9) << "trial " << trial << " t " << t;
      previous = p;
    }
  }
}

TEST(MovingShape, DistanceToSphereAndBoxSurfaces) {
  const MovingShape sphere = MovingShape::sphere(5.0);
  EXPECT_NEAR(sphere.distance({10, 0, 0}, {0, 0, 0}), 5.0, 1e-12);
  EXPECT_EQ(sphere.distance({1, 0, 0}, {0, 0, 0}), 0.0);
  const MovingShape box = MovingShape::box({2, 3, 4});
  EXPECT_NEAR(box.distance({5, 0, 0}, {0, 0, 0}), 3.0, 1e-12);
  EXPECT_NEAR(box.distance({5, 7, 0}, {0, 0, 0}), 5.0, 1e-12);  // (3, 4) off the corner edge
  EXPECT_EQ(box.distance({1, 1, 1}, {0, 0, 0}), 0.0);
}

}  // namespace
}  // namespace slalom::planning
