// Issue 12 point 4: legs steeper than the F-16's 10-degree climb limit are flown by spiralling. Each
// course is written as a file, flown by `slalom plan` with the F-16, and its trajectory.csv checked by
// the independent flight checker (gates in order, climb within the measured limit, turn radius, speed).
#include "../support/flight_checker.hpp"
#include "../support/run_command.hpp"

#include "slalom/scene/course_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;
using slalom::scene::Course;
using slalom::scene::Gate;

Course steep_world(const std::string& name) {
  Course c;
  c.name = name;
  c.world = {{0, 0, 0}, {650, 650, 300}};
  c.aircraft.model = "f16";
  return c;
}

// The issue's course: the leg G1 -> G2 climbs 146 m over 295 m (26 degrees), G2 -> G3 descends 56 m
// over 250 m (13 degrees).
Course issue_course() {
  Course c = steep_world("steep climb");
  c.start.position = {60, 300, 60};
  c.gates = {Gate{.id = "G1", .position = {260, 300, 60}, .yaw_deg = 0},
             Gate{.id = "G2", .position = {555, 300, 206}, .yaw_deg = 0},
             Gate{.id = "G3", .position = {400, 500, 150}, .yaw_deg = 180}};
  return c;
}

// Fresh courses from a seed nobody tuned on: two gates 200-400 m apart in plan view at any heading, the
// second 0.25-0.5 of that distance higher or lower (14-27 degrees), yaws in 15-degree steps.
Course fresh_course(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (;;) {
    Course c = steep_world("steep " + std::to_string(seed));
    const double yaw = 2 * std::numbers::pi * u(rng), distance = 200 + 200 * u(rng);
    const double climb = (u(rng) < 0.5 ? -1 : 1) * distance * (0.25 + 0.25 * u(rng));
    const Eigen::Vector3d g1(150 + 350 * u(rng), 150 + 350 * u(rng), climb > 0 ? 50 + 30 * u(rng) : 220 + 30 * u(rng));
    const Eigen::Vector3d g2 = g1 + Eigen::Vector3d(distance * std::cos(yaw), distance * std::sin(yaw), climb);
    if ((g2.head<2>().array() < 100).any() || (g2.head<2>().array() > 550).any()) continue;
    const double yaw1 = 15.0 * std::floor(24 * u(rng)), yaw2 = 15.0 * std::floor(24 * u(rng));
    const Eigen::Vector3d back(std::cos(yaw1 * std::numbers::pi / 180), std::sin(yaw1 * std::numbers::pi / 180), 0);
    c.start.position = g1 - 80 * back;
    c.start.yaw_deg = yaw1;
    if ((c.start.position.head<2>().array() < 40).any() || (c.start.position.head<2>().array() > 610).any()) continue;
    c.gates = {Gate{.id = "G1", .position = g1, .yaw_deg = yaw1}, Gate{.id = "G2", .position = g2, .yaw_deg = yaw2}};
    return c;
  }
}

void fly_and_check(const Course& course, const std::string& name) {
  SCOPED_TRACE(name);
  const fs::path dir = fs::temp_directory_path() / "slalom-steep-f16" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  slalom::scene::save_course(course, dir / "course.json");
  const auto run = slalom::test::run_command(std::string(SLALOM_CLI) + " plan " + (dir / "course.json").string() +
                                             " --out " + (dir / "out").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto samples = slalom::test::read_trajectory(dir / "out" / "trajectory.csv");
  const auto check = slalom::test::check_flight(course, samples, slalom::test::FlightLimits::f16());
  EXPECT_EQ(check.gates_passed, course.gates.size());
  for (const auto& v : check.violations) ADD_FAILURE() << v;
  const auto report = nlohmann::json::parse(std::ifstream(dir / "out" / "report.json"));
  const auto& first = report.at("events").at(0);
  EXPECT_EQ(first.at("kind"), "global_initial");
  EXPECT_TRUE(first.at("success").get<bool>());
  // The initial plan as the runtime asked for it: expansions, not a timer (benchmarks.md has the time).
  EXPECT_LT(first.at("expanded").get<double>(), 200'000) << "the plain lattice spent 2 M here";
}

TEST(CliSteepLegF16, TheIssuesCourseSpiralsUpAndPassesTheChecker) { fly_and_check(issue_course(), "issue"); }

TEST(CliSteepLegF16, FreshSteepCoursesSpiralAndPassTheChecker) {
  for (std::uint32_t seed = 101; seed <= 104; ++seed) fly_and_check(fresh_course(seed), "seed" + std::to_string(seed));
}

}  // namespace
