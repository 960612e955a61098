#include "slalom/planning/moving_obstacle.hpp"
#include "slalom/planning/traffic_prediction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace slalom::planning {
namespace {

void expect_same_point(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-9) {
  EXPECT_LT((a - b).norm(), tol) << "got (" << a.transpose() << "), expected (" << b.transpose() << ")";
}

TEST(TrafficPrediction, PredictsAtConstantVelocityWithAGrowingMargin) {
  TrafficPrediction prediction(0.1);
  prediction.observe({7, MovingShape::sphere(4.0), {100, 0, 50}, {-2, 0, 0}, 10.0});
  ASSERT_EQ(prediction.tracks().size(), 1u);
  expect_same_point(prediction.tracks()[0].predicted_at(20.0), {80, 0, 50});
  // At (80, 10, 50) at t = 20: 10 m from the predicted centre, 6 from the surface, less 1 m of drift.
  EXPECT_NEAR(prediction.clearance({80, 10, 50}, 20.0), 5.0, 1e-12);
  EXPECT_NEAR(prediction.clearance({80, 10, 50}, 10.0), 20.0 * std::sqrt(1.25) - 4.0, 1e-9);
  EXPECT_EQ(prediction.nearest_id({0, 0, 0}, 0.0), std::optional<std::size_t>(7));
  EXPECT_TRUE(std::isinf(TrafficPrediction().clearance({0, 0, 0}, 0.0)));
}

TEST(TrafficPrediction, EachSensingCorrectsThePrediction) {
  // The obstacle turns at (50, 0, 50): the prediction made before the turn is wrong after it, and the
  // next sensing replaces it.
  const MovingObstacle o{3, MovingShape::sphere(5.0), ObstacleMotion({0, 0, 50}, {{50, 0, 50}, {50, 100, 50}}, 1.0, false)};
  TrafficPrediction prediction;
  const std::vector<MovingObstacle> world{o};
  sense_traffic(world, {0, -30, 50}, 60.0, 40.0, prediction);
  ASSERT_EQ(prediction.tracks().size(), 1u);
  expect_same_point(prediction.tracks()[0].predicted_at(60.0), {60, 0, 50});  // straight on, past the turn
  sense_traffic(world, {0, -30, 50}, 80.0, 60.0, prediction);
  expect_same_point(prediction.tracks()[0].predicted_at(60.0), {50, 10, 50});
  expect_same_point(prediction.tracks()[0].predicted_at(70.0), {50, 20, 50});
}

TEST(TrafficPrediction, SensesWithinRangeOrKnownAndDropsWhatIsNotWherePredicted) {
  const MovingShape ball = MovingShape::sphere(5.0);
  std::vector<MovingObstacle> world{
      {0, ball, ObstacleMotion({100, 0, 50}, {{100, 100, 50}}, 1.0, false), false},
      {1, ball, ObstacleMotion({500, 0, 50}, {{500, 100, 50}}, 1.0, false), true},
  };
  TrafficPrediction prediction;
  sense_traffic(world, {0, 0, 50}, 94.0, 0.0, prediction);  // 95 m to the surface of the first
  ASSERT_EQ(prediction.tracks().size(), 1u);
  EXPECT_EQ(prediction.tracks()[0].id, 1u);  // known: at any range
  sense_traffic(world, {0, 0, 50}, 96.0, 0.0, prediction);
  ASSERT_EQ(prediction.tracks().size(), 2u);
  // A wrong prediction (standing 20 m off, while the obstacle is at (100, 30), out of range): the sensor
  // sees that nothing is there, and the track is dropped.
  TrafficPrediction stale;
  stale.observe({0, ball, {20, 0, 50}, {0, 0, 0}, 0.0});
  sense_traffic(std::span(world).first(1), {0, 0, 50}, 60.0, 30.0, stale);
  EXPECT_TRUE(stale.empty());
}

}  // namespace
}  // namespace slalom::planning
