#pragma once

// Seeded stress courses for the runtime (issue 12): wider than course_generator.hpp, which the runtime was
// tuned on, and on a different random stream (its seeds are never reused: every stream here starts from
// kStreamBase + seed). Covers the whole feasible space of the course format's defaults:
//  - worlds 600-700 m square, 280 m high; the start anywhere on the west or south edge band, any heading;
//  - 4-5 gates at any yaw (15-degree steps), a quarter of them pitched -20, -10, +10 or +20 degrees (up to
//    the 20-degree alignment tolerance), heights 60-220 m, 150-400 m apart in plan view, the height
//    change up to 0.6 of that distance (31 degrees: the point-mass model climbs it, the F-16 spirals);
//  - known boxes, half of them placed next to a gate corridor: near it but outside;
//  - unknown spheres in the middle of legs (sensed in flight);
//  - every fifth course flown by the F-16.
// Feasible by construction, for Rh,min <= 20 m: each gate's corridor (3.2 Rh,min of its axis before and
// after it) lies in the world shrunk by 2 Rh,min in plan view and 30 m in height; boxes keep 1.5 Rh,min +
// 10 m from every corridor and 80 m from the start and its first 3.2 Rh,min of run; spheres keep their
// radius + 1.5 Rh,min from corridors and the start's run, their radius + 2 Rh,min from boxes, 100 m from the
// start (beyond sensor range at take-off). A candidate that breaks a rule is drawn again.

#include "slalom/scene/course.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace slalom::test {

class StressCourseGenerator {
 public:
  static constexpr double kRh = 20.0;              // Rh,min the rules are made for (the F-16's is 19 m)
  static constexpr double kCorridor = 3.2 * kRh;   // of gate axis before and after each gate
  static constexpr std::uint32_t kStreamBase = 0x51A1'0000u;

  explicit StressCourseGenerator(std::uint32_t seed) : rng_(kStreamBase + seed), seed_(seed) {}

  scene::Course make() {
    scene::Course c;
    c.name = "stress " + std::to_string(seed_);
    if (seed_ % 5 == 4) c.aircraft.model = "f16";
    size_ = uniform(600, 700);
    c.world = {{0, 0, 0}, {size_, size_, kTop}};
    draw_start(c);
    const int gates = 4 + static_cast<int>(uniform(0, 2));
    Eigen::Vector3d previous = c.start.position;
    for (int i = 0; i < gates; ++i) {
      scene::Gate g = draw_gate(previous);
      g.id = "G" + std::to_string(i + 1);
      c.gates.push_back(g);
      previous = g.position;
    }
    const int boxes = 3 + static_cast<int>(uniform(0, 4));
    for (int i = 0; i < boxes; ++i) draw_box(c, i % 2 == 0);
    for (std::size_t leg = 0; leg < c.gates.size(); ++leg) {
      if (uniform(0, 1) < 0.3) continue;
      draw_sphere(c, leg == 0 ? c.start.position : c.gates[leg - 1].position, c.gates[leg].position);
    }
    return c;
  }

 private:
  static constexpr double kTop = 280.0;
  static constexpr double kDeg = std::numbers::pi / 180;

  double uniform(double lo, double hi) {  // not std::uniform_real_distribution: its output is library-specific
    return lo + (hi - lo) * (static_cast<double>(rng_()) / 4294967296.0);
  }
  double step15() { return 15.0 * std::floor(uniform(0, 24)); }

  static double box_distance(const scene::BoxShape& box, const Eigen::Vector3d& p) {
    return (p.cwiseMax(box.min).cwiseMin(box.max) - p).norm();
  }

  // Points of a run of `length` through `p` along `n` (from -before to +after), 4 m apart.
  static std::vector<Eigen::Vector3d> run_points(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double before,
                                                 double after) {
    std::vector<Eigen::Vector3d> out;
    for (double s = -before; s <= after + 1e-9; s += 4.0) out.push_back(p + s * n);
    return out;
  }
  static std::vector<Eigen::Vector3d> corridor(const scene::Gate& g) {
    return run_points(g.position, scene::direction_from_deg(g.yaw_deg, g.pitch_deg), kCorridor, kCorridor);
  }
  static std::vector<Eigen::Vector3d> start_run(const scene::Course& c) {
    return run_points(c.start.position, scene::direction_from_deg(c.start.yaw_deg, 0), 0, kCorridor);
  }
  // Every point that must stay clear: the gates' corridors and the start's run.
  static std::vector<Eigen::Vector3d> keep_clear(const scene::Course& c) {
    std::vector<Eigen::Vector3d> out = start_run(c);
    for (const auto& g : c.gates) {
      const auto axis = corridor(g);
      out.insert(out.end(), axis.begin(), axis.end());
    }
    return out;
  }

