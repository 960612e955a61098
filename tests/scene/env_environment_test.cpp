#include "slalom/scene/environment.hpp"
#include "slalom/scene/mesh_import.hpp"
#include "slalom/scene/octomap_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace slalom::scene {
namespace {

const std::filesystem::path kAssets = std::filesystem::path(SLALOM_SOURCE_DIR) / "assets";

Obstacle box(Eigen::Vector3d min, Eigen::Vector3d max, bool known = true) { return {BoxShape{min, max}, known}; }
Obstacle sphere(Eigen::Vector3d c, double r, bool known = true) { return {SphereShape{c, r}, known}; }

Course small_course() {
  Course c;
  c.world = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(60, 40, 30)};
  c.obstacles = {box({10, 5, 0}, {18.5, 20, 12}), sphere({40, 20, 15}, 6.3), box({25, 30, 3}, {35, 33, 25}, false),
                 sphere({50, 8, 8}, 4, false)};
  MeshShape tower;
  tower.file = "meshes/tower.obj";
  tower.translate = {45, 32, 0};
  tower.scale = 0.3;
  c.obstacles.push_back({tower, true});
  return c;
}

double cube_distance(const Eigen::Vector3d& p, const Voxel& v) {
  const Eigen::Vector3d h = Eigen::Vector3d::Constant(0.5 * v.size);
  return (p.cwiseMax(v.centre - h).cwiseMin(v.centre + h) - p).norm();
}

// The true clearance of the voxel map, by brute force over the given voxels.
double brute_clearance(const WorldBounds& w, const std::vector<Voxel>& voxels, const Eigen::Vector3d& p) {
  double best = std::min((p - w.min).minCoeff(), (w.max - p).minCoeff());
  for (const Voxel& v : voxels) best = std::min(best, cube_distance(p, v));
  return best;
}
double brute_clearance(const Environment& env, const Eigen::Vector3d& p) {
  return brute_clearance(env.world(), env.voxels(), p);
}

Eigen::Vector3d random_point(std::mt19937& rng, const WorldBounds& w) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return w.min + (w.max - w.min).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
}

void expect_clearance_matches_brute_force(const Environment& env, int samples, unsigned seed) {
  std::mt19937 rng(seed);
  const double slack = std::sqrt(3.0) * env.resolution() + 1e-9;
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector3d p = random_point(rng, env.world());
    const double truth = std::min(brute_clearance(env, p), env.clearance_cap());
    const double c = env.clearance(p, std::numeric_limits<double>::infinity());
    ASSERT_LE(c, truth + 1e-9) << p.transpose();  // never claims more room than there is
    ASSERT_GE(c, truth - slack) << p.transpose();
    if (!env.point_free(p)) {
      ASSERT_EQ(c, 0.0);
    }
    ASSERT_LE(env.clearance(p, 0.5), 0.5);
  }
}

TEST(Environment, KnownObstaclesAreInTheMapUnknownOnesAreNot) {
  const Environment env(small_course(), kAssets);
  EXPECT_FALSE(env.point_free({12, 10, 5}));     // box
  EXPECT_FALSE(env.point_free({40, 20, 15}));    // sphere centre: interior
  EXPECT_FALSE(env.point_free({45, 32, 10}));    // tower interior
  EXPECT_TRUE(env.point_free({30, 31, 10}));     // unknown box
  EXPECT_TRUE(env.point_free({5, 5, 5}));
  EXPECT_FALSE(env.point_free({-1, 5, 5}));      // outside the world
  EXPECT_FALSE(env.point_free({18.6, 10, 5}));   // the box ends at 18.5, inside cell 18: all of it taken
  EXPECT_TRUE(env.point_free({19.1, 10, 5}));
  EXPECT_EQ(env.unsensed(), (std::vector<std::size_t>{2, 3}));
}

TEST(Environment, VoxelCountsMatchTheShapes) {
  Course c;
  c.world = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(30, 30, 30)};
  c.obstacles = {box({2, 2, 2}, {12, 12, 12})};
  EXPECT_EQ(Environment(c, {}).voxel_count(), 1000u);
  c.obstacles = {sphere({15, 15, 15}, 5)};
  // Cells meeting a ball of radius 5: its volume, 524, plus a shell.
  const std::size_t n = Environment(c, {}).voxel_count();
  EXPECT_GT(n, 524u);
  EXPECT_LT(n, 1000u);
}

