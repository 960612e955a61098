#include "slalom/scene/course_flight.hpp"
#include "slalom/scene/sensed_environment.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace slalom::scene {
namespace {

Course with_movers() {
  Course c;
  c.world = {{0, 0, 0}, {600, 400, 200}};
  c.start.position = {40, 200, 60};
  c.gates.push_back({"G1", {560, 200, 60}, 0, 0, 8});
  c.obstacles.push_back({BoxShape{{100, 0, 0}, {120, 20, 40}}, true});  // fixed
  c.obstacles.push_back({SphereShape{{300, 330, 60}, 6}, false, ObstacleMotion{{{300, 50, 60}}, 1.0, false}});
  c.obstacles.push_back({BoxShape{{200, 100, 50}, {210, 104, 58}}, true, ObstacleMotion{{{205, 102, 154}}, 1.0, true}});
  return c;
}

TEST(CourseMotion, MovingObstaclesBecomeTheRuntimesTrafficByIndex) {
  const auto traffic = moving_obstacles(with_movers());
  ASSERT_EQ(traffic.size(), 2u);
  EXPECT_EQ(traffic[0].id, 1u);
  EXPECT_FALSE(traffic[0].known);
  EXPECT_EQ(traffic[0].shape.kind, planning::MovingShape::Kind::sphere);
  EXPECT_LT((traffic[0].motion.position_at(50.0) - Eigen::Vector3d(300, 280, 60)).norm(), 1e-9);
  // A box moves by its centre, half extents kept.
  EXPECT_EQ(traffic[1].id, 2u);
  EXPECT_EQ(traffic[1].shape.half_extent, Eigen::Vector3d(5, 2, 4));
  EXPECT_EQ(traffic[1].motion.position_at(0.0), Eigen::Vector3d(205, 102, 54));
}

TEST(CourseMotion, CourseAtPlacesEachMovingObstacleWhereItIsThen) {
  const Course c = with_movers();
  const Course at = course_at(c, 50.0);
  EXPECT_EQ(at.obstacles[0], c.obstacles[0]);
  EXPECT_LT((std::get<SphereShape>(at.obstacles[1].shape).center - Eigen::Vector3d(300, 280, 60)).norm(), 1e-9);
  const auto& box = std::get<BoxShape>(at.obstacles[2].shape);
  EXPECT_EQ(box.min, Eigen::Vector3d(200, 100, 100));  // 50 m up
  EXPECT_EQ(box.max, Eigen::Vector3d(210, 104, 108));
  // The loop brings it back after 200 s.
  EXPECT_EQ(std::get<BoxShape>(course_at(c, 200.0).obstacles[2].shape), std::get<BoxShape>(c.obstacles[2].shape));
}

TEST(CourseMotion, TheReportListsEachMovingObstaclesClosestApproach) {
  // The sphere crosses the straight leg at x = 300 at t = 130 s, when the aircraft gets there.
  Course c = with_movers();
  c.obstacles.erase(c.obstacles.begin() + 2);
  const CourseFlight flight = fly_course(c, ".");
  ASSERT_EQ(flight.result.status, planning::runtime::FlightStatus::ok) << flight.result.reason;
  const auto report = nlohmann::json::parse(flight_report_json(c, flight, {}));
  const auto& movers = report.at("moving_obstacles");
  ASSERT_EQ(movers.size(), 1u);
  EXPECT_EQ(movers[0].at("obstacle"), 1);
  EXPECT_GT(movers[0].at("closest_m").get<double>(), 0.0);
  EXPECT_LT(movers[0].at("closest_m").get<double>(), 30.0);
  EXPECT_GT(movers[0].at("closest_t").get<double>(), 90.0);
  EXPECT_TRUE(movers[0].at("detoured").get<bool>());
  EXPECT_GE(movers[0].at("detours").get<int>(), 1);
}

}  // namespace
}  // namespace slalom::scene
