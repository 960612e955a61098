// `slalom plan` on the stress courses of issue 12 (tests/support/stress_course_generator.hpp, the first 60
// of the 200 that `slalom-bench courses` flies), two at a time: each written as a course file, flown by the
// CLI, and its trajectory.csv checked by the independent flight checker. Any invalid flight fails.
#include "../support/flight_checker.hpp"
#include "../support/run_command.hpp"
#include "../support/stress_course_generator.hpp"

#include "slalom/scene/course_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

constexpr std::uint32_t kCourses = 60;

fs::path course_dir(std::uint32_t seed) {
  return fs::temp_directory_path() / "slalom-stress-courses" / ("seed" + std::to_string(seed));
}

TEST(CliStressCourses, SixtyStressCoursesAreFlownValidly) {
  std::vector<std::uint32_t> seeds;
  for (std::uint32_t seed = 1; seed <= kCourses; ++seed) seeds.push_back(seed);
  std::vector<slalom::scene::Course> courses;
  for (const std::uint32_t seed : seeds) {
    courses.push_back(slalom::test::StressCourseGenerator(seed).make());
    const fs::path dir = course_dir(seed);
    fs::remove_all(dir);
    fs::create_directories(dir);
    slalom::scene::save_course(courses.back(), dir / "course.json");
  }
  // The flights are deterministic; the wall-time watchdog (120 s by default) is for hangs, and on a shared
  // machine an F-16 course of 5-7 s CPU takes minutes of wall time.
  std::vector<std::string> commands;
  for (const std::uint32_t seed : seeds)
    commands.push_back(std::string(SLALOM_CLI) + " plan " + (course_dir(seed) / "course.json").string() + " --out " +
                       (course_dir(seed) / "out").string() + " --time-limit 3600");
  const auto runs = slalom::test::run_commands_two_at_a_time(commands);
  std::size_t f16 = 0;
  const std::set<std::string> approaches{"refined", "shot", "come_around", "route"};
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const auto& course = courses[i];
    SCOPED_TRACE("stress seed " + std::to_string(seeds[i]) + " [" + course.aircraft.model + "]");
    const fs::path out = course_dir(seeds[i]) / "out";
    EXPECT_EQ(runs[i].exit_code, 0) << runs[i].output;
    if (runs[i].exit_code != 0) continue;  // nothing to check, and the next seeds still are
    const auto limits = course.aircraft.model == "f16" ? slalom::test::FlightLimits::f16()
                                                       : slalom::test::FlightLimits::of(course.aircraft);
    f16 += course.aircraft.model == "f16" ? 1 : 0;
    const auto check = slalom::test::check_flight(course, slalom::test::read_trajectory(out / "trajectory.csv"), limits);
    EXPECT_EQ(check.gates_passed, course.gates.size());
    for (const auto& v : check.violations) ADD_FAILURE() << v;
    // report.json says how each gate was approached.
    const auto report = nlohmann::json::parse(std::ifstream(out / "report.json"));
    ASSERT_EQ(report.at("passages").size(), report.at("gates_passed").get<std::size_t>());
    for (const auto& p : report.at("passages")) EXPECT_TRUE(approaches.contains(p.at("approach").get<std::string>())) << p;
  }
  EXPECT_GE(f16, seeds.size() / 6);  // both models are flown
}

}  // namespace
