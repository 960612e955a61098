#include "slalom/scene/course_io.hpp"
#include "slalom/scene/environment.hpp"
#include "slalom/scene/octomap_io.hpp"
#include "slalom/scene/course_files.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

namespace slalom::scene {
namespace {

// The shared real map; a worktree that does not sit beside the shared folder uses the repo's copy of it.
const std::filesystem::path kGeb079 = [] {
  const std::filesystem::path shared = std::filesystem::path(SLALOM_SHARED_DATA_DIR) / "geb079.bt";
  return std::filesystem::exists(shared) ? shared : std::filesystem::path(SLALOM_SOURCE_DIR) / "assets/maps/geb079.bt";
}();

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Course map_course(const std::filesystem::path& map) {
  Course c;
  c.world = {Eigen::Vector3d(-8, -7.5, -0.3), Eigen::Vector3d(31, 7.4, 2.8)};
  c.octomap = OctomapRef{map.string()};
  return c;
}

TEST(OctomapIo, Geb079HasTheDocumentedCounts) {
  const OctomapSummary s = load_octomap_summary(kGeb079);
  EXPECT_DOUBLE_EQ(s.resolution, 0.08);
  EXPECT_EQ(s.leaves, 428144u);
  EXPECT_EQ(s.occupied_leaves, 143729u);
  EXPECT_NEAR(s.min.x(), -8.0, 0.5);
  EXPECT_NEAR(s.max.x(), 31.0, 0.5);
  // The repo's copy is the same map.
  std::istringstream copy(read_all(std::filesystem::path(SLALOM_SOURCE_DIR) / "assets/maps/geb079.bt"));
  EXPECT_EQ(read_octomap_summary(copy, "assets/maps/geb079.bt").occupied_leaves, 143729u);
}

TEST(OctomapIo, EnvironmentAtMapResolutionKeepsTheTreeAndAgreesWithSearch) {
  const Environment env(map_course(kGeb079), {}, EnvironmentSettings{0.08, 2.0});
  EXPECT_EQ(env.octree_leaf_count(), 428144u);
  EXPECT_EQ(env.octree_occupied_leaf_count(), 143729u);
  std::mt19937 rng(79);
  std::uniform_real_distribution<double> x(-8, 31), y(-7.5, 7.4), z(-0.3, 2.8);
  int occupied = 0;
  for (int i = 0; i < 200000; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    const bool in_tree = env.octree_occupied(p);
    ASSERT_EQ(env.point_free(p), !in_tree) << p.transpose();
    occupied += in_tree;
  }
  EXPECT_GT(occupied, 1000);  // the test sees real structure
}

TEST(OctomapIo, CoarserEnvironmentCoversEveryOccupiedMapVoxel) {
  const Environment fine(map_course(kGeb079), {}, EnvironmentSettings{0.08, 2.0});
  const Environment coarse(map_course(kGeb079), {}, EnvironmentSettings{0.5, 4.0});
  std::mt19937 rng(80);
  std::uniform_real_distribution<double> x(-8, 31), y(-7.5, 7.4), z(-0.3, 2.8);
  for (int i = 0; i < 100000; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    if (!fine.point_free(p)) {
      ASSERT_FALSE(coarse.point_free(p)) << p.transpose();
      ASSERT_TRUE(coarse.octree_occupied(p)) << p.transpose();
    }
  }
}

TEST(OctomapIo, RelativeMapPathResolvesAgainstTheCourseFolder) {
  const Environment env(map_course("maps/geb079.bt"), std::filesystem::path(SLALOM_SOURCE_DIR) / "assets",
                        EnvironmentSettings{0.08, 1.0});
  EXPECT_EQ(env.octree_occupied_leaf_count(), 143729u);
}

// geb079 placed as the issue asks: in the 600 m default course, turned 30 degrees, on open ground.
Course default_with_geb079() {
  const CourseLoad load = load_course(std::filesystem::path(SLALOM_SOURCE_DIR) / "assets/courses/default.course.json");
  EXPECT_TRUE(load.ok()) << load.message();
  Course c = *load.course;
  c.octomap = OctomapRef{kGeb079.string(), Eigen::Vector3d(250, 300, 0.3), 30.0};
  return c;
}

TEST(OctomapIo, Geb079InTheDefaultCourseIsUsedAtItsOwnResolution) {
  const Course placed = default_with_geb079();
  const Environment env(placed, std::filesystem::path(SLALOM_SOURCE_DIR) / "assets/courses");
  EXPECT_TRUE(env.warnings().empty());
  EXPECT_DOUBLE_EQ(env.resolution(), 1.0);
  EXPECT_DOUBLE_EQ(env.finest_resolution(), 0.08);
  // The reference: the map alone at 0.08 m, where it is the tree (see above). Placed, the same points
  // moved with the map are occupied exactly where the map's 0.08 m voxels are.
  const Environment alone(map_course(kGeb079), {}, EnvironmentSettings{0.08, 2.0});
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(30.0 * 3.14159265358979323846 / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::mt19937 rng(81);
  std::uniform_real_distribution<double> x(-8, 31), y(-7.5, 7.4), z(-0.3, 2.8);
  int occupied = 0;
  for (int i = 0; i < 200000; ++i) {
    const Eigen::Vector3d q(x(rng), y(rng), z(rng));
    const Eigen::Vector3d p = turn * q + placed.octomap->translate;
    const bool free = alone.point_free(q);
    ASSERT_EQ(env.point_free(p), free) << q.transpose();
    occupied += !free;
    if (!free) {
      ASSERT_EQ(env.clearance(p, 10.0), 0.0);
    }
  }
  EXPECT_GT(occupied, 1000);
  // Clearance near the walls at the map's resolution: never more than the true distance to the placed
  // voxels, and within a fine voxel's diagonal of it under the fine layer's cap.
  // The placed voxels are turned cubes: measure in the map's frame.
  std::vector<Eigen::Vector3d> fine;
  for (const Voxel& v : env.voxels())
    if (v.size < 0.1) fine.push_back(turn.transpose() * (v.centre - placed.octomap->translate));
  ASSERT_EQ(fine.size(), alone.voxel_count());
  const Eigen::Vector3d h = Eigen::Vector3d::Constant(0.04);
  int near = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d local(x(rng), y(rng), z(rng) + 1.0);
    const Eigen::Vector3d p = turn * local + placed.octomap->translate;
    double truth = p.z();  // the ground is the nearest world face
    for (const Eigen::Vector3d& centre : fine)
      truth = std::min(truth, (local.cwiseMax(centre - h).cwiseMin(centre + h) - local).norm());
    const double c = env.clearance(p, 100.0);
    ASSERT_LE(c, truth + 1e-9) << p.transpose();
    if (truth < 2.5) {
      ASSERT_GE(c, truth - std::sqrt(3.0) * 0.08 - 1e-9) << p.transpose();
      ++near;
    }
  }
  EXPECT_GT(near, 50);
}

TEST(OctomapIo, AMapBiggerThanTheWorldIsClippedWithAWarning) {
  Course c = map_course(kGeb079);
  c.world.min.x() = 0.0;  // the map reaches 8 m further west
  const Environment clipped(c, {}, EnvironmentSettings{0.08, 1.0});
  ASSERT_EQ(clipped.warnings().size(), 1u);
  const std::string& w = clipped.warnings().front();
  EXPECT_NE(w.find(kGeb079.string()), std::string::npos) << w;
  EXPECT_NE(w.find("outside the world"), std::string::npos) << w;
  EXPECT_NE(w.find("of 143729 occupied leaves"), std::string::npos) << w;
  const Environment whole(map_course(kGeb079), {}, EnvironmentSettings{0.08, 1.0});
  EXPECT_TRUE(whole.warnings().empty());
  std::mt19937 rng(82);
  std::uniform_real_distribution<double> x(0.5, 31), y(-7.5, 7.4), z(-0.3, 2.8);
  for (int i = 0; i < 50000; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    ASSERT_EQ(clipped.point_free(p), whole.point_free(p)) << p.transpose();
  }
}

TEST(OctomapIo, PlacementRoundTripsThroughTheCourseFile) {
  Course c = default_with_geb079();
  c.octomap->translate = {1.5, -2.25, 0.125};
  c.octomap->yaw_deg = -37.5;
  const CourseLoad back = parse_course(serialize_course(c));
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(*back.course->octomap, *c.octomap);
  const CourseLoad bad = parse_course(R"({"format": "slalom-course", "version": 1, "world": {"min": [0,0,0], "max": [9,9,9]},
    "start": {"position": [1,1,1]}, "gates": [], "octomap": {"file": "a.bt", "yaw_deg": "north"}})");
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("octomap.yaw_deg"), std::string::npos) << bad.message();
}

