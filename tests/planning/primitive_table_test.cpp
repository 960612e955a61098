#include "slalom/planning/point_mass_model.hpp"
#include "slalom/planning/primitive_generator.hpp"
#include "slalom/planning/waypoint_guidance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>

namespace slalom::planning {
namespace {

const AircraftLimits kLimits;

const PrimitiveTable& default_table() {
  static const PrimitiveTable table = [] {
    const auto t0 = std::chrono::steady_clock::now();
    PrimitiveTable t = generate_primitives(PointMassModel(kLimits));
    std::cout << "default primitive table: " << t.primitive_count() << " primitives in " << t.entry_count()
              << " entries, generated in "
              << std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() << " ms\n";
    return t;
  }();
  return table;
}

TEST(PrimitiveTable, AboutFortyOnePrimitivesInEveryEntry) {
  const PrimitiveTable& table = default_table();
  EXPECT_EQ(table.entry_count(), 45u);
  for (int r = 0; r < table.roll_bins().count(); ++r)
    for (int q = 0; q < table.pitch_bins().count(); ++q) EXPECT_GE(table.entry(r, q).size(), 25u) << r << "," << q;
  // The paper's 41: the entries at the pitch limits keep fewer, as the pitch rate saturates there.
  EXPECT_GE(table.mean_primitives_per_entry(), 40.0);
  EXPECT_LE(table.mean_primitives_per_entry(), 42.0);
  EXPECT_EQ(table.entry(2, 4).size(), 45u);  // level, wings level: nothing saturates, nothing merges
}

TEST(PrimitiveTable, EveryPrimitiveEndsInAStateWithATableEntry) {
  const PrimitiveTable& table = default_table();
  for (int r = 0; r < table.roll_bins().count(); ++r) {
    for (int q = 0; q < table.pitch_bins().count(); ++q) {
      for (const auto& p : table.entry(r, q)) {
        EXPECT_LE(std::abs(p.end.roll), PointMassModel(kLimits).max_roll() + 1e-12);
        EXPECT_LE(std::abs(p.end.pitch), kLimits.max_climb + 1e-12);
        EXPECT_FALSE(table.at(p.end.roll, p.end.pitch).empty());
        // And the bin is the nearest centre, so the discretisation error is at most half a bin.
        const int qe = table.pitch_bins().index(p.end.pitch);
        EXPECT_LE(std::abs(table.pitch_bins().centre(qe) - p.end.pitch), 5.625 * std::numbers::pi / 180 + 1e-9);
      }
    }
  }
}

// Heading and flight-path angle of each chord of a densely sampled primitive; the turn radius between
// consecutive chords is the arc over the change of direction.
TEST(PrimitiveTable, EveryPrimitiveKeepsTheLimits) {
  PrimitiveSettings dense;
  dense.middle_points = 29;  // a point every 0.1 s
  const PrimitiveTable table = generate_primitives(PointMassModel(kLimits), dense);
  double min_h = 1e9, min_v = 1e9, max_climb = 0;
  for (int r = 0; r < table.roll_bins().count(); ++r) {
    for (int q = 0; q < table.pitch_bins().count(); ++q) {
      for (const auto& p : table.entry(r, q)) {
        ASSERT_EQ(p.middle.size(), 29u);
        std::vector<Eigen::Vector3d> pts{p.start.position};
        pts.insert(pts.end(), p.middle.begin(), p.middle.end());
        pts.push_back(p.end.position);
        for (std::size_t i = 0; i + 2 < pts.size(); ++i) {
          const Eigen::Vector3d a = pts[i + 1] - pts[i], b = pts[i + 2] - pts[i + 1];
          const double ha = std::hypot(a.x(), a.y()), hb = std::hypot(b.x(), b.y());
          const double dyaw = std::abs(std::remainder(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()), 2 * std::numbers::pi));
          const double dpitch = std::abs(std::atan2(b.z(), hb) - std::atan2(a.z(), ha));
          if (dyaw > 1e-9) min_h = std::min(min_h, 0.5 * (ha + hb) / dyaw);
          if (dpitch > 1e-9) min_v = std::min(min_v, 0.5 * (a.norm() + b.norm()) / dpitch);
          max_climb = std::max(max_climb, std::abs(std::atan2(a.z(), ha)));
        }
      }
    }
  }
  EXPECT_GE(min_h, 0.98 * kLimits.min_turn_radius);
  EXPECT_GE(min_v, 0.98 * kLimits.min_vertical_turn_radius);
  EXPECT_LE(max_climb, kLimits.max_climb * 1.02);
  // The tightest primitives use the envelope rather than staying timidly inside it.
  EXPECT_LT(min_h, 1.1 * kLimits.min_turn_radius);
  EXPECT_LT(min_v, 1.1 * kLimits.min_vertical_turn_radius);
}

TEST(PrimitiveTable, LevelEntrySpreadsHeadingsAndClimbs) {
  const auto& level = default_table().at(0.0, 0.0);
  double min_yaw = 0, max_yaw = 0, min_pitch = 0, max_pitch = 0;
  for (const auto& p : level) {
    min_yaw = std::min(min_yaw, p.end.yaw), max_yaw = std::max(max_yaw, p.end.yaw);
    min_pitch = std::min(min_pitch, p.end.pitch), max_pitch = std::max(max_pitch, p.end.pitch);
    EXPECT_NEAR(p.end.position.norm(), p.length, 0.02 * p.length);
    EXPECT_GT(p.end.position.x(), 0.9 * p.length);  // all ahead
  }
  const double full_turn = 6.0 / kLimits.min_turn_radius;  // heading change of a 6 m arc at Rh,min
  EXPECT_NEAR(max_yaw, full_turn, 0.25 * full_turn);
  EXPECT_NEAR(min_yaw, -full_turn, 0.25 * full_turn);
  EXPECT_GT(max_pitch, 0.5 * 6.0 / kLimits.min_vertical_turn_radius);
  EXPECT_LT(min_pitch, -0.5 * 6.0 / kLimits.min_vertical_turn_radius);
}

TEST(PrimitiveTable, GenerationIsDeterministic) {
  const PrimitiveTable a = generate_primitives(PointMassModel(kLimits));
  const PrimitiveTable& b = default_table();
  ASSERT_EQ(a.primitive_count(), b.primitive_count());
  for (int r = 0; r < a.roll_bins().count(); ++r)
    for (int q = 0; q < a.pitch_bins().count(); ++q)
      for (std::size_t i = 0; i < a.entry(r, q).size(); ++i) {
        const auto &x = a.entry(r, q)[i], &y = b.entry(r, q)[i];
        EXPECT_EQ(x.end.position, y.end.position);
        EXPECT_EQ(x.end.yaw, y.end.yaw);
        EXPECT_EQ(x.end.roll, y.end.roll);
        EXPECT_EQ(x.middle, y.middle);
      }
}

TEST(PrimitiveTable, ApplyingAPrimitiveEqualsFlyingItThere) {
  const PrimitiveTable& table = default_table();
  const auto& entry = table.entry(1, 4);
  const MotionPrimitive& p = entry[entry.size() / 3];
  AircraftState from = p.start;
  from.position = {100, -20, 50};
  from.yaw = 2.5;
  from.time = 7.0;
  const AircraftState end = apply(p, from);
  const auto points = world_points(p, from);

  // Fly the model from there towards the rotated waypoint.
  PointMassModel model(kLimits);
  model.reset(from);
  const WaypointGuidance guidance(kLimits);
  const Eigen::Vector3d target = from.position + Eigen::Vector3d(std::cos(2.5) * p.target.x() - std::sin(2.5) * p.target.y(),
                                                                 std::sin(2.5) * p.target.x() + std::cos(2.5) * p.target.y(), p.target.z());
  for (int i = 0; i < 30; ++i) model.advance(guidance.toward(model.state(), target), 0.1);
  EXPECT_LT((model.state().position - end.position).norm(), 1e-6);
  EXPECT_NEAR(std::remainder(model.state().yaw - end.yaw, 2 * std::numbers::pi), 0.0, 1e-9);
  EXPECT_NEAR(model.state().pitch, end.pitch, 1e-9);
  EXPECT_NEAR(end.time, 10.0, 1e-9);
  ASSERT_EQ(points.size(), p.middle.size() + 1);
  EXPECT_EQ(points.back(), end.position);
  for (std::size_t i = 1; i < points.size(); ++i) EXPECT_NEAR((points[i] - points[i - 1]).norm(), 1.0, 0.05);
}

}  // namespace
}  // namespace slalom::planning
