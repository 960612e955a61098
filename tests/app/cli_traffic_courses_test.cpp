// `slalom plan` among moving obstacles (issue 17): crossing-traffic courses (tests/support/
// traffic_course_generator.hpp), flown by the CLI two at a time, each trajectory.csv checked by the
// independent flight checker against every obstacle where it is at each sample's time, and report.json's
// closest approaches checked against the checker's.
#include "../support/flight_checker.hpp"
#include "../support/run_command.hpp"
#include "../support/traffic_course_generator.hpp"

#include "slalom/scene/course_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using slalom::test::TrafficCourseGenerator;

#ifdef __SANITIZE_ADDRESS__
constexpr std::uint32_t kCourses = 4;
#else
constexpr std::uint32_t kCourses = 50;
#endif

fs::path traffic_dir(std::uint32_t seed) {
  return fs::temp_directory_path() / "slalom-traffic-courses" / ("seed" + std::to_string(seed));
}

TEST(CliTrafficCourses, TheGeneratorCoversEveryKindOfEncounterWithValidCourses) {
  std::set<TrafficCourseGenerator::Kind> kinds;
  for (std::uint32_t seed = 1; seed <= kCourses; ++seed) {
    TrafficCourseGenerator generator(seed);
    const auto course = generator.make();
    const auto load = slalom::scene::parse_course(slalom::scene::serialize_course(course));
    ASSERT_TRUE(load.ok()) << "seed " << seed << ": " << load.message();
    kinds.insert(generator.kinds().begin(), generator.kinds().end());
    ASSERT_FALSE(course.obstacles.empty());
    for (const auto& o : course.obstacles) {
      ASSERT_TRUE(o.motion.has_value());
      EXPECT_GE(o.motion->speed, 0.5);
      EXPECT_LE(o.motion->speed, 2.0);
      const double r = std::get<slalom::scene::SphereShape>(o.shape).radius;
      EXPECT_GE(r, 4.0);
      EXPECT_LE(r, 10.0);
    }
  }
  EXPECT_EQ(kinds.size(), 3u);
}

TEST(CliTrafficCourses, FiftyCrossingTrafficCoursesAreFlownWithoutContact) {
  std::vector<slalom::scene::Course> courses;
  for (std::uint32_t seed = 1; seed <= kCourses; ++seed) {
    courses.push_back(TrafficCourseGenerator(seed).make());
    const fs::path dir = traffic_dir(seed);
    fs::remove_all(dir);
    fs::create_directories(dir);
    slalom::scene::save_course(courses.back(), dir / "course.json");
  }
  std::vector<std::string> commands;
  for (std::uint32_t seed = 1; seed <= kCourses; ++seed)
    commands.push_back(std::string(SLALOM_CLI) + " plan " + (traffic_dir(seed) / "course.json").string() + " --out " +
                       (traffic_dir(seed) / "out").string());
  const auto runs = slalom::test::run_commands_two_at_a_time(commands);
  std::size_t clean = 0, detoured_courses = 0, movers = 0, detoured_movers = 0;
  double closest = 1e9;
  std::vector<std::string> unclean;
  for (std::size_t i = 0; i < courses.size(); ++i) {
    const auto& course = courses[i];
    const std::string name = "traffic seed " + std::to_string(i + 1);
    SCOPED_TRACE(name);
    const fs::path out = traffic_dir(static_cast<std::uint32_t>(i + 1)) / "out";
    if (!fs::exists(out / "report.json")) {
      unclean.push_back(name + ": exit " + std::to_string(runs[i].exit_code) + ", " + runs[i].output);
      continue;
    }
    const auto check = slalom::test::check_flight(course, slalom::test::read_trajectory(out / "trajectory.csv"),
                                                  slalom::test::FlightLimits::of(course.aircraft));
    const auto report = nlohmann::json::parse(std::ifstream(out / "report.json"));
    // Every moving obstacle is in the report, its closest approach as the checker measures it.
    const auto& traffic = report.at("moving_obstacles");
    ASSERT_EQ(traffic.size(), course.obstacles.size());
    bool any_detour = false;
    for (const auto& m : traffic) {
      const auto j = m.at("obstacle").get<std::size_t>();
      ASSERT_LT(j, course.obstacles.size());
      if (check.closest_moving[j] > 0.0) {
        EXPECT_NEAR(m.at("closest_m").get<double>(), check.closest_moving[j], 0.5) << m;
      }
      EXPECT_EQ(m.at("detoured").get<bool>(), m.at("detours").get<std::size_t>() > 0);
      any_detour |= m.at("detoured").get<bool>();
      detoured_movers += m.at("detoured").get<bool>() ? 1 : 0;
      closest = std::min(closest, check.closest_moving[j]);
      ++movers;
    }
    detoured_courses += any_detour ? 1 : 0;
    const bool ok = runs[i].exit_code == 0 && check.gates_passed == course.gates.size() && check.violations.empty();
    if (ok) {
      ++clean;
    } else {
      std::string why = name + ": exit " + std::to_string(runs[i].exit_code) + ", status " +
                        report.at("status").get<std::string>() + " (" + report.at("reason").get<std::string>() + "), " +
                        std::to_string(check.gates_passed) + "/" + std::to_string(course.gates.size()) + " gates";
      for (const auto& v : check.violations) why += "; " + v;
      unclean.push_back(why);
    }
  }
  for (const auto& u : unclean) std::cout << "[ traffic  ] " << u << "\n";
  std::cout << "[ traffic  ] " << clean << " of " << courses.size() << " flown without contact and valid; "
            << detoured_movers << " of " << movers << " moving obstacles detoured, in " << detoured_courses
            << " courses; closest approach " << closest << " m\n";
  // >= 98 % without contact (issue 17), every flight otherwise valid.
  EXPECT_GE(static_cast<double>(clean), std::ceil(0.98 * static_cast<double>(courses.size())));
  // The traffic is in the way: a third of the courses or more need a detour for it (flown blind, seeds
  // 51-100 touch 14 of their 96 movers, and pass within 5 m of 40 %: docs/benchmarks.md).
  EXPECT_GE(3 * detoured_courses, courses.size());
}

}  // namespace
