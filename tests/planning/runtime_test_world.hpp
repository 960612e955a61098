#pragma once

// Test doubles for the runtime: a world of boxes and spheres (some unknown until sensed), a straight-leg
// global planner that side-steps blocked legs, a small greedy primitive search as the local planner, and
// scripted planners that fail on purpose.

#include "slalom/planning/point_mass_model.hpp"
#include "slalom/planning/primitive_generator.hpp"
#include "slalom/planning/runtime/flight_runtime.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <queue>
#include <unordered_set>
#include <vector>

namespace slalom::planning::test {

struct Sphere {
  Eigen::Vector3d centre;
  double radius;
  bool known = true;
};
struct Box {
  Eigen::Vector3d min, max;
  bool known = true;
};

inline double distance_to(const Sphere& s, const Eigen::Vector3d& p) { return (p - s.centre).norm() - s.radius; }
inline double distance_to(const Box& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d outside = (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0);
  const double inside = std::min((p - b.min).minCoeff(), (b.max - p).minCoeff());
  return outside.norm() > 0 ? outside.norm() : -inside;
}

class ShapeWorld final : public runtime::SensedWorld, public SpaceQuery {
 public:
  Eigen::Vector3d min{-1000, -1000, 0}, max{1000, 1000, 400};
  std::vector<Sphere> spheres;
  std::vector<Box> boxes;

  bool sense(const Eigen::Vector3d& p, double range) override {
    bool changed = false;
    for (auto& s : spheres) if (!s.known && distance_to(s, p) <= range) s.known = changed = true;
    for (auto& b : boxes) if (!b.known && distance_to(b, p) <= range) b.known = changed = true;
    return changed;
  }
  const SpaceQuery& known() const override { return *this; }

  // Distance to the nearest obstacle (known only, or all) or the world boundary.
  double distance(const Eigen::Vector3d& p, bool known_only) const {
    double d = std::min((p - min).minCoeff(), (max - p).minCoeff());
    for (const auto& s : spheres) if (s.known || !known_only) d = std::min(d, distance_to(s, p));
    for (const auto& b : boxes) if (b.known || !known_only) d = std::min(d, distance_to(b, p));
    return d;
  }
  bool point_free(const Eigen::Vector3d& p) const override { return distance(p, true) > 0; }
  double clearance(const Eigen::Vector3d& p, double cap) const override {
    return std::clamp(distance(p, true), 0.0, cap);
  }
};

// Legs start -> (gate - 2 Rh n) -> gate -> (gate + Rh n) for each gate; a blocked leg gets one side-step
// waypoint at its middle, the nearest of +-10, +-20 ... +-60 m sideways or up that frees it.
class LegRoutePlanner final : public runtime::GlobalRoutePlanner {
 public:
  explicit LegRoutePlanner(const AircraftLimits& limits) : limits_(limits) {}
  int calls = 0;
  int fail_after = 1 << 30;  // calls beyond this many fail (scripted failure)
  Eigen::Vector3d aim_off = Eigen::Vector3d::Zero();  // added to every gate's points: a route that misses them

  runtime::GlobalRoute plan(const AircraftState& from, std::span<const runtime::Gate> gates, const SpaceQuery& known,
                            double margin) override {
    if (++calls > fail_after) return {};
    margin_ = margin;
    runtime::GlobalRoute route;
    route.points.push_back(from.position);
    const double rh = limits_.min_turn_radius;
    for (const auto& gate : gates) {
      if (!add_leg(route, gate.position + aim_off - 2 * rh * gate.normal, known)) return {};
      if (!add_leg(route, gate.position + aim_off, known)) return {};
      route.gate_points.push_back(route.points.size() - 1);
      if (!add_leg(route, gate.position + aim_off + rh * gate.normal, known)) return {};
    }
    route.found = true;
    route.expanded = route.points.size();
    return route;
  }

 private:
  bool add_leg(runtime::GlobalRoute& route, const Eigen::Vector3d& to, const SpaceQuery& known) const {
    const Eigen::Vector3d from = route.points.back();
    if (known.segment_free(from, to, margin_)) {
      route.points.push_back(to);
      return true;
    }
    const Eigen::Vector3d along = (to - from).normalized();
    Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(along);
    side = side.norm() > 1e-6 ? side.normalized() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d mid = 0.5 * (from + to);
    for (int k = 1; k <= 6; ++k)
      for (const Eigen::Vector3d& dir : {side, Eigen::Vector3d(-side), Eigen::Vector3d::UnitZ().eval()}) {
        const Eigen::Vector3d via = mid + dir * (10.0 * k);
        if (known.segment_free(from, via, margin_) && known.segment_free(via, to, margin_)) {
          route.points.push_back(via);
          route.points.push_back(to);
          return true;
        }
      }
    return false;
  }

  AircraftLimits limits_;
  double margin_ = 0.0;
};

// Weighted A* (f = g + 2 h) over the primitive table: h = distance to a point behind the goal along its
// direction (so the search lines up) plus heading and pitch errors in metres. A stand-in for local_search.
class PrimitivePlanner final : public runtime::LocalPathPlanner {
 public:
  explicit PrimitivePlanner(const AircraftModel& model) : table_(generate_primitives(model)), limits_(model.limits()) {}
  int calls = 0;

