#include "../support/city_generator.hpp"

#include "slalom/scene/environment.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace slalom::scene {
namespace {

double plan_distance(const BoxShape& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d lo = b.min.head<2>(), hi = b.max.head<2>();
  return (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
}

TEST(CityGenerator, BuildingsAndGatesMeetTheSpecOnFreshSeeds) {
  for (std::uint32_t seed : {1u, 2u, 77u, 4096u}) {
    SCOPED_TRACE(seed);
    const Course c = test::CityGenerator(seed).make();
    ASSERT_EQ(c.obstacles.size(), 2000u);
    ASSERT_EQ(c.gates.size(), 10u);
    EXPECT_EQ(c.world.max, Eigen::Vector3d(5000, 5000, 300));
    double tallest = 0, widest = 0, narrowest = 1e9;
    for (const Obstacle& o : c.obstacles) {
      const BoxShape& b = std::get<BoxShape>(o.shape);
      const Eigen::Vector3d size = b.max - b.min;
      ASSERT_TRUE(c.world.contains(b.min) && c.world.contains(b.max));
      ASSERT_GE(size.head<2>().minCoeff(), 10.0);
      ASSERT_LE(size.head<2>().maxCoeff(), 60.0);
      ASSERT_GE(size.z(), 10.0);
      ASSERT_LE(size.z(), 150.0);
      tallest = std::max(tallest, size.z());
      widest = std::max(widest, size.head<2>().maxCoeff());
      narrowest = std::min(narrowest, size.head<2>().minCoeff());
    }
    // The draws span the ranges, not one corner of them.
    EXPECT_GT(tallest, 140.0);
    EXPECT_GT(widest, 57.0);
    EXPECT_LT(narrowest, 13.0);
    Eigen::Vector3d previous = c.start.position;
    for (const Gate& g : c.gates) {
      const double d = (g.position - previous).head<2>().norm();
      EXPECT_GE(d, 250.0);
      EXPECT_LE(d, 900.0);
      EXPECT_GE(g.position.z(), 30.0);
      EXPECT_LE(g.position.z(), 120.0);
      // The gate's axis, 60 m either side, runs down a street clear of every building by 15 m.
      const Eigen::Vector2d axis = direction_from_deg(g.yaw_deg, 0.0).head<2>();
      for (double s = -60; s <= 60; s += 5)
        for (const Obstacle& o : c.obstacles)
          ASSERT_GE(plan_distance(std::get<BoxShape>(o.shape), g.position.head<2>() + s * axis), 15.0 - 1e-9) << g.id;
      previous = g.position;
    }
    EXPECT_EQ(test::CityGenerator(seed).make(), c);  // deterministic
  }
}

TEST(CityGenerator, TheCitysMapCostsItsBuildingsNotItsVolume) {
  // 7.5e9 voxels of world at 1 m (937 MB as bare occupancy bits); the map holds the buildings and their
  // shells only.
  test::CitySpec spec;
  spec.buildings = 50;
  const Course c = test::CityGenerator(5, spec).make();
  const EnvironmentSettings settings{1.0, 6.0};
  const Environment env(c, {}, settings);
  const BoxShape& b = std::get<BoxShape>(c.obstacles.front().shape);
  EXPECT_FALSE(env.point_free(0.5 * (b.min + b.max)));
  EXPECT_TRUE(env.point_free(Eigen::Vector3d(b.min.x() - 1.5, b.min.y() + 1, 5)));
  // 4.5 m from the box: its voxels reach up to a metre nearer, and the bound is within a voxel diagonal.
  const double c4 = env.clearance(Eigen::Vector3d(b.min.x() - 4.5, 0.5 * (b.min.y() + b.max.y()), 5), 10.0);
  EXPECT_LE(c4, 4.5);
  EXPECT_GE(c4, 3.5 - std::sqrt(3.0));
  const MapFootprint used = env.footprint();
  EXPECT_LT(used.bytes, 100'000'000u);
  // The estimate validation uses bounds what the build allocates, from the obstacles alone.
  const MapFootprint estimate = estimate_map_footprint(c, settings);
  EXPECT_GE(estimate.bytes, used.bytes);
  EXPECT_GE(estimate.blocks, used.blocks);
  EXPECT_LT(estimate.bytes, 4 * used.bytes);  // and is not wildly loose
}

}  // namespace
}  // namespace slalom::scene
