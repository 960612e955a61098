// `slalom plan` on generated courses (issue 4, issue 7): each is written as a course file, flown by the CLI,
// and its trajectory.csv checked by the independent flight checker.
#include "../support/course_generator.hpp"
#include "../support/flight_checker.hpp"
#include "../support/run_command.hpp"

#include "slalom/scene/course_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Flown {
  std::size_t replans = 0;
};

// Writes, flies and checks one course; the replans from report.json.
Flown fly_and_check(const slalom::scene::Course& course, const std::string& name, const std::string& model,
                    const slalom::test::FlightLimits& limits) {
  SCOPED_TRACE(name + " [" + model + "]");
  const fs::path dir = fs::temp_directory_path() / "slalom-generated-courses" / (name + "-" + model);
  fs::remove_all(dir);
  fs::create_directories(dir);
  slalom::scene::save_course(course, dir / "course.json");
  const auto run = slalom::test::run_command(std::string(SLALOM_CLI) + " plan " + (dir / "course.json").string() +
                                             " --out " + (dir / "out").string() + " --aircraft-model " + model);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const auto samples = slalom::test::read_trajectory(dir / "out" / "trajectory.csv");
  const auto check = slalom::test::check_flight(course, samples, limits);
  EXPECT_EQ(check.gates_passed, course.gates.size());
  for (const auto& v : check.violations) ADD_FAILURE() << v;
  const auto report = nlohmann::json::parse(std::ifstream(dir / "out" / "report.json"));
  return {report.at("replans").get<std::size_t>()};
}

constexpr std::uint32_t kCourses = 20;

TEST(CliGeneratedCourses, TwentyCoursesAreFlownByThePointMassModelAndPassTheChecker) {
  std::size_t replans = 0;
  for (std::uint32_t seed = 1; seed <= kCourses; ++seed) {
    const auto course = slalom::test::CourseGenerator(seed).make();
    replans += fly_and_check(course, "seed" + std::to_string(seed), "point-mass",
                             slalom::test::FlightLimits::of(course.aircraft)).replans;
  }
  EXPECT_GE(replans, 1u);
}

// The same courses and checker tolerances for the F-16, at its measured limits (Rh,min 19 m, mu_max 10 deg).
TEST(CliGeneratedCourses, TwentyCoursesAreFlownByTheF16AndPassTheChecker) {
  for (std::uint32_t seed = 1; seed <= kCourses; ++seed)
    fly_and_check(slalom::test::CourseGenerator(seed).make(), "seed" + std::to_string(seed), "f16", slalom::test::FlightLimits::f16());
}

TEST(CliGeneratedCourses, TheF16FliesTheShippedCourses) {
  for (const char* name : {"default", "two-gates", "ten-gates"}) {
    const fs::path file = fs::path(SLALOM_SOURCE_DIR) / "assets/courses" / (std::string(name) + ".course.json");
    const auto load = slalom::scene::load_course(file);
    ASSERT_TRUE(load.ok()) << load.message();
    fly_and_check(*load.course, name, "f16", slalom::test::FlightLimits::f16());
  }
}

}  // namespace