TEST(Environment, SenseInsertsUnknownObstaclesWithinRangeOnce) {
  Environment env(small_course(), kAssets);
  const std::size_t before = env.voxel_count();
  EXPECT_FALSE(env.sense({5, 35, 10}, 10).changed);  // nearest part of the unknown box is 20 m away
  const SenseResult hit = env.sense({5, 35, 10}, 20.5);
  EXPECT_TRUE(hit.changed);
  EXPECT_EQ(hit.obstacles, (std::vector<std::size_t>{2}));
  EXPECT_FALSE(env.point_free({30, 31, 10}));
  EXPECT_TRUE(env.octree_occupied({30, 31, 10}));
  EXPECT_EQ(env.voxel_count(), before + 10u * 3u * 22u);
  const std::vector<Voxel> added = env.voxels(before);
  EXPECT_EQ(added.size(), 10u * 3u * 22u);
  EXPECT_NEAR(added.front().centre.x(), 25.5, 1e-9);
  EXPECT_FALSE(env.sense({5, 35, 10}, 20.5).changed);  // already in the map
  EXPECT_EQ(env.unsensed(), (std::vector<std::size_t>{3}));
  // A sphere counts from its surface.
  EXPECT_TRUE(env.sense({50, 8, 20}, 8.1).changed);
  EXPECT_TRUE(env.unsensed().empty());
}

TEST(Environment, MovingObstaclesAreInNoMapKnownOrNot) {
  Course c = small_course();
  const std::size_t voxels = Environment(c, kAssets).voxel_count();
  // The known sphere and the unknown box start moving: neither is voxelised, nor ever sensed into it.
  c.obstacles[1].motion = ObstacleMotion{{{40, 30, 15}}, 1.0, false};
  c.obstacles[2].motion = ObstacleMotion{{{30, 10, 14}}, 1.0, true};
  Environment env(c, kAssets);
  EXPECT_TRUE(env.point_free({40, 20, 15}));
  EXPECT_LT(env.voxel_count(), voxels);
  EXPECT_EQ(env.unsensed(), (std::vector<std::size_t>{3}));
  EXPECT_FALSE(env.sense({30, 31, 10}, 5).changed);
  EXPECT_TRUE(env.point_free({30, 31, 10}));
}

TEST(Environment, ClearanceIsASafeBoundWithinAVoxelDiagonalOfBruteForce) {
  Environment env(small_course(), kAssets);
  expect_clearance_matches_brute_force(env, 400, 1);
  env.sense({30, 30, 10}, 60);
  expect_clearance_matches_brute_force(env, 400, 2);
}

TEST(Environment, ClearanceAtFinerResolutionAndSmallCap) {
  const Environment env(small_course(), kAssets, EnvironmentSettings{0.5, 3.0});
  EXPECT_DOUBLE_EQ(env.clearance_cap(), 3.0);
  expect_clearance_matches_brute_force(env, 300, 3);
}

TEST(Environment, SegmentFreeNeverMissesAnObstacleVoxel) {
  Environment env(small_course(), kAssets);
  env.sense({30, 30, 10}, 60);
  std::mt19937 rng(7);
  const std::vector<Voxel> all = env.voxels();
  int blocked = 0, free = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d a = random_point(rng, env.world());
    const Eigen::Vector3d b = a + (random_point(rng, env.world()) - a) * 0.3;
    const double margin = i % 3 == 0 ? 0.0 : 1.5;
    const bool claimed = env.segment_free(a, b, margin);
    // Only voxels near the segment can matter.
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(margin + 1.0);
    const Eigen::Vector3d lo = a.cwiseMin(b) - reach, hi = a.cwiseMax(b) + reach;
    std::vector<Voxel> near;
    for (const Voxel& v : all)
      if ((v.centre.array() >= lo.array()).all() && (v.centre.array() <= hi.array()).all()) near.push_back(v);
    bool hits = false;
    const int samples = 4 + static_cast<int>((b - a).norm() / 0.02);
    for (int s = 0; s <= samples && !hits; ++s) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(s) / samples);
      hits = !env.point_free(p) || (margin > 0 && brute_clearance(env.world(), near, p) <= margin);
    }
    if (hits) {
      ASSERT_FALSE(claimed) << a.transpose() << " -> " << b.transpose() << " margin " << margin;
    }
    (claimed ? free : blocked)++;
  }
  EXPECT_GT(free, 500);  // and it is not trivially false
  EXPECT_GT(blocked, 100);
}

