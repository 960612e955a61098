// `slalom plan` among moving obstacles (issue 17): crossing-traffic courses (tests/support/
// traffic_course_generator.hpp, timed on a blind flight of their gates), flown by the CLI two at a time,
// each trajectory.csv checked by the independent flight checker against every obstacle where it is at each
// sample's time, and report.json's closest approaches checked against the checker's.
#include "../support/flight_checker.hpp"
#include "../support/run_command.hpp"
#include "../support/traffic_course_generator.hpp"

#include "slalom/scene/course_flight.hpp"
#include "slalom/scene/course_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using slalom::test::TrafficCourseGenerator;

// The first 15 of the courses `slalom-bench flight --traffic` flies (50 and more; docs/benchmarks.md),
// three of them the F-16's: their blind and traffic flights take 3 s CPU each course, ten times the
// point-mass's. Under the sanitizers three point-mass courses.
#ifdef SLALOM_SANITIZED
constexpr std::uint32_t kCourses = 3;
#else
constexpr std::uint32_t kCourses = 15;
#endif

// Per process: other worktrees on the same machine run this suite too, from other generators.
fs::path traffic_root() { return fs::temp_directory_path() / ("slalom-traffic-courses-" + std::to_string(getpid())); }

fs::path traffic_dir(std::uint32_t seed) { return traffic_root() / ("seed" + std::to_string(seed)); }

struct GeneratedTraffic {
  slalom::scene::Course course;
  std::vector<TrafficCourseGenerator::Kind> kinds;
  std::vector<slalom::test::TrajectorySample> blind;  // the blind flight's trajectory.csv
};

// Seeds 1..kCourses, generated once for all tests (each is timed on a flight of its own), two at a time.
const std::vector<GeneratedTraffic>& generated() {
  static const std::vector<GeneratedTraffic> all = [] {
    std::vector<GeneratedTraffic> out(kCourses);
    std::atomic<std::uint32_t> next{0};
    std::vector<std::jthread> workers;
    for (int w = 0; w < 2; ++w)
      workers.emplace_back([&] {
        for (std::uint32_t i = next++; i < kCourses; i = next++) {
          TrafficCourseGenerator generator(i + 1);
          out[i].course = generator.make();
          out[i].kinds = generator.kinds();
          std::istringstream csv(slalom::scene::trajectory_csv(generator.blind_flight()));
          out[i].blind = slalom::test::parse_trajectory(csv, "blind trajectory.csv");
        }
      });
    workers.clear();  // joins
    return out;
  }();
  return all;
}

TEST(CliTrafficCourses, TheGeneratorCoversEveryKindOfEncounterWithValidCourses) {
  std::set<TrafficCourseGenerator::Kind> kinds;
  std::size_t f16 = 0;
  for (const GeneratedTraffic& g : generated()) {
    const auto& course = g.course;
    const auto load = slalom::scene::parse_course(slalom::scene::serialize_course(course));
    ASSERT_TRUE(load.ok()) << course.name << ": " << load.message();
    kinds.insert(g.kinds.begin(), g.kinds.end());
    f16 += course.aircraft.model == "f16" ? 1 : 0;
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
  EXPECT_EQ(f16, generated().size() / 5);  // every fifth course is the F-16's
}

TEST(CliTrafficCourses, TheTrafficIsOnCollisionCourseWithAnAircraftThatDoesNotAvoidIt) {
  // The flight of each course without its traffic (what timed it), checked by the flight checker against
  // the traffic's motion: at least 80 % of the moving obstacles would hit it.
  std::size_t movers = 0, hits = 0;
  for (const GeneratedTraffic& g : generated()) {
    auto gates_only = g.course;
    gates_only.obstacles.clear();
    const auto limits = g.course.aircraft.model == "f16" ? slalom::test::FlightLimits::f16()
                                                         : slalom::test::FlightLimits::of(g.course.aircraft);
    // The blind flight itself is valid.
    const auto clean = slalom::test::check_flight(gates_only, g.blind, limits);
    EXPECT_EQ(clean.gates_passed, g.course.gates.size()) << g.course.name;
    EXPECT_TRUE(clean.violations.empty()) << g.course.name << ": " << clean.violations.front();
    const auto check = slalom::test::check_flight(g.course, g.blind, limits);
    for (const double gap : check.closest_moving) {
      ++movers;
      hits += gap <= 0.0 ? 1 : 0;
    }
  }
  std::cout << "[ traffic  ] flown blind, " << hits << " of " << movers << " moving obstacles hit the aircraft\n";
  EXPECT_GE(static_cast<double>(hits), 0.8 * static_cast<double>(movers));
}

TEST(CliTrafficCourses, CrossingTrafficCoursesAreFlownWithoutContact) {
  std::vector<slalom::scene::Course> courses;
  for (std::uint32_t seed = 1; seed <= kCourses; ++seed) {
    courses.push_back(generated()[seed - 1].course);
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
    const std::string name = "traffic seed " + std::to_string(i + 1) + " [" + course.aircraft.model + "]";
    SCOPED_TRACE(name);
    const fs::path out = traffic_dir(static_cast<std::uint32_t>(i + 1)) / "out";
    if (!fs::exists(out / "report.json")) {
      unclean.push_back(name + ": exit " + std::to_string(runs[i].exit_code) + ", " + runs[i].output);
      continue;
    }
    const auto limits = course.aircraft.model == "f16" ? slalom::test::FlightLimits::f16()
                                                       : slalom::test::FlightLimits::of(course.aircraft);
    const auto check = slalom::test::check_flight(course, slalom::test::read_trajectory(out / "trajectory.csv"), limits);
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
    // Traffic on collision course with the blind flight was flown round: by a detour that report.json lists.
    const auto blind = slalom::test::check_flight(course, generated()[i].blind, limits);
    const bool on_collision = std::any_of(blind.closest_moving.begin(), blind.closest_moving.end(), [](double d) { return d <= 0.0; });
    if (on_collision && check.violations.empty()) {
      EXPECT_TRUE(any_detour);
    }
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
  if (!HasFailure()) fs::remove_all(traffic_root());  // kept to look at when it failed
}

}  // namespace
