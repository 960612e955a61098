#pragma once

// The independent flight checker of issue 4, written from course-format.md alone: it reads only the course
// and the trajectory.csv that `slalom plan` writes, never the planner's own verdicts.

#include "slalom/scene/analytic_space.hpp"
#include "slalom/scene/course.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace slalom::test {

struct TrajectorySample {
  double t;
  Eigen::Vector3d p;
};

// trajectory.csv's rows; std::runtime_error if the header is not course-format.md's.
inline std::vector<TrajectorySample> parse_trajectory(std::istream& in, const std::string& name) {
  std::string line;
  std::getline(in, line);
  if (line != "t,x,y,z,yaw_deg,pitch_deg,roll_deg") throw std::runtime_error(name + ": unexpected header '" + line + "'");
  std::vector<TrajectorySample> out;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    TrajectorySample s{};
    row >> s.t >> s.p.x() >> s.p.y() >> s.p.z();
    out.push_back(s);
  }
  return out;
}

inline std::vector<TrajectorySample> read_trajectory(const std::filesystem::path& file) {
  std::ifstream in(file);
  return parse_trajectory(in, file.string());
}

// Where a moving obstacle's centre is at time t (course-format.md, "motion"): from its start in straight
// lines at `speed` through the waypoints, back to the start and round again with `loop`, else stopped at
// the last waypoint. Written from the format, not from the planner's model of it.
inline Eigen::Vector3d moving_centre(const Eigen::Vector3d& start, const scene::ObstacleMotion& m, double t) {
  std::vector<Eigen::Vector3d> legs{start};
  legs.insert(legs.end(), m.waypoints.begin(), m.waypoints.end());
  if (m.loop) legs.push_back(start);
  double lap = 0.0;
  for (std::size_t i = 1; i < legs.size(); ++i) lap += (legs[i] - legs[i - 1]).norm();
  double s = std::max(0.0, t) * m.speed;
  if (m.loop && lap > 0.0) s -= lap * std::floor(s / lap);
  for (std::size_t i = 1; i < legs.size(); ++i) {
    const double length = (legs[i] - legs[i - 1]).norm();
    if (s <= length && length > 0.0) return legs[i - 1] + (legs[i] - legs[i - 1]) * (s / length);
    s -= length;
  }
  return legs.back();
}

// Distance from p to the surface of a moving box or sphere at time t; 0 inside.
inline double moving_distance(const scene::Obstacle& o, const Eigen::Vector3d& p, double t) {
  if (const auto* sphere = std::get_if<scene::SphereShape>(&o.shape))
    return std::max(0.0, (p - moving_centre(sphere->center, *o.motion, t)).norm() - sphere->radius);
  const auto& box = std::get<scene::BoxShape>(o.shape);
  const Eigen::Vector3d shift = moving_centre(0.5 * (box.min + box.max), *o.motion, t) - 0.5 * (box.min + box.max);
  return (p.cwiseMax(box.min + shift).cwiseMin(box.max + shift) - p).norm();
}

// What the flown path must respect, and how closely.
struct FlightLimits {
  double speed;
  double min_turn_radius;  // Rh,min, plan view
  double max_climb_deg;    // mu_max
  double speed_tolerance = 0.03;   // relative, per sample interval
  double radius_tolerance = 0.05;  // relative
  double climb_tolerance_deg = 1.0;

  // The course's own aircraft block (the point-mass model flies exactly these).
  static FlightLimits of(const scene::AircraftSpec& a) { return {a.speed, a.min_turn_radius, a.max_climb_deg}; }
  // The 1/100 F-16's measured limits (docs/f16-model.md, "Measured envelope and limits": Rh,min 19.0 m and
  // mu_max 10 deg, its steepest steady descent, at 2 m/s), at the same tolerances as the point-mass model.
  static FlightLimits f16() { return {2.0, 19.0, 10.0}; }
};

struct FlightCheck {
  std::size_t gates_passed = 0;
  // Per obstacle of the course (+infinity for fixed ones): the smallest distance from the flown path to
  // its surface, at the path's times.
  std::vector<double> closest_moving;
  double length_to_last_gate = 0.0;  // flown, from the first sample to the last gate's crossing (all passed)
  std::vector<std::string> violations;
};

