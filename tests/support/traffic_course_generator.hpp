#pragma once

// Seeded "crossing traffic" courses (issue 17): moving spheres timed to cross the aircraft's path at the
// moment it gets there, from the side, head-on and overtaking. A random stream of its own (kStreamBase + seed).
//  - a gently bending chain of 3-4 gates heading east: legs 200-280 m, each leg's heading within 20
//    degrees of east and of the leg before, heights 60-120 m changing at most 10 m a leg, each gate facing
//    along its leg; every fifth course (seed % 5 == 4) flown by the F-16, as the stress courses;
//  - the gates are flown first without traffic (scene::fly_course, deterministic): where and when that
//    blind flight is at a point of a leg is where and when the traffic is sent;
//  - 1-3 moving spheres (radius 4-10 m) on distinct legs, whose centre passes within half a radius of the
//    blind flight's position at 35-65 % of its time on the leg. Side: horizontal, perpendicular to the
//    flight there, 0.5-2 m/s; head-on: against the flight's direction there, 0.5-2 m/s; overtaking: along
//    it, ahead of the aircraft, 0.5-1.2 m/s (slower than its 2 m/s, or it is never caught). Each shuttles
//    (loop) between two points D either side of the crossing, D = speed x T / (2k + 1) so that a pass at
//    the crossing falls at its time T (k even for the kinds along the flight, so that pass goes the right
//    way), D at most 150 m across and at most the flight's distance to the leg's gates less 2 radii along it;
//  - a fifth of them known from the start, the rest sensed within the default 60 m range.
// No fixed obstacles: every contact would be with traffic.

#include "slalom/scene/course.hpp"
#include "slalom/scene/course_flight.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <stdexcept>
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
    if (seed_ % 5 == 4) c.aircraft.model = "f16";
    blind_ = scene::fly_course(c, {}).result;
    if (blind_.status != planning::runtime::FlightStatus::ok)
      throw std::runtime_error(c.name + ": the blind flight that times the traffic ended " +
                               planning::runtime::to_string(blind_.status) + " (" + blind_.reason + ")");
    const int movers = 1 + static_cast<int>(uniform(0, 3));
    std::vector<std::size_t> legs(c.gates.size());
    for (std::size_t i = 0; i < legs.size(); ++i) legs[i] = i;
    for (std::size_t i = legs.size(); i > 1; --i)  // Fisher-Yates on our own draws: std::shuffle is library-specific
      std::swap(legs[i - 1], legs[std::min(i - 1, static_cast<std::size_t>(uniform(0, static_cast<double>(i))))]);
    for (int k = 0; k < movers && k < static_cast<int>(legs.size()); ++k) add_mover(c, legs[static_cast<std::size_t>(k)]);
    return c;
  }

  const std::vector<Kind>& kinds() const { return kinds_; }
  // The flight of the course without its traffic that timed it.
  const planning::runtime::RuntimeResult& blind_flight() const { return blind_; }

 private:
  static constexpr double kDeg = std::numbers::pi / 180;

  double uniform(double lo, double hi) {  // not std::uniform_real_distribution: its output is library-specific
    return lo + (hi - lo) * (static_cast<double>(rng_()) / 4294967296.0);
  }

  // The blind flight's position at time t, between its samples.
  Eigen::Vector3d blind_at(double t) const {
    const auto& tr = blind_.trajectory;
    std::size_t i = 1;
    while (i + 1 < tr.size() && tr[i].t < t) ++i;
    const double f = std::clamp((t - tr[i - 1].t) / (tr[i].t - tr[i - 1].t), 0.0, 1.0);
    return tr[i - 1].position + (tr[i].position - tr[i - 1].position) * f;
  }

  void add_mover(scene::Course& c, std::size_t leg) {
    const double t_from = leg == 0 ? 0.0 : blind_.gates_passed[leg - 1].t;
    const double t_to = blind_.gates_passed[leg].t;
    const double arrival = t_from + uniform(0.35, 0.65) * (t_to - t_from);
    const Eigen::Vector3d on_path = blind_at(arrival);
    const Eigen::Vector3d heading = blind_at(arrival + 1.0) - blind_at(arrival - 1.0);
    const Eigen::Vector3d along = heading.normalized();
    const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(along).normalized();
    const double radius = uniform(4, 10);
    // Through the aircraft, up to half a radius off its centre: across, and up or down.
    const double miss = uniform(0, 0.5) * radius, miss_angle = uniform(0, 2 * std::numbers::pi);
    const Eigen::Vector3d cross = on_path + miss * (std::cos(miss_angle) * across + std::sin(miss_angle) * along.cross(across));
    auto kind = static_cast<Kind>(static_cast<int>(uniform(0, 3)));
    // What the blind flight flies between the crossing and the leg's gates, less two radii.
    const double room = std::min(arrival - t_from, t_to - arrival) * c.aircraft.speed - 2 * radius;
    for (int attempt = 0; attempt < 2; ++attempt) {
      const bool on_leg = kind != Kind::side;
      const double speed = kind == Kind::overtaking ? uniform(0.5, 1.2) : uniform(0.5, 2.0);
      const double max_d = on_leg ? room : 150.0;
      // The smallest k (even along the flight) that brings D within reach.
      int k = 0;
      while (speed * arrival / (2 * k + 1) > max_d) k += on_leg ? 2 : 1;
      const double d = speed * arrival / (2 * k + 1);
      if (on_leg && d < 2 * radius) {  // too little room to move along: cross from the side instead
        kind = Kind::side;
        continue;
      }
      Eigen::Vector3d dir = on_leg ? Eigen::Vector3d(kind == Kind::head_on ? -along : along) : across;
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
  planning::runtime::RuntimeResult blind_;
};

}  // namespace slalom::test
