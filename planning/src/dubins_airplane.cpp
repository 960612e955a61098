#include "slalom/planning/dubins_airplane.hpp"

#include "slalom/planning/angle_constants.hpp"
#include "slalom/planning/dubins.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <optional>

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

// The horizontal path stretched to exactly `length` (>= the shortest L): the extra arc, and whole helix
// turns on the same circle for what is beyond a full turn. Climbing, the turns are at the start; a path
// whose arc is the goal's descends through them at the end. Rarely (about 1 in 100 pairs: all four arcs'
// totals jump over the length) no arc fits: one more full turn, longer than `length`.
void stretch_horizontal(const Pose2D& start, const Pose2D& goal, double radius, double length, double shortest,
                        DubinsAirplanePath& out) {
  const double circle = kTwoPi * radius;
  out.helix_turns = static_cast<int>(std::floor(std::max(length - shortest, 0.0) / circle));
  const double helix = circle * out.helix_turns;
  out.lead = arc(start, radius, true, 0.0);
  out.trail = arc(goal, radius, true, 0.0);
  if (fit_arc(start, goal, radius, length - helix, out)) {
    (out.trail.length() > 0 ? out.trail : out.lead).segment_lengths[0] += helix;
  } else {
    out.horizontal = shortest_dubins_path(start, goal, radius);
    out.lead = arc(start, radius, true, helix + circle);
    ++out.helix_turns;
  }
}

// A turn in the vertical plane of travel at radius r from one flight-path angle to another.
struct ClimbTurn {
  double ds = 0.0, dz = 0.0, length = 0.0;  // horizontal run, height change, arc length
  bool left = true;
};

ClimbTurn climb_turn(double from, double to, double r) {
  return {r * std::abs(std::sin(to) - std::sin(from)), (to >= from ? r : -r) * (std::cos(from) - std::cos(to)),
          r * std::abs(to - from), to >= from};
}

// The height gained at horizontal run s1 by turning from p0 to g, holding g, and turning to p1.
double held_climb_height(double p0, double p1, double g, double s1, double r) {
  const ClimbTurn a = climb_turn(p0, g, r), b = climb_turn(g, p1, r);
  return a.dz + b.dz + (s1 - a.ds - b.ds) * std::tan(g);
}

// The horizontal run needed to reach dz with g held at +-mu (the sign of the climb), or 0 when none is
// needed or none helps.
double run_needed_at_limit(double p0, double p1, double dz, double mu, double r) {
  const double g = dz >= 0 ? mu : -mu;
  const ClimbTurn a = climb_turn(p0, g, r), b = climb_turn(g, p1, r);
  const double straight = (dz - a.dz - b.dz) / std::tan(g);
  return straight > 0 ? a.ds + straight + b.ds : 0.0;
}

// The vertical profile from (0, z0, p0) to (s1, z1, p1) that turns at radius r from p0 to a flight-path
// angle g in [-mu, mu], holds it, and turns to p1 (one of LSL, RSR, LSR, RSL). The height it reaches at s1
// grows monotonically with g (d z / d g = straight run / cos^2 g), so g is found by bisection. None when
// even g = +-mu does not reach z1 within s1, or the two turns alone need more than s1.
std::optional<DubinsPath> held_climb_profile(double z0, double p0, double s1, double z1, double p1, double mu, double r) {
  // The flight-path angles whose turns fit in s1 (the straight run is >= 0) are an interval in sin g.
  const double lo = std::min(std::sin(p0), std::sin(p1)), hi = std::max(std::sin(p0), std::sin(p1));
  if (s1 < r * (hi - lo)) return std::nullopt;
  double g_lo = std::asin(std::max(std::sin(-mu), 0.5 * (lo + hi - s1 / r)));
  double g_hi = std::asin(std::min(std::sin(mu), 0.5 * (lo + hi + s1 / r)));
  const double dz = z1 - z0;
  constexpr double kTolerance = 1e-7;  // m
  if (held_climb_height(p0, p1, g_hi, s1, r) < dz - kTolerance || held_climb_height(p0, p1, g_lo, s1, r) > dz + kTolerance)
    return std::nullopt;
  for (int i = 0; i < 80 && g_hi - g_lo > 1e-13; ++i) {
    const double mid = 0.5 * (g_lo + g_hi);
    (held_climb_height(p0, p1, mid, s1, r) < dz ? g_lo : g_hi) = mid;
  }
  const double g = 0.5 * (g_lo + g_hi);
  const ClimbTurn a = climb_turn(p0, g, r), b = climb_turn(g, p1, r);
  const double straight = std::max(0.0, s1 - a.ds - b.ds);
  const DubinsWord word = a.left ? (b.left ? DubinsWord::LSL : DubinsWord::LSR) : (b.left ? DubinsWord::RSL : DubinsWord::RSR);
  return DubinsPath{{0.0, z0, p0}, r, word, {a.length, straight / std::cos(g), b.length}};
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
  out.lead = arc(start, radius, true, 0.0);
  out.horizontal = shortest_dubins_path(start, goal, radius);
  out.trail = arc(goal, radius, true, 0.0);
  const double z0 = from.position.z(), z1 = to.position.z();
  if (reference.altitude_case != AltitudeCase::low)
    stretch_horizontal(start, goal, radius, std::abs(z1 - z0) / std::tan(limits.max_climb), reference.horizontal_length, out);
  out.vertical = even_climb(z0, out.horizontal_length(), z1);
  if (profile != VerticalProfile::match_pitch) return out;

  // The shortest vertical Dubins path when it keeps within +-mu_max; else turn to a held flight-path
  // angle and back (a descending gate above the aircraft: climb, then push over to its pitch). When even
  // mu_max does not reach the height within the horizontal path (the medium and high cases climb at
  // mu_max all the way, leaving no length for the turns), the horizontal path is stretched by what the
  // turns need.
  // Pitches a hair beyond mu_max (an aircraft that overshoots its limit while pulling up) start and end
  // the held profile at mu_max.
  const double rv = limits.min_vertical_turn_radius, mu = limits.max_climb;
  const double s1 = out.horizontal_length();
  const DubinsPath v = shortest_dubins_path({0.0, z0, from.pitch}, {s1, z1, to.pitch}, rv);
  if (within_climb_limit(v, mu)) {
    out.vertical = v;
    return out;
  }
  const double p0 = std::clamp(from.pitch, -mu, mu), p1 = std::clamp(to.pitch, -mu, mu);
  if (const auto held = held_climb_profile(z0, p0, s1, z1, p1, mu, rv)) {
    out.vertical = *held;
    return out;
  }
  const double needed = run_needed_at_limit(p0, p1, z1 - z0, mu, rv);
  if (needed <= s1) return out;
  DubinsAirplanePath longer = out;
  stretch_horizontal(start, goal, radius, needed, reference.horizontal_length, longer);
  if (const auto held = held_climb_profile(z0, p0, longer.horizontal_length(), z1, p1, mu, rv)) {
    longer.vertical = *held;
    if (longer.altitude_case == AltitudeCase::low) longer.altitude_case = AltitudeCase::medium;
    return longer;
  }
  return out;
}

}  // namespace slalom::planning