// course-format.md: gates passed in order, crossing the disc's plane inside the disc moving along the
// normal and aligned within align_tolerance_deg; no sample or interpolated point inside an obstacle
// (known or not; a moving one where it is at that point's time); horizontal turns no tighter than Rh,min; climbs within mu_max; constant speed; samples
// at most 0.5 s apart.
inline FlightCheck check_flight(const scene::Course& course, const std::vector<TrajectorySample>& samples,
                                const FlightLimits& limits) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  FlightCheck check;
  const scene::AnalyticSpace all(course, scene::AnalyticSpace::Include::all);
  auto fail = [&](std::string what) {
    if (check.violations.size() < 10) check.violations.push_back(std::move(what));
  };
  std::size_t next = 0;
  double length = 0.0;
  check.closest_moving.assign(course.obstacles.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    const TrajectorySample& s0 = samples[i];
    const TrajectorySample& s1 = samples[i + 1];
    const double dt = s1.t - s0.t;
    if (dt <= 0 || dt > 0.5 + 1e-9) fail("sample gap " + std::to_string(dt) + " s at t=" + std::to_string(s0.t));
    const Eigen::Vector3d d = s1.p - s0.p;
    const double speed = d.norm() / dt;
    if (std::abs(speed - limits.speed) > limits.speed_tolerance * limits.speed)
      fail("speed " + std::to_string(speed) + " at t=" + std::to_string(s0.t));
    const double climb = std::atan2(std::abs(d.z()), d.head<2>().norm());
    if (climb > (limits.max_climb_deg + limits.climb_tolerance_deg) * kDeg)
      fail("climb " + std::to_string(climb / kDeg) + " deg at t=" + std::to_string(s0.t));
    // Interpolated points between samples too (0.25 m apart at 2 m/s).
    for (int k = 0; k <= 4; ++k) {
      const Eigen::Vector3d p = s0.p + d * (k / 4.0);
      if (!all.point_free(p)) fail("inside an obstacle at t=" + std::to_string(s0.t));
      // Moving obstacles where they are at that point's time.
      const double t = s0.t + dt * (k / 4.0);
      for (std::size_t j = 0; j < course.obstacles.size(); ++j) {
        if (!course.obstacles[j].motion) continue;
        const double gap = moving_distance(course.obstacles[j], p, t);
        if (gap <= 0.0 && check.closest_moving[j] > 0.0)
          fail("inside moving obstacle obstacles[" + std::to_string(j) + "] at t=" + std::to_string(t));
        check.closest_moving[j] = std::min(check.closest_moving[j], gap);
      }
    }
    if (next < course.gates.size()) {
      const auto& g = course.gates[next];
      const Eigen::Vector3d n = scene::direction_from_deg(g.yaw_deg, g.pitch_deg);
      const double h0 = (s0.p - g.position).dot(n), h1 = (s1.p - g.position).dot(n);
      if (h0 < 0 && h1 >= 0) {
        const Eigen::Vector3d x = s0.p + d * (-h0 / (h1 - h0));
        const double angle = std::acos(std::clamp(d.normalized().dot(n), -1.0, 1.0));
        if ((x - g.position).norm() <= g.radius && angle <= course.align_tolerance_deg * kDeg &&
            ++next == course.gates.size())
          check.length_to_last_gate = length + (x - s0.p).norm();
      }
    }
    length += d.norm();
  }
  // Horizontal turn radius from the circumcircle of samples ~2 s apart (noise of one sample averages out).
  for (std::size_t i = 4; i + 4 < samples.size(); i += 2) {
    const Eigen::Vector2d p0 = samples[i - 4].p.head<2>(), p1 = samples[i].p.head<2>(), p2 = samples[i + 4].p.head<2>();
    const double a2 = (p1 - p0).norm(), b2 = (p2 - p1).norm(), c2 = (p2 - p0).norm();
    const double cross = std::abs((p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x());
    if (cross < 1e-9 || a2 < 1.0 || b2 < 1.0) continue;
    const double radius = a2 * b2 * c2 / (2 * cross);
    if (radius < limits.min_turn_radius * (1 - limits.radius_tolerance))
      fail("turn radius " + std::to_string(radius) + " m at t=" + std::to_string(samples[i].t));
  }
  check.gates_passed = next;
  return check;
}

}  // namespace slalom::test
