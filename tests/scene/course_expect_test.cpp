// The course's optional `expect` block (course-format.md), which `slalom check` holds the flight to.
#include "course_error_cases.hpp"

#include "slalom/scene/course_flight.hpp"
#include "slalom/scene/course_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace slalom::scene {
namespace {

bool names(const CourseLoad& load, const std::string& field, const std::string& fragment) {
  return std::any_of(load.problems.begin(), load.problems.end(), [&](const Problem& p) {
    return p.severity == Problem::Severity::error && p.field == field && p.message.find(fragment) != std::string::npos;
  });
}

TEST(CourseExpect, AbsentByDefaultAndNotWritten) {
  const CourseLoad load = parse_course(test::valid_course_json().dump());
  ASSERT_TRUE(load.ok()) << load.message();
  EXPECT_TRUE(load.course->expect.empty());
  EXPECT_EQ(serialize_course(*load.course).find("expect"), std::string::npos);
}

TEST(CourseExpect, ReadWrittenAndReadBackExactly) {
  for (const auto& [replans, time] : {std::pair{std::optional<double>(3), std::optional<double>(900.25)},
                                      std::pair{std::optional<double>(0), std::optional<double>()},
                                      std::pair{std::optional<double>(), std::optional<double>(1e-3)}}) {
    auto json = test::valid_course_json();
    if (replans) json["expect"]["max_replans"] = *replans;
    if (time) json["expect"]["max_flight_time_s"] = *time;
    const CourseLoad load = parse_course(json.dump());
    ASSERT_TRUE(load.ok()) << load.message();
    EXPECT_TRUE(load.problems.empty()) << load.message();
    EXPECT_EQ(load.course->expect.max_replans, replans);
    EXPECT_EQ(load.course->expect.max_flight_time_s, time);
    const CourseLoad again = parse_course(serialize_course(*load.course));
    ASSERT_TRUE(again.ok()) << again.message();
    EXPECT_EQ(*again.course, *load.course);
  }
}

TEST(CourseExpect, BadValuesNameTheirField) {
  using J = nlohmann::ordered_json;
  const std::vector<test::CourseErrorCase> cases{
      {"not an object", [](J& j) { j["expect"] = 3; }, "expect", "expected an object"},
      {"replans a string", [](J& j) { j["expect"]["max_replans"] = "3"; }, "expect.max_replans", "expected a number"},
      {"replans negative", [](J& j) { j["expect"]["max_replans"] = -1; }, "expect.max_replans", "whole number"},
      {"replans fractional", [](J& j) { j["expect"]["max_replans"] = 2.5; }, "expect.max_replans", "whole number"},
      {"time zero", [](J& j) { j["expect"]["max_flight_time_s"] = 0; }, "expect.max_flight_time_s", "greater than 0"},
  };
  for (const auto& c : cases) {
    auto json = test::valid_course_json();
    c.edit(json);
    const CourseLoad load = parse_course(json.dump(), "x.course.json");
    EXPECT_FALSE(load.ok()) << c.name;
    EXPECT_TRUE(names(load, c.field, c.message)) << c.name << ":\n" << load.message();
  }
  auto json = test::valid_course_json();
  json["expect"]["max_gates_missed"] = 1;
  const CourseLoad load = parse_course(json.dump());
  EXPECT_TRUE(load.ok());
  ASSERT_EQ(load.problems.size(), 1u);
  EXPECT_EQ(load.problems[0].field, "expect.max_gates_missed");
}

// report.json's course_hash: the same for the same course however it is formatted, different when a
// value changes, expectations included.
TEST(CourseHash, FollowsTheCourseNotTheFile) {
  const auto json = test::valid_course_json();
  const Course a = *parse_course(json.dump(2)).course;
  const Course b = *parse_course(json.dump()).course;
  EXPECT_EQ(course_hash(a), course_hash(b));
  EXPECT_EQ(course_hash(a).size(), 16u);
  Course moved = a;
  moved.gates[1].position.z() += 1e-9;
  EXPECT_NE(course_hash(moved), course_hash(a));
  Course expecting = a;
  expecting.expect.max_replans = 2;
  EXPECT_NE(course_hash(expecting), course_hash(a));
}

}  // namespace
}  // namespace slalom::scene
