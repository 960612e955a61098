// `slalom plan` end to end, checked by a flight checker written from course-format.md alone: it reads
// only the files the CLI writes and the course, never the planner's own verdicts.
#include "../support/flight_checker.hpp"
#include "../support/run_command.hpp"

#include "slalom/scene/course_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) { return slalom::test::run_command(std::string(SLALOM_CLI) + " " + args).exit_code; }

TEST(CliPlan, DefaultCourseIsFlownAndPassesTheIndependentChecker) {
  const fs::path course_file = fs::path(SLALOM_SOURCE_DIR) / "assets/courses/default.course.json";
  const fs::path out = fs::temp_directory_path() / "slalom-cli-plan-default";
  fs::remove_all(out);
  ASSERT_EQ(run("plan " + course_file.string() + " --out " + out.string()), 0);
  const auto course = slalom::scene::load_course(course_file);
  ASSERT_TRUE(course.ok());

  const auto samples = slalom::test::read_trajectory(out / "trajectory.csv");
  ASSERT_GT(samples.size(), 10u);
  EXPECT_NEAR(samples.front().p.x(), course.course->start.position.x(), 1e-3);
  const auto check = slalom::test::check_flight(*course.course, samples, slalom::test::FlightLimits::of(course.course->aircraft));
  EXPECT_EQ(check.gates_passed, course.course->gates.size());
  for (const auto& v : check.violations) ADD_FAILURE() << v;

  std::ifstream report(out / "report.json");
  std::stringstream text;
  text << report.rdbuf();
  EXPECT_NE(text.str().find("\"status\": \"ok\""), std::string::npos);
  EXPECT_NE(text.str().find("\"revisited\""), std::string::npos);

  std::ifstream global(out / "global_path.csv");
  std::string header;
  std::getline(global, header);
  EXPECT_EQ(header, "i,j,k,dir,x,y,z");
}

TEST(CliPlan, BadInputExitsTwo) {
  const fs::path dir = fs::temp_directory_path() / "slalom-cli-plan-bad";
  fs::create_directories(dir);
  std::ofstream(dir / "broken.course.json") << "{ \"format\": \"slalom-course\", ";
  EXPECT_EQ(run("plan " + (dir / "broken.course.json").string() + " --out " + (dir / "o").string()), 2);
  EXPECT_EQ(run("plan " + (dir / "missing.course.json").string() + " --out " + (dir / "o").string()), 2);
  const std::string good = (fs::path(SLALOM_SOURCE_DIR) / "assets/courses/default.course.json").string();
  EXPECT_EQ(run("plan " + good), 2);  // no --out
  EXPECT_EQ(run("plan " + good + " --out " + (dir / "o").string() + " --vertical-policy sideways"), 2);
  EXPECT_EQ(run("plan " + good + " --out " + (dir / "o").string() + " --region 8"), 2);
}

// The F-16 is measured near the book's speeds; at 0.3 m/s (98 ft/s) it has no steady envelope, and the
// message names the field instead of the planner tripping over NaN limits.
TEST(CliPlan, AnF16TooSlowToFlyIsBadInputNamingTheSpeed) {
  const fs::path dir = fs::temp_directory_path() / "slalom-cli-plan-slow-f16";
  fs::create_directories(dir);
  auto load = slalom::scene::load_course(fs::path(SLALOM_SOURCE_DIR) / "assets/courses/default.course.json");
  ASSERT_TRUE(load.ok()) << load.message();
  load.course->aircraft.speed = 0.3;
  load.course->aircraft.model = "f16";
  slalom::scene::save_course(*load.course, dir / "slow.course.json");
  const auto result = slalom::test::run_command(std::string(SLALOM_CLI) + " plan " +
                                                (dir / "slow.course.json").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("slow.course.json: aircraft.speed: the f16 model has no steady flight envelope at 0.3 m/s"),
            std::string::npos)
      << result.output;
}

}  // namespace