TEST(Environment, SegmentsInOpenSpaceAreFree) {
  const Environment env(small_course(), kAssets);
  EXPECT_TRUE(env.segment_free({3, 30, 10}, {20, 30, 10}, 0.0));
  EXPECT_TRUE(env.segment_free({3, 30, 10}, {20, 30, 10}, 2.0));
  EXPECT_FALSE(env.segment_free({3, 30, 10}, {20, 30, 10}, 3.0));   // the start is 3 m from the x = 0 face
  EXPECT_FALSE(env.segment_free({3, 10, 5}, {20, 10, 5}, 0.0));     // through the box
  EXPECT_FALSE(env.segment_free({3, 30, 10}, {20, 30, 10}, 25.0));  // margin beyond the cap
  EXPECT_FALSE(env.segment_free({3, 30, 1}, {20, 30, 1}, 2.0));     // too near the ground
}

TEST(Environment, DenseQueriesAgreeWithTheOctree) {
  Environment env(small_course(), kAssets);
  env.sense({30, 30, 10}, 60);
  std::mt19937 rng(11);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p = random_point(rng, env.world());
    ASSERT_EQ(env.point_free(p), !env.octree_occupied(p)) << p.transpose();
  }
}

TEST(Environment, SensingEqualsBuildingWithTheObstaclesKnown) {
  Environment sensed(small_course(), kAssets);
  sensed.sense({30, 30, 10}, 60);
  Course all = small_course();
  for (Obstacle& o : all.obstacles) o.known = true;
  const Environment rebuilt(all, kAssets);
  ASSERT_EQ(sensed.voxel_count(), rebuilt.voxel_count());
  std::mt19937 rng(21);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p = random_point(rng, sensed.world());
    ASSERT_EQ(sensed.point_free(p), rebuilt.point_free(p)) << p.transpose();
    ASSERT_EQ(sensed.clearance(p, 100.0), rebuilt.clearance(p, 100.0)) << p.transpose();
  }
}

TEST(Environment, AWorldOfBillionsOfVoxelsCostsOnlyItsObstacles) {
  // 4800 m x 4800 m x 400 m at 1 m: 9.2e9 voxels, refused by the dense grid. The map holds one box.
  Course c;
  c.world = {Eigen::Vector3d(-2400, -2400, 0), Eigen::Vector3d(2400, 2400, 400)};
  c.obstacles = {box({100, 100, 0}, {130, 120, 80})};
  const Environment env(c, {});
  EXPECT_FALSE(env.point_free({110, 110, 10}));
  EXPECT_TRUE(env.point_free({-2000, 2000, 300}));
  EXPECT_DOUBLE_EQ(env.clearance({-2000, 2000, 300}, 100.0), env.clearance_cap());
  EXPECT_NEAR(env.clearance({125, 110, 90}, 100.0), 10.0, std::sqrt(3.0));
  EXPECT_LT(env.footprint().bytes, 20'000'000u);  // the box and its 20 m shell, not the world
}

TEST(Environment, TheFootprintEstimateBoundsTheBuildWithItsBlockIndex) {
  // One small box in the default course's 600 m world: the dense block index (140,625 blocks, 562 KB) is
  // most of what the map costs, and validation's estimate must not leave it out.
  Course c;
  c.world = {Eigen::Vector3d::Zero(), Eigen::Vector3d(600, 600, 200)};
  c.obstacles = {box({100, 100, 0}, {104, 104, 10})};
  const Environment env(c, {});
  const MapFootprint estimate = estimate_map_footprint(c), used = env.footprint();
  EXPECT_GT(used.bytes, 562'000u);
  EXPECT_GE(estimate.bytes, used.bytes);
  EXPECT_LT(estimate.bytes, 2 * used.bytes);
}

TEST(Environment, MissingMeshNamesTheFile) {
  Course c = small_course();
  std::get<MeshShape>(c.obstacles.back().shape).file = "meshes/missing.obj";
  try {
    Environment env(c, kAssets);
    FAIL() << "no error";
  } catch (const MeshImportError& e) {
    EXPECT_NE(std::string(e.what()).find("meshes/missing.obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
}

TEST(Environment, MeshOutsideTheWorldIsAnErrorNotAnEmptyObstacle) {
  Course c = small_course();
  std::get<MeshShape>(c.obstacles.back().shape).translate = {500, 500, 0};
  EXPECT_THROW(Environment(c, kAssets), MeshImportError);
}

TEST(Environment, BadSettingsAndEmptyWorldAreRejected) {
  Course c = small_course();
  EXPECT_THROW(Environment(c, kAssets, EnvironmentSettings{0.0, 10.0}), std::invalid_argument);
  c.world.max = c.world.min;
  EXPECT_THROW(Environment(c, kAssets), std::invalid_argument);
}

}  // namespace
}  // namespace slalom::scene