TEST(OctomapIo, MissingBrokenAndTruncatedMapsNameTheFile) {
  const auto expect_error = [](const std::function<void()>& f, const std::string& name, const std::string& reason) {
    try {
      f();
      FAIL() << name << ": no error";
    } catch (const OctomapLoadError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  expect_error([] { load_octomap_summary("/nonexistent/site.bt"); }, "/nonexistent/site.bt", "not found");
  expect_error([] { Environment(map_course("/nonexistent/site.bt"), {}); }, "/nonexistent/site.bt", "not found");
  std::istringstream garbage("this is not an octree");
  expect_error([&] { read_octomap_summary(garbage, "garbage.bt"); }, "garbage.bt", ".bt");
  const std::string bytes = read_all(kGeb079);
  std::istringstream truncated(bytes.substr(0, bytes.size() / 2));
  expect_error([&] { read_octomap_summary(truncated, "half.bt"); }, "half.bt", "truncated");
}

// The header is checked without reading the tree (check_course_files, as `validate` runs it): a header
// OctoMap's reader would refuse is refused there too, each with its reason, and by the reader; the real
// map's header passes.
TEST(OctomapIo, TheHeaderCheckRefusesWhatTheReaderWould) {
  const std::string magic = "# Octomap OcTree binary file\n";
  struct Case {
    std::string header, reason;
  };
  const std::vector<Case> cases{{"id ColorOcTree\nsize 1\nres 0.1\ndata\n", "not an OcTree"},
                                {"id OcTree\nsize 1\nres 0\ndata\n", "'res'"},
                                {"id OcTree\nsize 1\nres -2\ndata\n", "'res'"},
                                {"id OcTree\nsize 1\nres nan\ndata\n", "'res'"},
                                {"id OcTree\nsize 1\ndata\n", "'res'"},
                                {"id OcTree\nsize 1\nres 0.1\n", "ends before 'data'"},
                                {"id OcTree\n" + std::string(5000, 'x'), "too long"},
                                {std::string(100, '\n'), "no 'data' line"}};
  const std::filesystem::path file = std::filesystem::path(testing::TempDir()) / "header-check.bt";
  for (const Case& c : cases) {
    SCOPED_TRACE(c.header.substr(0, 40));
    const std::string bytes = magic + c.header + std::string(8, '\0');
    std::ofstream(file, std::ios::binary) << bytes;
    const std::vector<Problem> problems = check_course_files(map_course(file), {});
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].field, "octomap.file");
    EXPECT_NE(problems[0].message.find("malformed: "), std::string::npos) << problems[0].message;
    EXPECT_NE(problems[0].message.find(c.reason), std::string::npos) << problems[0].message;
    std::istringstream in(bytes);
    EXPECT_THROW(read_octomap_summary(in, "h.bt"), OctomapLoadError);
  }
  std::filesystem::remove(file);
  EXPECT_TRUE(check_course_files(map_course(kGeb079), {}).empty());
}

}  // namespace
}  // namespace slalom::scene
