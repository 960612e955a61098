#pragma once

// Seeded "crossing traffic" courses (issue 17): moving spheres timed to cross a leg when the aircraft gets
// there, from the side, head-on and overtaking. A random stream of its own (kStreamBase + seed).
//  - a gently bending chain of 3-4 gates heading east: legs 200-280 m, each leg's heading within 20
//    degrees of east and of the leg before, heights 60-120 m changing at most 10 m a leg, each gate facing
//    along its leg, so the flown path is close to the legs and the arrival time at a point of them is
//    about its distance along them over the speed, plus 3.5 s and 7.2 s per gate before it (measured);
//  - 1-3 moving spheres (radius 4-10 m) on distinct legs, at the leg's height, crossing it at 35-65 % of
//    its length, +-2 s of the estimated arrival. Side: horizontal, perpendicular to the leg, 0.5-2 m/s;
//    head-on: along the leg towards the aircraft, 0.5-2 m/s; overtaking: along the leg ahead of the
//    aircraft, 0.5-1.2 m/s (slower than its 2 m/s, or it is never caught). Each shuttles (loop) between
//    two points D either side of the crossing, D = speed x T / (2k + 1) so that a pass at the crossing
//    falls at its time T (k even for the kinds along the leg, so that pass goes the right way), D at
//    most 150 m across and at most the crossing's distance to the leg's ends less 2 radii along it;
//  - a fifth of them known from the start, the rest sensed within the default 60 m range.
// No fixed obstacles: every contact would be with traffic.

#include "slalom/scene/course.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace slalom::test {

class TrafficCourseGenerator {
 public:
  static constexpr std::uint32_t kStreamBase = 0x7AFF'0000u;
  enum class Kind { side, head_on, overtaking };

  explicit TrafficCourseGenerator(std::uint32_t seed) : rng_(kStreamBase + seed), seed_(seed) {}

  scene::Course make() {
    scene::Course c;
    c.name = "traffic " + std::to_string(seed_);
    c.world = {{0, 0, 0}, {1300, 1100, 200}};
    c.start.position = {60, 550, uniform(60, 120)};
    double yaw = uniform(-20, 20);
    c.start.yaw_deg = yaw;
    const int gates = 3 + static_cast<int>(uniform(0, 2));
    Eigen::Vector3d previous = c.start.position;
    for (int i = 0; i < gates; ++i) {
      yaw = std::clamp(yaw + uniform(-20, 20), -20.0, 20.0);
      const double length = uniform(200, 280);
      const double z = std::clamp(previous.z() + uniform(-10, 10), 60.0, 120.0);
      const Eigen::Vector3d at = previous + Eigen::Vector3d(std::cos(yaw * kDeg), std::sin(yaw * kDeg), 0) * length;
      scene::Gate g;
      g.id = "G" + std::to_string(i + 1);
      g.position = {at.x(), at.y(), z};
      const Eigen::Vector3d leg = g.position - previous;
      g.yaw_deg = std::atan2(leg.y(), leg.x()) / kDeg;
      c.gates.push_back(g);
      previous = g.position;
    }
    const int movers = 1 + static_cast<int>(uniform(0, 3));
    std::vector<std::size_t> legs(c.gates.size());
    for (std::size_t i = 0; i < legs.size(); ++i) legs[i] = i;
    for (std::size_t i = legs.size(); i > 1; --i)  // Fisher-Yates on our own draws: std::shuffle is library-specific
      std::swap(legs[i - 1], legs[std::min(i - 1, static_cast<std::size_t>(uniform(0, static_cast<double>(i))))]);
    for (int k = 0; k < movers && k < static_cast<int>(legs.size()); ++k) add_mover(c, legs[static_cast<std::size_t>(k)]);
    return c;
  }

  const std::vector<Kind>& kinds() const { return kinds_; }

 private:
  static constexpr double kDeg = std::numbers::pi / 180;

  double uniform(double lo, double hi) {  // not std::uniform_real_distribution: its output is library-specific
    return lo + (hi - lo) * (static_cast<double>(rng_()) / 4294967296.0);
  }

  void add_mover(scene::Course& c, std::size_t leg) {
    const Eigen::Vector3d from = leg == 0 ? c.start.position : c.gates[leg - 1].position;
    const Eigen::Vector3d to = c.gates[leg].position;
    double before = 0.0;  // path length before the leg
    for (std::size_t i = 0; i < leg; ++i)
      before += (c.gates[i].position - (i == 0 ? c.start.position : c.gates[i - 1].position)).norm();
    const double length = (to - from).norm();
    const double f = uniform(0.35, 0.65);
    const Eigen::Vector3d cross = from + (to - from) * f;
    // Flown without traffic, seeds 1-50 reach a crossing 3.5 s + 7.2 s per gate passed later than its
    // distance along the legs over the speed (the gate approaches; sd 6-9 s).
    const double arrival = (before + f * length) / c.aircraft.speed + 3.5 + 7.2 * static_cast<double>(leg) + uniform(-2, 2);
    const double radius = uniform(4, 10);
    auto kind = static_cast<Kind>(static_cast<int>(uniform(0, 3)));
    const Eigen::Vector3d along = (to - from).normalized();
    const double room = std::min(f, 1 - f) * length - 2 * radius;
    for (int attempt = 0; attempt < 2; ++attempt) {
      const bool on_leg = kind != Kind::side;
      const double speed = kind == Kind::overtaking ? uniform(0.5, 1.2) : uniform(0.5, 2.0);
      const double max_d = on_leg ? room : 150.0;
      // The smallest k (even along the leg) that brings D within reach.
      int k = 0;
      while (speed * arrival / (2 * k + 1) > max_d) k += on_leg ? 2 : 1;
      const double d = speed * arrival / (2 * k + 1);
      if (on_leg && d < 2 * radius) {  // too little room to move along: cross from the side instead
        kind = Kind::side;
        continue;
      }
      Eigen::Vector3d dir = on_leg ? Eigen::Vector3d(kind == Kind::head_on ? -along : along)
                                   : Eigen::Vector3d(Eigen::Vector3d::UnitZ().cross(along).normalized());
      // A side pass at an odd k goes back the way it came: either way, it crosses.
      if (!on_leg && uniform(0, 1) < 0.5) dir = -dir;
      scene::Obstacle o;
      o.shape = scene::SphereShape{cross - dir * d, radius};
      o.known = uniform(0, 1) < 0.2;
      o.motion = scene::ObstacleMotion{{cross + dir * d}, speed, true};
      c.obstacles.push_back(o);
      kinds_.push_back(kind);
      return;
    }
  }

  std::mt19937 rng_;
  std::uint32_t seed_;
  std::vector<Kind> kinds_;
};

}  // namespace slalom::test
