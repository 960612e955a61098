#pragma once

// Deterministic random courses for the flight tests (issue 4): gates at varied heights and headings, some
// pitched, known boxes that leave the gates clear, and unknown spheres on the straight line between
// consecutive gates, so that the aircraft has to replan around them.
//
// Feasible by construction, for an aircraft with Rh,min = Rv,min = 20 m and mu_max = 45 deg (the course
// defaults; the F-16's 19 m / 21.3 m / 10 deg fit too, its steeper legs taken in climbing turns). Drawn candidates are rejected, and drawn again, when:
//  - a gate is less than 150 m (7.5 Rh,min) in plan view from the previous gate or the start, or its
//    height differs from the previous one by more than 0.4 of that distance (a climb well within mu_max);
//  - a gate's axis, 60 m before and after it, leaves the world shrunk by 40 m (room to line up and to
//    turn away);
//  - a box comes within 40 m of a gate's axis (60 m either side of the gate) or within 60 m of the start;
//  - an unknown sphere's surface comes within 45 m of a gate's axis, within 15 m of a box, or within 100 m of the
//    start (beyond sensor range at take-off, so it is sensed in flight).

#include "slalom/scene/course.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace slalom::test {

class CourseGenerator {
 public:
  explicit CourseGenerator(std::uint32_t seed) : rng_(seed), seed_(seed) {}

  scene::Course make() {
    scene::Course c;
    c.name = "generated " + std::to_string(seed_);
    c.world = {{0, 0, 0}, {600, 600, 200}};
    c.start.position = {60, uniform(60, 540), uniform(40, 80)};
    c.start.yaw_deg = uniform(-45, 45);
    const int gates = 4 + static_cast<int>(seed_ % 3);
    Eigen::Vector3d previous = c.start.position;
    for (int i = 0; i < gates; ++i) {
      scene::Gate g = draw_gate(previous);
      g.id = "G" + std::to_string(i + 1);
      c.gates.push_back(g);
      previous = g.position;
    }
    for (int i = 0; i < 4; ++i) draw_box(c);
    // An unknown sphere on the straight line of most legs (start to G1 included), at least one.
    int spheres = 0;
    for (std::size_t leg = 0; leg < c.gates.size(); ++leg) {
      if (uniform(0, 1) < 0.35 && !(spheres == 0 && leg + 1 == c.gates.size())) continue;
      const Eigen::Vector3d from = leg == 0 ? c.start.position : c.gates[leg - 1].position;
      if (draw_sphere(c, from, c.gates[leg].position)) ++spheres;
    }
    return c;
  }

 private:
  double uniform(double lo, double hi) {  // not std::uniform_real_distribution: its output is library-specific
    return lo + (hi - lo) * (static_cast<double>(rng_()) / 4294967296.0);
  }

  static double box_distance(const scene::BoxShape& box, const Eigen::Vector3d& p) {
    return (p.cwiseMax(box.min).cwiseMin(box.max) - p).norm();
  }

  // Points of a gate's axis, 60 m before to 60 m after it, 5 m apart.
  static std::vector<Eigen::Vector3d> axis_points(const scene::Gate& g) {
    const Eigen::Vector3d n = scene::direction_from_deg(g.yaw_deg, g.pitch_deg);
    std::vector<Eigen::Vector3d> out;
    for (double s = -60; s <= 60; s += 5) out.push_back(g.position + s * n);
    return out;
  }

  scene::Gate draw_gate(const Eigen::Vector3d& previous) {
    constexpr double kDeg = std::numbers::pi / 180;
    for (;;) {
      scene::Gate g;
      g.position = {uniform(100, 500), uniform(100, 500), uniform(40, 150)};
      const Eigen::Vector2d leg = (g.position - previous).head<2>();
      if (leg.norm() < 150 || std::abs(g.position.z() - previous.z()) > 0.4 * leg.norm()) continue;
      // Roughly along the leg, up to 60 degrees off it; a third of the gates pitched by 5 to 15 degrees.
      g.yaw_deg = std::atan2(leg.y(), leg.x()) / kDeg + uniform(-60, 60);
      if (uniform(0, 1) < 1.0 / 3) g.pitch_deg = (uniform(0, 1) < 0.5 ? -1 : 1) * uniform(5, 15);
      g.radius = uniform(8, 12);
      const auto axis = axis_points(g);
      const bool inside = std::all_of(axis.begin(), axis.end(), [](const Eigen::Vector3d& p) {
        return p.x() >= 40 && p.x() <= 560 && p.y() >= 40 && p.y() <= 560 && p.z() >= 20 && p.z() <= 180;
      });
      if (inside) return g;
    }
  }

  void draw_box(scene::Course& c) {
    for (int attempt = 0; attempt < 50; ++attempt) {
      const Eigen::Vector3d centre{uniform(60, 540), uniform(60, 540), 0};
      const Eigen::Vector3d half{uniform(10, 25), uniform(10, 25), 0};
      scene::BoxShape box{(centre - half).cwiseMax(Eigen::Vector3d::Zero()),
                          (centre + half).cwiseMin(Eigen::Vector3d(600, 600, 0))};
      box.max.z() = uniform(40, 150);
      bool clear = box_distance(box, c.start.position) >= 60;
      for (const auto& g : c.gates)
        for (const auto& p : axis_points(g)) clear = clear && box_distance(box, p) >= 40;
      if (!clear) continue;
      c.obstacles.push_back({box, true});
      return;
    }
  }

  bool draw_sphere(scene::Course& c, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      const scene::SphereShape sphere{from + uniform(0.35, 0.65) * (to - from), uniform(8, 15)};
      bool clear = (sphere.center - c.start.position).norm() >= 100;
      for (const auto& g : c.gates)
        for (const auto& p : axis_points(g)) clear = clear && (sphere.center - p).norm() >= sphere.radius + 45;
      for (const auto& o : c.obstacles)
        if (const auto* box = std::get_if<scene::BoxShape>(&o.shape)) clear = clear && box_distance(*box, sphere.center) >= sphere.radius + 15;
      if (!clear) continue;
      c.obstacles.push_back({sphere, false});
      return true;
    }
    return false;
  }

  std::mt19937 rng_;
  std::uint32_t seed_;
};

}  // namespace slalom::test
