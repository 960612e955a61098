#pragma once

// A tiny SpaceQuery for the planning tests: a world box with axis-aligned box obstacles.

#include "slalom/planning/space_query.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace slalom::planning::testing {

struct Box {
  Eigen::Vector3d min, max;
};

class BoxWorld : public SpaceQuery {
 public:
  BoxWorld(Eigen::Vector3d world_min, Eigen::Vector3d world_max, std::vector<Box> boxes = {})
      : min_(world_min), max_(world_max), boxes_(std::move(boxes)) {}

  bool point_free(const Eigen::Vector3d& p) const override { return clearance(p, 1.0) > 0.0; }

  double clearance(const Eigen::Vector3d& p, double max_distance) const override {
    if ((p.array() <= min_.array()).any() || (p.array() >= max_.array()).any()) return 0.0;
    const double wall = std::min((p - min_).minCoeff(), (max_ - p).minCoeff());
    double c2 = std::pow(std::min(wall, max_distance), 2);  // squared: one square root, not one a box
    for (const Box& b : boxes_) c2 = std::min(c2, (p - p.cwiseMax(b.min).cwiseMin(b.max)).squaredNorm());
    return std::sqrt(c2);
  }

  // Exact: the world box is convex, so checking the ends against it suffices; against each box, the
  // distance from the segment is convex along it, so a golden-section search finds its minimum.
  bool segment_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const override {
    const auto inside = [&](const Eigen::Vector3d& p) {
      return (p.array() - margin > min_.array()).all() && (p.array() + margin < max_.array()).all();
    };
    if (!inside(a) || !inside(b)) return false;
    for (const Box& box : boxes_) {
      const Eigen::Vector3d lo = a.cwiseMin(b).array() - margin, hi = a.cwiseMax(b).array() + margin;
      if ((hi.array() < box.min.array()).any() || (lo.array() > box.max.array()).any()) continue;
      const auto dist = [&](double t) {
        const Eigen::Vector3d p = a + t * (b - a);
        return (p - p.cwiseMax(box.min).cwiseMin(box.max)).norm();
      };
      double l = 0.0, r = 1.0;
      const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
      for (int i = 0; i < 60; ++i) {
        const double m1 = r - phi * (r - l), m2 = l + phi * (r - l);
        if (dist(m1) < dist(m2)) r = m2; else l = m1;
      }
      if (std::min({dist(0.0), dist(1.0), dist(0.5 * (l + r))}) <= margin) return false;
    }
    return true;
  }

  // Independent of segment_free(): samples the segment every centimetre.
  bool sampled_segment_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const {
    const int n = std::max(1, static_cast<int>((b - a).norm() / 0.01));
    for (int i = 0; i <= n; ++i)
      if (clearance(a + (b - a) * (double(i) / n), margin + 1.0) <= margin) return false;
    return true;
  }

  const std::vector<Box>& boxes() const { return boxes_; }

 private:
  Eigen::Vector3d min_, max_;
  std::vector<Box> boxes_;
};

// Random boxes of one to three cells, `count` of them, in a world of the given size.
inline std::vector<Box> random_boxes(std::mt19937& rng, const Eigen::Vector3d& world_max, const Eigen::Vector3d& cell,
                                     int count) {
  std::vector<Box> out;
  for (int n = 0; n < count; ++n) {
    Box b;
    for (int a = 0; a < 3; ++a) {
      const double size = std::uniform_real_distribution<double>(0.5, 3.0)(rng) * cell[a];
      const double lo = std::uniform_real_distribution<double>(0.0, std::max(0.0, world_max[a] - size))(rng);
      b.min[a] = lo;
      b.max[a] = lo + size;
    }
    out.push_back(b);
  }
  return out;
}

}  // namespace slalom::planning::testing
