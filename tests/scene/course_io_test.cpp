#include "course_error_cases.hpp"

#include "slalom/scene/course_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

namespace slalom::scene {
namespace {

namespace fs = std::filesystem;

bool names(const CourseLoad& load, const std::string& field, const std::string& fragment) {
  return std::any_of(load.problems.begin(), load.problems.end(), [&](const Problem& p) {
    return p.severity == Problem::Severity::error && p.field == field && p.message.find(fragment) != std::string::npos;
  });
}

// A course using every field, with coordinates that have no short decimal form.
Course random_course(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto point = [&](double lo, double hi) {
    return Eigen::Vector3d(lo + (hi - lo) * u(rng), lo + (hi - lo) * u(rng), lo + (hi - lo) * u(rng));
  };
  Course c;
  c.name = "random \"quoted\" \u00e9 course";
  c.world = {Eigen::Vector3d(-10.5, -3.25, 0.0), Eigen::Vector3d(500.0 + u(rng), 400.0 + u(rng), 200.0 + u(rng))};
  c.aircraft = {"f16", 1.0 + u(rng), 10.0 + u(rng), 15.0 + u(rng), 20.0 + 40.0 * u(rng), 50.0 * u(rng)};
  c.start = {point(20, 60), 360.0 * u(rng) - 180.0, 10.0 * u(rng)};
  c.align_tolerance_deg = 5.0 + 30.0 * u(rng);
  for (int i = 0; i < 4; ++i) c.gates.push_back({"gate " + std::to_string(i), point(100, 190), 360.0 * u(rng), 20.0 * u(rng) - 10.0, 1.0 + 10.0 * u(rng)});
  c.obstacles.push_back({BoxShape{point(300, 310), point(320, 330)}, true});
  c.obstacles.push_back({SphereShape{point(300, 330), 1e-3 + u(rng)}, false});
  c.obstacles.push_back({SphereShape{point(300, 330), 1.0 + u(rng)}, false,
                         ObstacleMotion{{point(0, 190), point(0, 150)}, 0.5 + u(rng), u(rng) < 0.5}});
  c.obstacles.push_back({BoxShape{point(300, 310), point(320, 330)}, true, ObstacleMotion{{point(10, 150)}, 2.0 * u(rng) + 0.1, true}});
  c.obstacles.push_back({MeshShape{"meshes/tower.obj", point(-5, 5), point(-90, 90), 0.1 + u(rng)}, true});
  c.obstacles.push_back({MeshShape{"../shared/bridge.glb", Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 33.3), 1.0}, false});
  c.octomap = OctomapRef{"maps/site.bt"};
  c.home = GeoHome{40.0 + u(rng), -80.0 + u(rng), 300.0 * u(rng)};
  return c;
}

TEST(CourseIo, RoundTripIsExactForVariedCourses) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    Course c = random_course(rng);
    if (trial % 3 == 1) c.home.reset();
    if (trial % 3 == 2) {
      c.octomap.reset();
      c.obstacles.clear();
    }
    const std::string text = serialize_course(c);
    const CourseLoad load = parse_course(text);
    ASSERT_TRUE(load.ok()) << load.message() << text;
    EXPECT_EQ(*load.course, c) << text;
    EXPECT_TRUE(load.problems.empty()) << load.message();
    EXPECT_EQ(serialize_course(*load.course), text);
  }
}

TEST(CourseIo, AMotionIsReadAsTheDocsWriteItAndAFileWithoutOneIsUnchanged) {
  auto j = test::valid_course_json();
  const CourseLoad fixed = parse_course(j.dump());
  ASSERT_TRUE(fixed.ok()) << fixed.message();
  for (const Obstacle& o : fixed.course->obstacles) EXPECT_FALSE(o.motion.has_value());
  EXPECT_EQ(serialize_course(*fixed.course).find("motion"), std::string::npos);  // v1 files stay as they were

  j["obstacles"][1] = nlohmann::ordered_json::parse(R"({ "type": "sphere", "center": [300, 200, 80], "radius": 6, "known": false,
      "motion": { "waypoints": [[300, 400, 80], [150, 400, 120]], "speed": 1.5, "loop": true } })");
  const CourseLoad load = parse_course(j.dump());
  ASSERT_TRUE(load.ok()) << load.message();
  EXPECT_TRUE(load.problems.empty()) << load.message();
  const auto& motion = load.course->obstacles[1].motion;
  ASSERT_TRUE(motion.has_value());
  EXPECT_EQ(motion->waypoints, (std::vector<Eigen::Vector3d>{{300, 400, 80}, {150, 400, 120}}));
  EXPECT_EQ(motion->speed, 1.5);
  EXPECT_TRUE(motion->loop);
  // A moving obstacle that starts on a gate does not make the gate invalid: it moves on.
  j["obstacles"][1]["center"] = {300, 100, 60};
  EXPECT_TRUE(parse_course(j.dump()).ok());
}

