#include "slalom/planning/dubins_airplane.hpp"

#include "slalom/planning/angle_constants.hpp"
#include "slalom/planning/dubins.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace slalom::planning {

namespace {

Pose2D horizontal_pose(const Pose& p) { return {p.position.x(), p.position.y(), p.yaw}; }

DubinsPath arc(const Pose2D& start, double radius, bool left, double length) {
  return {start, radius, left ? DubinsWord::LSL : DubinsWord::RSR, {length, 0.0, 0.0}};
}

// A straight climb from (0, z0) to (s1, z1) in the vertical plane of travel.
DubinsPath even_climb(double z0, double s1, double z1) {
  return {{0.0, z0, std::atan2(z1 - z0, s1)}, 1.0, DubinsWord::LSL, {0.0, std::hypot(s1, z1 - z0), 0.0}};
}

// Whether the flight-path angle along a vertical Dubins path stays within +-mu. Each arc turns the
// heading monotonically, so its extremes are at the segment ends (unwrapped, as an arc may loop).
bool within_climb_limit(const DubinsPath& v, double mu) {
  constexpr double kSlack = 1e-9;
  const auto word = to_string(v.word);
  double heading = v.start.yaw;
  if (std::abs(heading) > mu + kSlack) return false;
  for (std::size_t i = 0; i < 3; ++i) {
    if (word[i] == 'L') heading += v.segment_lengths[i] / v.radius;
    if (word[i] == 'R') heading -= v.segment_lengths[i] / v.radius;
    if (std::abs(heading) > mu + kSlack) return false;
  }
  return true;
}

// The pose `angle` radians before `goal` on its left (CCW) or right circle.
Pose2D before_on_circle(const Pose2D& goal, double radius, bool left, double angle) {
  const double sign = left ? 1.0 : -1.0;
  const double cx = goal.x - sign * radius * std::sin(goal.yaw), cy = goal.y + sign * radius * std::cos(goal.yaw);
  const double yaw = goal.yaw - sign * angle;
  return {cx + sign * radius * std::sin(yaw), cy - sign * radius * std::cos(yaw), yaw};
}

// The medium case's extra arc: a horizontal path of exactly `length`, an arc of angle a on one of the
// start's circles then the shortest Dubins path, or that path then an arc on one of the goal's circles,
// a found by bisection. An arc first (last) never shortens the rest by more than the arc, so the total
// is non-decreasing in a, from L at 0 to L + 2 pi R at a full turn; it can jump up (where the goal falls
// inside a turning circle), so the next of the four arcs is tried when one jumps over `length`.
bool fit_arc(const Pose2D& start, const Pose2D& goal, double radius, double length, DubinsAirplanePath& out) {
  constexpr double kTolerance = 1e-6;  // m
  for (const bool at_start : {true, false}) {
    for (const bool left : {true, false}) {
      const auto total = [&](double angle) {
        const double arc_length = angle * radius;
        if (at_start) return arc_length + dubins_length(arc(start, radius, left, arc_length).at(arc_length), goal, radius);
        return dubins_length(start, before_on_circle(goal, radius, left, angle), radius) + arc_length;
      };
      double lo = 0.0, hi = kTwoPi;
      for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
        const double mid = 0.5 * (lo + hi);
        (total(mid) <= length ? lo : hi) = mid;
      }
      if (std::abs(total(lo) - length) > kTolerance) continue;
      if (at_start) {
        out.lead = arc(start, radius, left, lo * radius);
        out.horizontal = shortest_dubins_path(out.lead.at(out.lead.length()), goal, radius);
      } else {
        const Pose2D before = before_on_circle(goal, radius, left, lo);
        out.horizontal = shortest_dubins_path(start, before, radius);
        out.trail = arc(before, radius, left, lo * radius);
      }
      return true;
    }
  }
  return false;
}

}  // namespace

