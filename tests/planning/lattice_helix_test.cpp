#include "slalom/planning/lattice_helix.hpp"

#include "slalom/planning/lattice_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace slalom::planning {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// The helix flies at the aircraft's limits and no tighter: plan-view radius >= Rh,min, climb angle
// mu_max, a whole number of layers, back over the start with the start's heading; its cost is its length.
TEST(LatticeHelix, FliesAtMuMaxNoTighterThanTheTurnRadius) {
  for (const double climb_deg : {10.0, 25.0, 45.0})
    for (const double radius : {19.0, 20.0})
      for (const VerticalPolicy policy : {VerticalPolicy::successive, VerticalPolicy::alternating}) {
        const AircraftLimits limits{.speed = 2, .min_turn_radius = radius, .min_vertical_turn_radius = 20,
                                    .max_climb = climb_deg * kDeg};
        const Eigen::Vector3d cell = lattice_cell_size(limits, policy);
        const LatticeHelix helix = lattice_helix(policy, cell);
        ASSERT_TRUE(helix.enabled());
        EXPECT_EQ(helix.min_layers, policy == VerticalPolicy::successive ? 10 : 5);
        EXPECT_GE(helix.radius(helix.min_layers), radius);
        EXPECT_LT(helix.radius(helix.min_layers), 1.07 * radius);
        for (int n = helix.min_layers; n <= helix.max_layers(); ++n) {
          const double climb = n * cell.z();
          EXPECT_NEAR(std::atan2(climb, 2 * std::numbers::pi * helix.radius(n)), limits.max_climb, 1e-9);
          EXPECT_NEAR(helix.length(n), climb / std::sin(limits.max_climb), 1e-9);
        }
        const int layers = helix.max_layers();
        const double climb = layers * cell.z();

        for (const Direction26 parent : {Direction26(1, 0, 0), Direction26(-1, 1, 0), Direction26(0, -1, 1)})
          for (const HelixSide side : {HelixSide::left, HelixSide::right}) {
            const Eigen::Vector3d start(100, 50, 30);
            const auto points = helix_points(helix, layers, start, parent, 1, side, cell.z());
            ASSERT_EQ(points.size(), std::size_t{kHelixSegments});
            EXPECT_LT((points.back() - start - Eigen::Vector3d(0, 0, climb)).norm(), 1e-12);
            // The first chord leaves along the parent's heading (half a chord's angle off) to the stated side.
            const Eigen::Vector2d heading = Eigen::Vector2d(parent.dx(), parent.dy()).normalized();
            const Eigen::Vector2d first = (points.front() - start).head<2>().normalized();
            EXPECT_NEAR(std::acos(std::clamp(first.dot(heading), -1.0, 1.0)), std::numbers::pi / kHelixSegments, 1e-9);
            const double cross = heading.x() * first.y() - heading.y() * first.x();
            EXPECT_EQ(cross > 0, side == HelixSide::left);
            // Every point is on the circle; the polyline is the helix's length less its chord shortfall.
            double length = 0;
            Eigen::Vector3d from = start;
            Eigen::Vector2d centre = Eigen::Vector2d::Zero();
            for (const auto& p : points) {
              length += (p - from).norm();
              from = p;
              centre += p.head<2>() / kHelixSegments;
            }
            for (const auto& p : points) EXPECT_NEAR((p.head<2>() - centre).norm(), helix.radius(layers), 1e-9);
            EXPECT_LT(length, helix.length(layers));
            EXPECT_GT(length, 0.99 * helix.length(layers));
          }
      }
  EXPECT_FALSE(lattice_helix(VerticalPolicy::looping, {13, 13, 13}).enabled());
}

// The helix obeys the policy's vertical rule like a move with its sign would.
TEST(LatticeHelix, FollowsThePolicysVerticalRule) {
  const Direction26 level(1, 0, 0), up(1, 1, 1), down(0, 1, -1), vertical(0, 0, 1);
  EXPECT_TRUE(helix_allowed(level, 1, VerticalPolicy::successive));
  EXPECT_TRUE(helix_allowed(level, -1, VerticalPolicy::successive));
  EXPECT_TRUE(helix_allowed(up, 1, VerticalPolicy::successive));
  EXPECT_FALSE(helix_allowed(up, -1, VerticalPolicy::successive));
  EXPECT_FALSE(helix_allowed(down, 1, VerticalPolicy::successive));
  EXPECT_TRUE(helix_allowed(level, 1, VerticalPolicy::alternating));
  EXPECT_FALSE(helix_allowed(up, 1, VerticalPolicy::alternating));
  EXPECT_FALSE(helix_allowed(vertical, 1, VerticalPolicy::successive));
  EXPECT_FALSE(helix_allowed(level, 1, VerticalPolicy::looping));
  EXPECT_EQ(helix_arrival(down, -1), Direction26(0, 1, -1));
  EXPECT_EQ(helix_arrival(level, 1), Direction26(1, 0, 1));
}

}  // namespace
}  // namespace slalom::planning