  bool inside_room(const Eigen::Vector3d& p) const {
    const double side = 2 * kRh;
    return p.x() >= side && p.x() <= size_ - side && p.y() >= side && p.y() <= size_ - side && p.z() >= 30 &&
           p.z() <= kTop - 30;
  }

  void draw_start(scene::Course& c) {
    for (;;) {
      const double along = uniform(60, size_ - 60), across = uniform(50, 90);
      c.start.position = uniform(0, 1) < 0.5 ? Eigen::Vector3d(across, along, 0) : Eigen::Vector3d(along, across, 0);
      c.start.position.z() = uniform(60, 160);
      c.start.yaw_deg = step15();
      const auto run = start_run(c);
      if (std::all_of(run.begin(), run.end(), [&](const Eigen::Vector3d& p) { return inside_room(p); })) return;
    }
  }

  scene::Gate draw_gate(const Eigen::Vector3d& previous) {
    static constexpr std::array<double, 4> kPitches{-20, -10, 10, 20};
    for (;;) {
      scene::Gate g;
      g.position = {uniform(0, size_), uniform(0, size_), 0};
      const double horizontal = (g.position - previous).head<2>().norm();
      if (horizontal < 150 || horizontal > 400) continue;
      // Any height within reach; a third of the legs steep (0.4-0.6 of the distance, where that fits).
      const double lo = std::max(60.0, previous.z() - 0.6 * horizontal), hi = std::min(220.0, previous.z() + 0.6 * horizontal);
      g.position.z() = uniform(lo, hi);
      if (uniform(0, 1) < 1.0 / 3) {
        const double dz = uniform(0.4, 0.6) * horizontal * (uniform(0, 1) < 0.5 ? -1 : 1);
        g.position.z() = std::clamp(previous.z() + dz, lo, hi);
      }
      g.yaw_deg = step15();
      if (uniform(0, 1) < 0.25) g.pitch_deg = kPitches[static_cast<std::size_t>(uniform(0, 4))];
      g.radius = uniform(8, 12);
      const auto axis = corridor(g);
      if (std::all_of(axis.begin(), axis.end(), [&](const Eigen::Vector3d& p) { return inside_room(p); })) return g;
    }
  }

  // A box standing on the ground; `near_gate`: placed 1.5-3 Rh,min beside a random gate's corridor.
  void draw_box(scene::Course& c, bool near_gate) {
    const auto clear_points = keep_clear(c);
    for (int attempt = 0; attempt < 100; ++attempt) {
      Eigen::Vector3d centre{uniform(40, size_ - 40), uniform(40, size_ - 40), 0};
      const Eigen::Vector3d half{uniform(10, 35), uniform(10, 35), 0};
      if (near_gate) {
        const auto& g = c.gates[static_cast<std::size_t>(uniform(0, static_cast<double>(c.gates.size())))];
        const double side = uniform(0, 1) < 0.5 ? -1 : 1;
        const Eigen::Vector3d n = scene::direction_from_deg(g.yaw_deg, 0);
        const Eigen::Vector3d lateral(-n.y(), n.x(), 0);
        centre = g.position + uniform(-kCorridor, kCorridor) * n +
                 side * (uniform(1.5, 3.0) * kRh + 10 + half.head<2>().norm()) * lateral;
        centre.z() = 0;
      }
      scene::BoxShape box{(centre - half).cwiseMax(Eigen::Vector3d::Zero()),
                          (centre + half).cwiseMin(Eigen::Vector3d(size_, size_, 0))};
      box.max.z() = uniform(40, 250);
      if (box.max.x() - box.min.x() < 5 || box.max.y() - box.min.y() < 5) continue;
      bool clear = box_distance(box, c.start.position) >= 80;
      for (const auto& p : clear_points) clear = clear && box_distance(box, p) >= 1.5 * kRh + 10;
      if (!clear) continue;
      c.obstacles.push_back({box, true});
      return;
    }
  }

  void draw_sphere(scene::Course& c, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    const auto clear_points = keep_clear(c);
    for (int attempt = 0; attempt < 30; ++attempt) {
      const scene::SphereShape sphere{from + uniform(0.3, 0.7) * (to - from), uniform(6, 16)};
      bool clear = (sphere.center - c.start.position).norm() >= 100;
      for (const auto& p : clear_points) clear = clear && (sphere.center - p).norm() >= sphere.radius + 1.5 * kRh;
      for (const auto& o : c.obstacles)
        if (const auto* box = std::get_if<scene::BoxShape>(&o.shape))
          clear = clear && box_distance(*box, sphere.center) >= sphere.radius + 2 * kRh;
      if (!clear) continue;
      c.obstacles.push_back({sphere, false});
      return;
    }
  }

  std::mt19937 rng_;
  std::uint32_t seed_;
  double size_ = 600;
};

}  // namespace slalom::test