TEST(CourseIo, SaveThenLoadFromFile) {
  const fs::path dir = fs::path(testing::TempDir()) / ("course_io_save-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::mt19937 rng(11);
  const Course c = random_course(rng);
  const fs::path path = dir / "c.course.json";
  save_course(c, path);
  Course changed = c;
  changed.name = "overwritten";
  save_course(changed, path);  // replaces the existing file
  const CourseLoad load = load_course(path);
  ASSERT_TRUE(load.ok()) << load.message();
  EXPECT_EQ(*load.course, changed);
  // Nothing but the course is left behind: the temporary file was renamed.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(CourseIo, SaveIntoMissingFolderNamesTheFile) {
  const fs::path path = fs::path(testing::TempDir()) / "no" / "such" / "folder" / "c.course.json";
  try {
    save_course(Course{}, path);
    FAIL() << "expected CourseSaveError";
  } catch (const CourseSaveError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(CourseIo, ShippedCoursesLoadAndRoundTrip) {
  for (const char* name : {"default", "two-gates", "ten-gates"}) {
    const fs::path path = fs::path(SLALOM_SOURCE_DIR) / "assets/courses" / (std::string(name) + ".course.json");
    const CourseLoad load = load_course(path);
    ASSERT_TRUE(load.ok()) << load.message();
    EXPECT_TRUE(load.problems.empty()) << load.message();
    EXPECT_EQ(parse_course(serialize_course(*load.course)).course, load.course) << name;
  }
}

TEST(CourseIo, DefaultCourseIsInTheSpiritOfThePaper) {
  const CourseLoad load = load_course(fs::path(SLALOM_SOURCE_DIR) / "assets/courses/default.course.json");
  ASSERT_TRUE(load.ok()) << load.message();
  const Course& c = *load.course;
  EXPECT_GE(c.gates.size(), 5u);
  EXPECT_EQ(c.aircraft, AircraftSpec{});  // the paper's airframe
  std::vector<double> heights, yaws;
  bool pitched = false;
  for (const Gate& g : c.gates) {
    heights.push_back(g.position.z());
    yaws.push_back(g.yaw_deg);
    pitched = pitched || std::abs(g.pitch_deg) >= 10.0;
  }
  EXPECT_TRUE(pitched);
  std::sort(heights.begin(), heights.end());
  std::sort(yaws.begin(), yaws.end());
  EXPECT_GE(std::unique(heights.begin(), heights.end()) - heights.begin(), 4);
  EXPECT_GE(std::unique(yaws.begin(), yaws.end()) - yaws.begin(), 5);
  int known_boxes = 0, unknown_spheres = 0;
  for (const Obstacle& o : c.obstacles) {
    known_boxes += o.known && std::holds_alternative<BoxShape>(o.shape);
    unknown_spheres += !o.known && std::holds_alternative<SphereShape>(o.shape);
  }
  EXPECT_GE(known_boxes, 2);
  EXPECT_EQ(unknown_spheres, 2);
  // Gates far enough apart for the 13.3 m lattice and 20 m turns.
  for (std::size_t i = 1; i < c.gates.size(); ++i)
    EXPECT_GE((c.gates[i].position - c.gates[i - 1].position).norm(), 80.0) << c.gates[i].id;
}

TEST(CourseIo, DefaultsOfOptionalFields) {
  const CourseLoad load = parse_course(R"({"format": "slalom-course", "version": 1,
      "world": {"min": [0, 0, 0], "max": [100, 100, 100]}, "start": {"position": [10, 10, 10]},
      "gates": [{"position": [50, 50, 50]}], "obstacles": [{"type": "sphere", "center": [80, 80, 80], "radius": 5}]})");
  ASSERT_TRUE(load.ok()) << load.message();
  const Course& c = *load.course;
  EXPECT_EQ(c.aircraft, AircraftSpec{});
  EXPECT_EQ(c.align_tolerance_deg, 20.0);
  EXPECT_EQ(c.start.yaw_deg, 0.0);
  EXPECT_EQ(c.gates[0].id, "G1");
  EXPECT_EQ(c.gates[0].radius, 8.0);
  EXPECT_TRUE(c.obstacles[0].known);
  EXPECT_FALSE(c.home.has_value());
  EXPECT_FALSE(c.octomap.has_value());
}

TEST(CourseIo, EveryErrorCaseNamesItsField) {
  for (const auto& error_case : test::course_error_cases()) {
    auto json = test::valid_course_json();
    error_case.edit(json);
    const CourseLoad load = parse_course(json.dump(2), "broken.course.json");
    EXPECT_FALSE(load.ok()) << error_case.name;
    EXPECT_TRUE(names(load, error_case.field, error_case.message))
        << error_case.name << ": expected " << error_case.field << ": ..." << error_case.message << "...\ngot:\n" << load.message();
    EXPECT_NE(load.message().find("broken.course.json: "), std::string::npos) << error_case.name;
  }
}

TEST(CourseIo, TheBaseOfTheErrorCasesIsValid) {
  const CourseLoad load = parse_course(test::valid_course_json().dump());
  EXPECT_TRUE(load.ok()) << load.message();
}

TEST(CourseIo, MessageFormatMatchesTheDocs) {
  auto json = test::valid_course_json();
  json["gates"][1]["position"] = {700, 10, 50};
  EXPECT_EQ(parse_course(json.dump(), "course.json").message(),
            "course.json: gates[1].position: (700, 10, 50) is outside the world (max x 660)\n");
}

TEST(CourseIo, SyntaxErrorGivesLineAndColumn) {
  const CourseLoad load = parse_course("{\n  \"format\": \"slalom-course\",\n  \"version\": 1,,\n}", "bad.json");
  ASSERT_FALSE(load.ok());
  ASSERT_EQ(load.problems.size(), 1u);
  EXPECT_EQ(load.problems[0].field, "");
  EXPECT_EQ(load.problems[0].message.rfind("line 3, column 16: JSON syntax error", 0), 0u) << load.message();

  const CourseLoad truncated = parse_course("{\"format\": \"slalom-course\"", "cut.json");
  ASSERT_FALSE(truncated.ok());
  EXPECT_NE(truncated.message().find("cut.json: line 1, column 27"), std::string::npos) << truncated.message();
}

TEST(CourseIo, NotAnObject) {
  const CourseLoad load = parse_course("[1, 2]", "a.json");
  EXPECT_FALSE(load.ok());
  EXPECT_NE(load.message().find("expected a course (a JSON object), got an array"), std::string::npos);
}

TEST(CourseIo, UnknownFieldsAreWarningsOnly) {
  auto json = test::valid_course_json();
  json["gates"][0]["raduis"] = 3;
  json["colour"] = "red";
  const CourseLoad load = parse_course(json.dump());
  ASSERT_TRUE(load.ok()) << load.message();
  ASSERT_EQ(load.problems.size(), 2u);
  EXPECT_EQ(load.problems[0].severity, Problem::Severity::warning);
  EXPECT_EQ(load.problems[0].field, "gates[0].raduis");
  EXPECT_EQ(load.problems[1].field, "colour");
}

TEST(CourseIo, MissingFileNamesTheFile) {
  const CourseLoad load = load_course("/nonexistent/x.course.json");
  EXPECT_FALSE(load.ok());
  EXPECT_EQ(load.message(), "/nonexistent/x.course.json: file not found\n");
}

TEST(CourseIo, CollectsSeveralProblemsAtOnce) {
  auto json = test::valid_course_json();
  json["gates"][0]["radius"] = "big";
  json["start"]["yaw_deg"] = nullptr;
  const CourseLoad load = parse_course(json.dump());
  EXPECT_TRUE(names(load, "gates[0].radius", "got a string"));
  EXPECT_TRUE(names(load, "start.yaw_deg", "got null"));
}

}  // namespace
}  // namespace slalom::scene