  runtime::LocalPlan plan(const AircraftState& from, const LocalGoal& goal, const SpaceQuery& known, double margin,
                          unsigned /*effort*/) override {
    ++calls;
    const auto t0 = std::chrono::steady_clock::now();
    struct Node {
      AircraftState state;
      int parent;
      double g;
    };
    std::vector<Node> nodes{{from, -1, 0.0}};
    const Eigen::Vector3d goal_dir = goal.pose.direction();
    const auto angle_error = [](double a, double b) { return std::abs(std::remainder(a - b, 2 * std::numbers::pi)); };
    const auto h = [&](const AircraftState& s) {
      const double d = (s.position - goal.pose.position).norm();
      const Eigen::Vector3d lead = goal.pose.position - goal_dir * std::min(0.5 * d, limits_.min_turn_radius);
      return (s.position - lead).norm() + 0.5 * limits_.min_turn_radius * angle_error(s.yaw, goal.pose.yaw) +
             limits_.min_vertical_turn_radius * std::abs(s.pitch - goal.pose.pitch);
    };
    const auto in_goal = [&](const AircraftState& s) {
      return (s.position - goal.pose.position).norm() <= goal.position_tolerance &&
             angle_error(s.yaw, goal.pose.yaw) <= goal.yaw_tolerance && std::abs(s.pitch - goal.pose.pitch) <= goal.pitch_tolerance;
    };
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    open.emplace(h(from), 0);
    std::unordered_set<long long> visited;
    runtime::LocalPlan out;
    int found = -1;
    while (!open.empty() && out.expanded < 4000) {
      const int n = open.top().second;
      open.pop();
      const AircraftState s = nodes[static_cast<std::size_t>(n)].state;
      if (in_goal(s)) {
        found = n;
        break;
      }
      ++out.expanded;
      for (const auto& p : table_.at(s.roll, s.pitch)) {
        const auto points = world_points(p, s);
        if (std::any_of(points.begin(), points.end(), [&](const Eigen::Vector3d& q) { return known.clearance(q, margin + 1) <= margin; }))
          continue;
        const AircraftState child = apply(p, s);
        const long long key = ((std::llround(child.position.x() / 1.5) * 4001 + std::llround(child.position.y() / 1.5)) * 4001 +
                               std::llround(child.position.z() / 1.5)) * 4001 +
                              std::llround(child.yaw / 0.08) * 41 + std::llround(child.pitch / 0.08);
        if (!visited.insert(key).second) continue;
        out.tree.push_back({s.position, child.position});
        const double g = nodes[static_cast<std::size_t>(n)].g + p.length;
        nodes.push_back({child, n, g});
        open.emplace(g + 2.0 * h(child), static_cast<int>(nodes.size() - 1));
      }
    }
    if (found >= 0) {
      std::vector<int> chain;
      for (int n = found; n >= 0; n = nodes[static_cast<std::size_t>(n)].parent) chain.push_back(n);
      std::reverse(chain.begin(), chain.end());
      out.points.push_back(from.position);
      for (std::size_t i = 1; i < chain.size(); ++i) {
        const AircraftState& parent = nodes[static_cast<std::size_t>(chain[i - 1])].state;
        const AircraftState& child = nodes[static_cast<std::size_t>(chain[i])].state;
        const auto& entry = table_.at(parent.roll, parent.pitch);
        // Re-find the primitive that led here to emit its points.
        for (const auto& p : entry)
          if ((apply(p, parent).position - child.position).norm() < 1e-9) {
            const auto pts = world_points(p, parent);
            out.points.insert(out.points.end(), pts.begin(), pts.end());
            break;
          }
        out.states.push_back(child);
      }
      out.found = true;
    }
    out.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }

 private:
  PrimitiveTable table_;
  AircraftLimits limits_;
};

class FailingLocalPlanner final : public runtime::LocalPathPlanner {
 public:
  int calls = 0;
  runtime::LocalPlan plan(const AircraftState&, const LocalGoal&, const SpaceQuery&, double, unsigned) override {
    ++calls;
    return {};
  }
};

// Fails every other call (the first, third, ...) and hands the rest to `inner`; records every goal.
class EveryOtherFailsPlanner final : public runtime::LocalPathPlanner {
 public:
  explicit EveryOtherFailsPlanner(runtime::LocalPathPlanner& inner) : inner_(&inner) {}
  std::vector<LocalGoal> goals;
  runtime::LocalPlan plan(const AircraftState& from, const LocalGoal& goal, const SpaceQuery& known, double margin,
                          unsigned effort) override {
    goals.push_back(goal);
    if (goals.size() % 2 == 1) return {};
    return inner_->plan(from, goal, known, margin, effort);
  }

 private:
  runtime::LocalPathPlanner* inner_;
};

// "Succeeds" with a stub 2 m ahead of the aircraft, which never gets the path past a blockage.
class NoProgressLocalPlanner final : public runtime::LocalPathPlanner {
 public:
  int calls = 0;
  runtime::LocalPlan plan(const AircraftState& from, const LocalGoal&, const SpaceQuery&, double, unsigned) override {
    ++calls;
    runtime::LocalPlan out;
    out.found = true;
    out.points = {from.position, from.position + 2.0 * Pose{from.position, from.yaw, from.pitch}.direction()};
    return out;
  }
};

}  // namespace slalom::planning::test
