#include "slalom/scene/course_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace slalom::scene {
namespace {

Course open_course() {
  Course c;
  c.world = {{0, 0, 0}, {660, 660, 300}};
  c.start = {{40, 40, 60}, 0, 0};
  c.gates = {{"G1", {300, 40, 60}, 0, 0, 8}, {"G2", {600, 300, 80}, 90, 0, 8}};
  return c;
}

bool mentions(const std::vector<Problem>& problems, ItemRef item, const std::string& text) {
  return std::any_of(problems.begin(), problems.end(), [&](const Problem& p) {
    return p.item == item && p.message.find(text) != std::string::npos;
  });
}

const ItemRef kG1{ItemRef::Kind::gate, 0};
const ItemRef kG2{ItemRef::Kind::gate, 1};

TEST(CourseChecks, AFlyableCourseHasNoProblems) { EXPECT_TRUE(live_problems(open_course()).empty()); }

TEST(CourseChecks, LiveProblemsIncludeValidationAndHoopsNearObstacles) {
  Course c = open_course();
  c.obstacles = {{BoxShape{{280, 20, 0}, {320, 60, 100}}, true}, {SphereShape{{600, 305, 80}, 2}, false}};
  c.gates.push_back({"G3", {700, 300, 80}, 0, 0, 8});
  const auto problems = live_problems(c);
  EXPECT_TRUE(mentions(problems, kG1, "inside known obstacle obstacles[0]"));  // validate()
  EXPECT_TRUE(mentions(problems, kG2, "is only 3.0 m from unknown obstacle obstacles[1]"));
  EXPECT_TRUE(mentions(problems, ItemRef{ItemRef::Kind::gate, 2}, "outside the world"));
}

TEST(CourseChecks, HoopReachingOutOfTheWorldIsAWarning) {
  Course c = open_course();
  c.gates[0].position.z() = 4;  // a vertical disc of radius 8 at 4 m height reaches below the ground
  const auto problems = check_flyability(c);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(mentions(problems, kG1, "reaches outside the world"));
  EXPECT_EQ(problems.front().severity, Problem::Severity::warning);
  EXPECT_EQ(problems.front().field, "gates[0].radius");
}

TEST(CourseChecks, ConsecutiveGatesTooCloseToClimbBetweenSayWhyWithTheDubinsDistance) {
  Course c = open_course();
  c.gates[1] = Gate{"G2", {330, 40, 120}, 0, 0, 8};  // 30 m ahead, 60 m higher: more than 45 degrees
  const auto problems = live_problems(c);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(mentions(problems, kG2, "gate G1 -> gate G2: too close to be flown directly"));
  EXPECT_TRUE(mentions(problems, kG2, "Dubins distance 30.0 m"));
  c.gates[1].position.z() = 85;  // 25 m over 30 m: flyable
  EXPECT_TRUE(live_problems(c).empty());
}

TEST(CourseChecks, ATurnAroundGivesRoomToClimbByItsDubinsLength) {
  Course c = open_course();
  // 10 m behind G1, facing back: the U-turn (Dubins length 145.2 m with radius 20) climbs 40 m at 45 deg,
  // which the 10 m between the gates could not.
  c.gates[1] = Gate{"G2", {290, 40, 100}, 180, 0, 8};
  EXPECT_TRUE(check_flyability(c).empty());
  c.gates[1].position.z() = 210;
  const auto problems = check_flyability(c);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(mentions(problems, kG2, "150.0 m of height change, but the shortest path (Dubins distance 145.2 m"));
}

// With the F-16 the checks use its measured limits (19 m, 10 degrees at 2 m/s), not the block's 45 degrees.
TEST(CourseChecks, TheF16IsCheckedAgainstItsMeasuredClimbLimit) {
  Course c = open_course();
  c.gates[1] = Gate{"G2", {330, 40, 75}, 0, 0, 8};  // 15 m up over 30 m: 27 degrees
  EXPECT_TRUE(live_problems(c).empty());
  c.aircraft.model = "f16";
  const auto problems = live_problems(c);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(mentions(problems, kG2, "gate G1 -> gate G2: too close to be flown directly"));
  c.gates[1] = Gate{"G2", {600, 300, 80}, 90, 35, 8};  // pitched 35 degrees: 10 + 20 cannot pass it
  EXPECT_TRUE(mentions(live_problems(c), kG2, "steeper than the F-16's measured climb limit 10.0"));
  c.aircraft.model = "point-mass";
  EXPECT_TRUE(live_problems(c).empty());
}

}  // namespace
}  // namespace slalom::scene
