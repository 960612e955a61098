#pragma once

// A deterministic generated city for the map at scale (issue 13): buildings on a grid of lots with streets
// between them, and a course of gates at street crossings for flying over and between them.
//
// The world is 5 km x 5 km x 300 m. Lots sit on a 110 m pitch; a building's footprint (each side 10-60 m)
// lies anywhere inside its lot's central 80 m, so streets are at least 30 m wide and run straight across
// the city. Heights are 10-150 m. A few lots are left empty (squares). Gates stand on street centre lines
// at crossings, facing along a street, 30-120 m up, each 250-900 m in plan view from the one before: their
// axis runs down an open street, 15 m or more from any building, so every course is feasible for the
// default aircraft (Rh,min = Rv,min = 20 m, climbing over the roofs when it must).

#include "slalom/scene/course.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace slalom::test {

struct CitySpec {
  int buildings = 2000;
  int gates = 10;
};

class CityGenerator {
 public:
  static constexpr double kSide = 5000.0, kHeight = 300.0, kPitch = 110.0, kLots = 45, kFirstStreet = 25.0;

  explicit CityGenerator(std::uint32_t seed, CitySpec spec = {}) : rng_(seed), seed_(seed), spec_(spec) {}

  scene::Course make() {
    scene::Course c;
    c.name = "city " + std::to_string(seed_);
    c.world = {{0, 0, 0}, {kSide, kSide, kHeight}};
    std::vector<int> lots(static_cast<std::size_t>(kLots * kLots));
    for (std::size_t i = 0; i < lots.size(); ++i) lots[i] = static_cast<int>(i);
    std::shuffle(lots.begin(), lots.end(), rng_);
    lots.resize(static_cast<std::size_t>(std::min<int>(spec_.buildings, static_cast<int>(lots.size()))));
    for (const int lot : lots) {
      const Eigen::Vector2d corner = lot_corner(lot % static_cast<int>(kLots), lot / static_cast<int>(kLots));
      const double w = uniform(10, 60), d = uniform(10, 60);
      const Eigen::Vector2d lo = corner + Eigen::Vector2d(uniform(0, 80 - w), uniform(0, 80 - d));
      c.obstacles.push_back({scene::BoxShape{{lo.x(), lo.y(), 0.0}, {lo.x() + w, lo.y() + d, uniform(10, 150)}}, true});
    }
    // Start on a street crossing near a corner, heading along the street.
    Eigen::Vector2d at = crossing(1, 1);
    c.start.position = {at.x(), at.y(), 60.0};
    c.start.yaw_deg = 0.0;
    for (int g = 0; g < spec_.gates; ++g) {
      Eigen::Vector2d next;
      do next = crossing(pick(1, static_cast<int>(kLots) - 1), pick(1, static_cast<int>(kLots) - 1));
      while ((next - at).norm() < 250.0 || (next - at).norm() > 900.0);
      // Face along the street that points most nearly from the previous gate.
      const Eigen::Vector2d d = next - at;
      const double yaw = std::abs(d.x()) >= std::abs(d.y()) ? (d.x() > 0 ? 0.0 : 180.0) : (d.y() > 0 ? 90.0 : -90.0);
      c.gates.push_back({"g" + std::to_string(g + 1), {next.x(), next.y(), uniform(30, 120)}, yaw, 0.0, 8.0});
      at = next;
    }
    return c;
  }

  // The centre of the street crossing west and south of lot (i, j).
  static Eigen::Vector2d crossing(int i, int j) {
    return lot_corner(i, j) - Eigen::Vector2d::Constant(0.5 * (kPitch - 80.0));
  }

 private:
  static Eigen::Vector2d lot_corner(int i, int j) {
    return Eigen::Vector2d(kFirstStreet + 15.0 + i * kPitch, kFirstStreet + 15.0 + j * kPitch);
  }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  std::mt19937 rng_;
  std::uint32_t seed_;
  CitySpec spec_;
};

}  // namespace slalom::test