DubinsAirplaneLength dubins_airplane_length(const Pose& from, const Pose& to, const AircraftLimits& limits) {
  DubinsAirplaneLength out;
  out.horizontal_length = dubins_length(horizontal_pose(from), horizontal_pose(to), limits.min_turn_radius);
  const double l = out.horizontal_length;
  const double dz = std::abs(to.position.z() - from.position.z());
  const double tan_gamma = std::tan(limits.max_climb);
  if (dz <= l * tan_gamma || !std::isfinite(tan_gamma)) {
    out.length = std::hypot(l, dz);
    return out;
  }
  // Too high for the plain Dubins path: stretch the horizontal path to exactly dz / tan(gamma) and climb
  // at gamma all the way; any horizontal length >= L can be flown (extra arc, or helix turns).
  out.length = dz / std::sin(limits.max_climb);
  const double circle = 2.0 * std::numbers::pi * limits.min_turn_radius;
  const double horizontal_needed = dz / tan_gamma;
  if (horizontal_needed < l + circle) {
    out.altitude_case = AltitudeCase::medium;
  } else {
    out.altitude_case = AltitudeCase::high;
    out.helix_turns = static_cast<int>(std::floor((horizontal_needed - l) / circle));
  }
  return out;
}

double DubinsAirplanePath::horizontal_length() const { return lead.length() + horizontal.length() + trail.length(); }

Pose DubinsAirplanePath::at(double s) const {
  const Pose2D v = vertical.at(s);
  const double along = std::clamp(v.x, 0.0, horizontal_length());
  const double middle_end = lead.length() + horizontal.length();
  const Pose2D h = along < lead.length()  ? lead.at(along)
                   : along < middle_end   ? horizontal.at(along - lead.length())
                                          : trail.at(along - middle_end);
  return {{h.x, h.y, v.y}, std::remainder(h.yaw, kTwoPi), v.yaw};
}

std::vector<Pose> DubinsAirplanePath::sample(double step) const {
  assert(step > 0.0);
  const double total = length();
  const auto n = static_cast<std::size_t>(std::ceil(total / step));
  std::vector<Pose> out;
  out.reserve(std::max<std::size_t>(n, 1) + 1);
  for (std::size_t i = 0; i < n; ++i) out.push_back(at(static_cast<double>(i) * step));
  out.push_back(at(total));
  if (out.size() == 1) out.push_back(out.front());
  return out;
}

DubinsAirplanePath dubins_airplane_path(const Pose& from, const Pose& to, const AircraftLimits& limits,
                                        VerticalProfile profile) {
  const double radius = limits.min_turn_radius;
  const Pose2D start = horizontal_pose(from), goal = horizontal_pose(to);
  const DubinsAirplaneLength reference = dubins_airplane_length(from, to, limits);
  DubinsAirplanePath out;
  out.altitude_case = reference.altitude_case;
  out.helix_turns = reference.helix_turns;
  out.lead = arc(start, radius, true, 0.0);
  out.horizontal = shortest_dubins_path(start, goal, radius);
  out.trail = arc(goal, radius, true, 0.0);
  const double z0 = from.position.z(), z1 = to.position.z();
  if (reference.altitude_case != AltitudeCase::low) {
    const double needed = std::abs(z1 - z0) / std::tan(limits.max_climb);
    const double helix = kTwoPi * radius * reference.helix_turns;
    if (fit_arc(start, goal, radius, needed - helix, out)) {
      // The helix turns on the same circle: climbing, at the start; a path whose arc is the goal's
      // descends through them at the end.
      (out.trail.length() > 0 ? out.trail : out.lead).segment_lengths[0] += helix;
    } else {
      // Rare (about 1 in 100 medium or high pairs: all four arcs' totals jump over the length): one more
      // full turn, climbing less steeply than gamma; longer than the reference but flyable.
      out.lead = arc(start, radius, true, helix + kTwoPi * radius);
      ++out.helix_turns;
    }
  }
  const double s1 = out.horizontal_length();
  out.vertical = even_climb(z0, s1, z1);
  if (profile == VerticalProfile::match_pitch) {
    const DubinsPath v = shortest_dubins_path({0.0, z0, from.pitch}, {s1, z1, to.pitch}, limits.min_vertical_turn_radius);
    if (within_climb_limit(v, limits.max_climb)) out.vertical = v;
  }
  return out;
}

}  // namespace slalom::planning
