// The sampled Dubins-airplane path against properties checked independently of its construction: the
// length of dubins_airplane_length, the end poses, the horizontal turn radius and the flight-path angle
// measured from the sampled points themselves, over random pose pairs in all three altitude cases.
#include "slalom/planning/dubins.hpp"
#include "slalom/planning/dubins_airplane.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

namespace slalom::planning {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

double angle_diff(double a, double b) { return std::remainder(a - b, 2 * kPi); }

// The radius of the circle through three points' horizontal projections (infinite when collinear).
double horizontal_radius(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector2d p = a.head<2>(), q = b.head<2>(), r = c.head<2>();
  const double cross = (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
  if (std::abs(cross) < 1e-12) return std::numeric_limits<double>::infinity();
  return (q - p).norm() * (r - q).norm() * (r - p).norm() / (2 * std::abs(cross));
}

struct Pair {
  Pose from, to;
};

// A goal 0-250 m away at any yaw, and a height change drawn for the wanted case from the horizontal
// Dubins length L: low up to L tan(gamma), medium up to (L + 2 pi R) tan(gamma), high up to 4 turns more.
Pair random_pair(std::mt19937_64& rng, const AircraftLimits& limits, AltitudeCase wanted) {
  std::uniform_real_distribution<double> u(0, 1), yaw(-kPi, kPi), pitch(-limits.max_climb, limits.max_climb);
  Pair p;
  p.from = {{u(rng) * 100, u(rng) * 100, 200}, yaw(rng), pitch(rng)};
  const double d = 250 * u(rng), bearing = yaw(rng);
  p.to = {p.from.position + Eigen::Vector3d(d * std::cos(bearing), d * std::sin(bearing), 0), yaw(rng), pitch(rng)};
  const double l = dubins_length({p.from.position.x(), p.from.position.y(), p.from.yaw},
                                 {p.to.position.x(), p.to.position.y(), p.to.yaw}, limits.min_turn_radius);
  const double circle = 2 * kPi * limits.min_turn_radius, t = std::tan(limits.max_climb);
  double dz = 0;
  switch (wanted) {
    case AltitudeCase::low: dz = l * t * u(rng); break;
    case AltitudeCase::medium: dz = (l + circle * u(rng)) * t; break;
    case AltitudeCase::high: dz = (l + circle * (1 + 4 * u(rng))) * t; break;
  }
  p.to.position.z() += u(rng) < 0.5 ? dz : -dz;
  return p;
}

void expect_flyable(const DubinsAirplanePath& path, const Pair& p, const AircraftLimits& limits) {
  EXPECT_NEAR((path.at(0).position - p.from.position).norm(), 0, 1e-9);
  EXPECT_NEAR(std::abs(angle_diff(path.at(0).yaw, p.from.yaw)), 0, 1e-9);
  EXPECT_NEAR((path.at(path.length()).position - p.to.position).norm(), 0, 1e-5);
  EXPECT_NEAR(std::abs(angle_diff(path.at(path.length()).yaw, p.to.yaw)), 0, 1e-6);
  const auto samples = path.sample(0.25);
  double chords = 0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const Eigen::Vector3d d = samples[i].position - samples[i - 1].position;
    chords += d.norm();
    if (d.norm() > 1e-9) {
      // A chord of an arc is shorter horizontally than the arc: steeper by up to ~(step / R)^2 / 12.
      EXPECT_LE(std::atan2(std::abs(d.z()), d.head<2>().norm()), limits.max_climb + 2e-5);
    }
    if (i >= 2) {
      EXPECT_GE(horizontal_radius(samples[i - 2].position, samples[i - 1].position, samples[i].position),
                limits.min_turn_radius * (1 - 1e-4));
    }
  }
  // Chords of arcs 0.25 m long fall short of them by less than 1e-4 relative.
  EXPECT_NEAR(chords, path.length(), 1e-4 * path.length() + 1e-6);
}

TEST(DubinsAirplanePath, EvenClimbHasTheReferenceLengthAndStaysWithinTheLimits) {
  std::mt19937_64 rng(71);
  for (const AircraftLimits limits : {AircraftLimits{}, AircraftLimits{.max_climb = 10 * kDeg}}) {
    std::array<int, 3> seen{};
    int longer = 0;
    for (const AltitudeCase wanted : {AltitudeCase::low, AltitudeCase::medium, AltitudeCase::high}) {
      for (int i = 0; i < 150; ++i) {
        const Pair p = random_pair(rng, limits, wanted);
        const DubinsAirplanePath path = dubins_airplane_path(p.from, p.to, limits);
        const DubinsAirplaneLength reference = dubins_airplane_length(p.from, p.to, limits);
        ++seen[static_cast<std::size_t>(reference.altitude_case)];
        expect_flyable(path, p, limits);
        if (std::abs(path.length() - reference.length) <= 1e-6 * reference.length) continue;
        // The extra arc could not be fitted (goal near the start's and the goal's circles, where the arc's
        // total length jumps over the one needed): a full turn more, climbing less steeply.
        ++longer;
        EXPECT_NE(reference.altitude_case, AltitudeCase::low);
        EXPECT_EQ(path.helix_turns, reference.helix_turns + 1);
        EXPECT_GT(path.length(), reference.length);
      }
    }
    for (const int n : seen) EXPECT_GE(n, 100);
    EXPECT_LE(longer, 9);  // of 450: 2 %
  }
}

TEST(DubinsAirplanePath, HighCaseCirclesTheHelixTurnsAndThenSome) {
  // 100 m ahead, 400 m up at 45 degrees: 400 m of horizontal path, 2 full turns + an arc of the rest.
  const AircraftLimits limits;
  const DubinsAirplanePath path = dubins_airplane_path({{0, 0, 0}, 0, 0}, {{100, 0, 400}, 0, 0}, limits);
  EXPECT_EQ(path.altitude_case, AltitudeCase::high);
  EXPECT_EQ(path.helix_turns, 2);
  EXPECT_NEAR(path.horizontal_length(), 400, 1e-6);
  EXPECT_GT(path.lead.length(), 2 * 2 * kPi * 20);
  EXPECT_NEAR(path.length(), 400 * std::sqrt(2.0), 1e-6);
}

TEST(DubinsAirplanePath, MatchPitchStartsAndEndsAtThePosesPitches) {
  // In all three altitude cases, with the point-mass model's 45 degrees and the F-16's 10: the vertical
  // profile is the shortest vertical Dubins path, or turns to a held flight-path angle within +-mu_max and
  // back, stretching the horizontal path when the height needs it (a descending pose above the start).
  std::mt19937_64 rng(72);
  for (const AircraftLimits limits : {AircraftLimits{}, AircraftLimits{.max_climb = 10 * kDeg}}) {
    int matched = 0, stretched = 0, pairs = 0;
    for (const AltitudeCase wanted : {AltitudeCase::low, AltitudeCase::medium, AltitudeCase::high}) {
      for (int i = 0; i < 200; ++i, ++pairs) {
        const Pair p = random_pair(rng, limits, wanted);
        const DubinsAirplanePath path = dubins_airplane_path(p.from, p.to, limits, VerticalProfile::match_pitch);
        expect_flyable(path, p, limits);
        const double reference = dubins_airplane_length(p.from, p.to, limits).length;
        EXPECT_GE(path.length(), reference - 1e-6);
        const bool ends_matched = std::abs(path.at(0).pitch - p.from.pitch) < 1e-9 &&
                                  std::abs(path.at(path.length()).pitch - p.to.pitch) < 1e-6;
        matched += ends_matched ? 1 : 0;
        const double even = dubins_airplane_path(p.from, p.to, limits).horizontal_length();
        if (path.horizontal_length() > even + 1e-6) ++stretched;
        // Else the even climb: the same path as without matching.
        if (!ends_matched) {
          EXPECT_NEAR(path.length(), dubins_airplane_path(p.from, p.to, limits).length(), 1e-9);
        }
      }
    }
    SCOPED_TRACE("mu_max " + std::to_string(limits.max_climb / kDeg));
    // Only goals too near for the two pitch turns at Rv,min = 20 m keep the even climb.
    EXPECT_GE(matched, pairs * 99 / 100);
    EXPECT_GE(stretched, pairs / 2);  // the medium and high cases climb at mu_max all the way: no room for turns
  }
}

TEST(DubinsAirplanePath, MatchPitchClimbsToADescendingPose) {
  // The F-16's limits: a gate pitched down (aimed at -10 degrees) 25 m above the aircraft, 110 m away
  // along a path that needs all of it climbing at 10 degrees: it climbs, then pushes over to -10.
  const AircraftLimits limits{.min_turn_radius = 19, .min_vertical_turn_radius = 20, .max_climb = 10 * kDeg};
  const Pair p{{{0, 0, 200}, 0, 5 * kDeg}, {{110, 0, 225}, 0, -10 * kDeg}};
  const DubinsAirplanePath path = dubins_airplane_path(p.from, p.to, limits, VerticalProfile::match_pitch);
  expect_flyable(path, p, limits);
  EXPECT_NEAR(path.at(path.length()).pitch, -10 * kDeg, 1e-6);
  EXPECT_GT(path.horizontal_length(), 25 / std::tan(limits.max_climb));
  double highest = -kPi;
  for (const Pose& pose : path.sample(1.0)) highest = std::max(highest, pose.pitch);
  EXPECT_NEAR(highest, 10 * kDeg, 1e-6);
}

}  // namespace
}  // namespace slalom::planning
